#pragma once

// How every payload-cli verb loads its PROJECT argument.

#include "core/io/Project.hpp"
#include "core/ocp/OptimalControlProblem.hpp"

#include <stdexcept>
#include <string>
#include <vector>

namespace payload::cli {

// A project and its problem as payload-cli loads them (notes about URDF-derived motors go to
// stderr). Throws ProjectError / ModelError naming the key, file, link or joint.
struct LoadedProject {
  Project project;
  OptimalControlProblem problem;
  std::shared_ptr<const RobotModel> urdfModel;  // the URDF as loaded (LoadedProblem::urdfModel)
};
LoadedProject loadProjectForCli(const std::string& path, const std::vector<std::string>& overrides,
                                bool notes = true);

// A wrong command line or flag value: runVerb (app/cli/VerbRunner.hpp) prints the message, exit 2.
class UsageError : public std::invalid_argument {
 public:
  using std::invalid_argument::invalid_argument;
};

// FLAG's value as a whole number in [lo, hi]; UsageError naming the flag otherwise.
int wholeNumber(const std::string& flag, const std::string& text, int lo, int hi);

}  // namespace payload::cli
