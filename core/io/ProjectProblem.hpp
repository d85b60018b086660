#pragma once

// From a project file to the optimal-control problem it describes: the file format (io) sits
// above the solver (ocp), so the mapping lives here and core/ocp never sees a Project.

#include "core/io/Project.hpp"
#include "core/ocp/OptimalControlProblem.hpp"

#include <memory>
#include <string>
#include <vector>

namespace payload {

struct UrdfOptions;

// The problem a project describes, for its loaded model. Motors missing from the project
// take τs from the URDF's <limit effort> and ωm from <limit velocity>; each such joint is
// named in `log`. ProjectError naming the key for anything that does not fit the arm.
OptimalControlProblem problemFromProject(const Project& project, std::shared_ptr<const RobotModel> model,
                                         std::vector<std::string>* log = nullptr);

// The loader options a project asks for: tip link, payload point, gravity and the positions
// of joints off the chain (model.lockedJoints, degrees for revolute joints).
UrdfOptions urdfOptionsFromProject(const Project& project);

// Whether two projects load their URDF alike: the same file and the same loader options
// (urdfOptionsFromProject). Such projects can share one loaded model.
bool sameUrdfLoad(const Project& a, const Project& b);

// A project file with overrides ("KEY=VALUE"), its URDF loaded as the project says, and
// the problem they describe: what payload-cli and the tests load. Throws ProjectError or
// ModelError naming the key, file, link or joint.
struct LoadedProblem {
  Project project;
  OptimalControlProblem problem;
  std::shared_ptr<const RobotModel> urdfModel;  // the URDF as loaded (problem.model may be a copy with rotor inertias)
  std::vector<std::string> log;  // notes, e.g. motors taken from URDF limits
};
LoadedProblem loadProblemFile(const std::string& projectPath, const std::vector<std::string>& overrides = {});

}  // namespace payload
