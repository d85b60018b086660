#pragma once

// Loads a project file of models/ into an OptimalControlProblem, as payload-cli does.

#include "core/io/ProjectProblem.hpp"
#include "core/ocp/OptimalControlProblem.hpp"

#include <string>
#include <vector>

namespace payload::testing {

inline OptimalControlProblem loadProblem(const std::string& relativePath,
                                         const std::vector<std::string>& overrides = {}) {
  return loadProblemFile(std::string(PAYLOAD_SOURCE_DIR) + "/" + relativePath, overrides).problem;
}

}  // namespace payload::testing
