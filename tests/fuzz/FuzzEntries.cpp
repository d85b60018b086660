#include "tests/fuzz/FuzzEntries.hpp"

#include "core/base/InputLimits.hpp"
#include "core/io/Project.hpp"
#include "core/model/Mesh.hpp"
#include "core/model/UrdfLoader.hpp"

#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

namespace payload::fuzz {

namespace {

void require(bool condition, const std::string& what) {
  if (!condition) throw Finding(what);
}

bool finite(const Eigen::Isometry3d& t) { return t.matrix().allFinite(); }

void checkModel(const UrdfChain& chain) {
  const RobotModel& m = chain.model;
  require(m.dof() >= 1 && m.dof() <= kMaxChainJoints,
          "urdf: accepted a chain of " + std::to_string(m.dof()) + " joints");
  require(m.bodies.size() == m.joints.size(), "urdf: one body per joint");
  require(m.gravity.allFinite() && m.payloadOffset.allFinite(), "urdf: non-finite gravity or payload offset");
  for (const Joint& j : m.joints) {
    require(finite(j.placement), "urdf: joint '" + j.name + "' placement is not finite");
    require(j.axis.allFinite() && std::abs(j.axis.norm() - 1.0) < 1e-9, "urdf: joint '" + j.name + "' axis");
    require(std::isfinite(j.lower) && std::isfinite(j.upper) && std::isfinite(j.effort) &&
                std::isfinite(j.velocity) && j.effort >= 0.0 && j.velocity >= 0.0,
            "urdf: joint '" + j.name + "' limits");
  }
  for (std::size_t i = 0; i < m.bodies.size(); ++i) {
    const BodyInertia& b = m.bodies[i];
    require(std::isfinite(b.mass) && b.mass >= 0.0 && b.com.allFinite() && b.inertiaAtCom.allFinite(),
            "urdf: body " + std::to_string(i) + " mass properties are not finite");
  }
  for (const LinkFrame& f : chain.links)
    require(f.body >= -1 && f.body < m.dof() && finite(f.bodyToLink), "urdf: link frame '" + f.link + "'");
  for (const UrdfVisual& v : chain.visuals)
    require(finite(v.linkToVisual), "urdf: visual of '" + v.link + "'");
}

}  // namespace

bool urdfOne(std::string_view input) {
  UrdfChain chain;
  try {
    chain = loadUrdfChainString(std::string(input), {}, "fuzz.urdf");
  } catch (const ModelError&) {
    return false;  // refused with a message: the expected outcome for bad input
  }
  checkModel(chain);
  return true;
}

bool projectOne(std::string_view input) {
  std::string document(input);
  std::vector<std::string> overrides;
  if (const auto split = document.find("\n%%\n"); split != std::string::npos) {
    std::string rest = document.substr(split + 4);
    document.resize(split);
    if (!rest.empty() && rest.back() == '\n') rest.pop_back();  // the last line's newline
    for (std::size_t start = 0; start <= rest.size();) {
      const auto end = std::min(rest.find('\n', start), rest.size());
      overrides.push_back(rest.substr(start, end - start));
      start = end + 1;
    }
  }
  Project project;
  try {
    project = loadProjectString(document, "", overrides, "fuzz.json");
    validateForJoints(project, static_cast<int>(project.task.q0Degrees.size()));
  } catch (const ProjectError&) {
    return false;
  }
  // What is accepted must save and load back unchanged (the GUI saves it so).
  const std::string saved = projectToJson(project);
  Project again;
  try {
    again = loadProjectString(saved, "", {}, "fuzz-saved.json");
  } catch (const ProjectError& error) {
    throw Finding(std::string("project: the saved project does not load back: ") + error.what());
  }
  require(projectToJson(again) == saved, "project: save → load → save changed the text");
  return true;
}

bool meshOne(std::string_view input) {
  const auto newline = input.find('\n');
  if (newline == std::string_view::npos) return false;
  const std::string extension(input.substr(0, newline));
  const std::string bytes(input.substr(newline + 1));
  std::string error;
  const TriangleMesh mesh = readMeshBuffer(bytes, extension, Eigen::Vector3d::Ones(), &error);
  if (!error.empty()) {
    require(mesh.vertices.empty() && mesh.triangles.empty(), "mesh: an error with a mesh: " + error);
    return false;
  }
  require(!mesh.triangles.empty(), "mesh: no error and no triangles");
  require(mesh.vertices.size() <= kMaxMeshVertices, "mesh: over the vertex cap");
  for (const auto& v : mesh.vertices) require(v.allFinite(), "mesh: a non-finite vertex");
  for (const auto& t : mesh.triangles)
    for (auto k : t) require(k < mesh.vertices.size(), "mesh: a vertex index out of range");
  return true;
}

}  // namespace payload::fuzz
