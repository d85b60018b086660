#pragma once

// The paper's two-link case (models/twolink/twolink.json) loaded as payload-cli loads it,
// with the project's solver settings.

#include "core/io/Project.hpp"
#include "core/io/ProjectOptions.hpp"
#include "core/io/ProjectProblem.hpp"
#include "core/model/UrdfLoader.hpp"
#include "core/ocp/OcpSolver.hpp"
#include "core/ocp/OptimalControlProblem.hpp"

#include <memory>
#include <string>
#include <vector>

namespace payload::bvptest {

struct PaperCase {
  Project project;
  OptimalControlProblem problem;
  OcpSolveOptions options(SolverMethod method) const {
    OcpSolveOptions o = solveOptionsFrom(project.solver);
    o.method = method;
    return o;
  }
};

inline PaperCase loadPaperCase(const std::vector<std::string>& overrides = {},
                               const std::string& file = "models/twolink/twolink.json") {
  PaperCase out;
  out.project = loadProjectFile(std::string(PAYLOAD_SOURCE_DIR) + "/" + file, overrides);
  UrdfOptions urdf;
  urdf.tipLink = out.project.tipLink;
  urdf.payloadOffset = out.project.payloadOffset;
  urdf.gravity = out.project.gravity;
  auto model = std::make_shared<const RobotModel>(loadUrdfFile(out.project.urdfPath, urdf));
  out.problem = problemFromProject(out.project, model);
  return out;
}

}  // namespace payload::bvptest
