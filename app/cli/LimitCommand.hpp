#pragma once

#include "app/cli/Commands.hpp"
#include "core/io/Project.hpp"
#include "core/ocp/OptimalControlProblem.hpp"

#include <string>
#include <vector>

namespace payload::cli {

// payload-cli limit PROJECT [--set KEY=VALUE]... [--intervals N] [--no-warm] [--csv FILE] [--json]
int runLimitCommand(const Arguments& args);

// A project and its problem as payload-cli loads them (notes about URDF-derived motors go to
// stderr). Throws ProjectError / ModelError naming the key, file, link or joint.
struct LoadedProject {
  Project project;
  OptimalControlProblem problem;
};
LoadedProject loadProjectForCli(const std::string& path, const std::vector<std::string>& overrides,
                                bool notes = true);

}  // namespace payload::cli
