#pragma once

// How every payload-cli verb loads its PROJECT argument.

#include "core/io/Project.hpp"
#include "core/ocp/OptimalControlProblem.hpp"

#include <string>
#include <vector>

namespace payload::cli {

// A project and its problem as payload-cli loads them (notes about URDF-derived motors go to
// stderr). Throws ProjectError / ModelError naming the key, file, link or joint.
struct LoadedProject {
  Project project;
  OptimalControlProblem problem;
};
LoadedProject loadProjectForCli(const std::string& path, const std::vector<std::string>& overrides,
                                bool notes = true);

}  // namespace payload::cli
