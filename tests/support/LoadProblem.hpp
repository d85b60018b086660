#pragma once

// Loads a project file of models/ into an OptimalControlProblem, as payload-cli does.

#include "core/io/Project.hpp"
#include "core/model/UrdfLoader.hpp"
#include "core/ocp/OptimalControlProblem.hpp"

#include <memory>
#include <string>
#include <vector>

namespace payload::testing {

inline OptimalControlProblem loadProblem(const std::string& relativePath,
                                         const std::vector<std::string>& overrides = {}) {
  const Project project = loadProjectFile(std::string(PAYLOAD_SOURCE_DIR) + "/" + relativePath, overrides);
  UrdfOptions urdf;
  urdf.tipLink = project.tipLink;
  urdf.payloadOffset = project.payloadOffset;
  urdf.gravity = project.gravity;
  auto model = std::make_shared<const RobotModel>(loadUrdfFile(project.urdfPath, urdf));
  return problemFromProject(project, model);
}

}  // namespace payload::testing
