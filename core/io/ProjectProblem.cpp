#include "core/io/ProjectProblem.hpp"

#include "core/model/UrdfLoader.hpp"

#include <cmath>
#include <memory>
#include <mutex>
#include <numbers>
#include <string>
#include <vector>

namespace payload {

namespace {

// Degrees for revolute joints, metres for prismatic ones, into SI.
Eigen::VectorXd toSi(const std::vector<double>& values, const RobotModel& model) {
  const int n = model.dof();
  Eigen::VectorXd out = Eigen::VectorXd::Zero(n);
  for (int i = 0; i < n && i < static_cast<int>(values.size()); ++i) {
    const bool prismatic = model.joints[static_cast<size_t>(i)].type == JointType::Prismatic;
    out(i) = prismatic ? values[static_cast<size_t>(i)]
                       : values[static_cast<size_t>(i)] * std::numbers::pi / 180.0;
  }
  return out;
}

// The base model with the rotor inertias `armature` (kg·m², per joint; empty: as loaded) and
// the dynamics kernel `kernel`. Problems built from the same project share one copy while any
// of them lives, so that what is keyed on the model's identity (the direct limit kept for the
// process, core/direct/PathLimitCache.hpp) recognises the arm when only the weights changed.
std::shared_ptr<const RobotModel> derivedModel(const std::shared_ptr<const RobotModel>& base,
                                               const std::vector<double>& armature, DynamicsKernel kernel) {
  struct Entry {
    std::weak_ptr<const RobotModel> base, derived;
    std::vector<double> armature;
    DynamicsKernel kernel;
  };
  static std::mutex mutex;
  static std::vector<Entry> entries;  // a few at a time: one per project open
  const std::lock_guard lock(mutex);
  auto sameBase = [&](const Entry& e) { return !e.base.owner_before(base) && !base.owner_before(e.base); };
  std::erase_if(entries, [](const Entry& e) { return e.derived.expired(); });
  for (const Entry& e : entries) {
    if (sameBase(e) && e.armature == armature && e.kernel == kernel) {
      if (auto d = e.derived.lock()) return d;
    }
  }
  auto copy = std::make_shared<RobotModel>(*base);
  for (size_t i = 0; i < armature.size() && i < copy->joints.size(); ++i) copy->joints[i].armature = armature[i];
  copy->dynamicsKernel = kernel;
  std::shared_ptr<const RobotModel> derived = copy;
  entries.push_back(Entry{base, derived, armature, kernel});
  return derived;
}

}  // namespace

OptimalControlProblem problemFromProject(const Project& project, std::shared_ptr<const RobotModel> model,
                                         std::vector<std::string>* log) {
  if (!model) throw ProjectError("problemFromProject: no model");
  const int n = model->dof();
  validateForJoints(project, n);
  const std::string source = project.sourceFile.empty() ? std::string("project") : project.sourceFile;

  OptimalControlProblem p;
  p.stallTorque.resize(n);
  p.noLoadSpeed.resize(n);
  for (const auto& entry : project.motors) {
    bool found = false;
    for (const auto& j : model->joints) found = found || j.name == entry.first;
    if (!found)
      throw ProjectError(source + ": motors." + entry.first + ": the arm has no moving joint of that name");
  }
  for (int i = 0; i < n; ++i) {
    const Joint& joint = model->joints[static_cast<size_t>(i)];
    const auto entry = project.motors.find(joint.name);
    if (entry != project.motors.end()) {
      p.stallTorque(i) = entry->second.stallTorque;
      p.noLoadSpeed(i) = entry->second.noLoadSpeed;
      continue;
    }
    if (!(joint.effort > 0.0) || !(joint.velocity > 0.0) || !std::isfinite(joint.effort) ||
        !std::isfinite(joint.velocity)) {
      throw ProjectError(
          source + ": motors." + joint.name +
          ": no motor entry, and the URDF gives no positive <limit effort> and <limit velocity>");
    }
    p.stallTorque(i) = joint.effort;
    p.noLoadSpeed(i) = joint.velocity;
    if (log) {
      log->push_back("joint " + joint.name +
                     ": no motor entry in the project, using the URDF limits: stall torque " +
                     std::to_string(joint.effort) + ", no-load speed " + std::to_string(joint.velocity));
    }
  }
  // Motor rotor inertias and the dynamics kernel belong to the arm's dynamics: a copy of the
  // model carries them (derivedModel: one copy per model and settings).
  std::vector<double> armature;
  armature.reserve(static_cast<size_t>(n));
  bool withRotors = false;
  for (const auto& entry : project.motors) withRotors = withRotors || entry.second.rotorInertia > 0.0;
  for (const auto& joint : model->joints) {  // a joint with a motor entry takes its rotor inertia
    const auto entry = project.motors.find(joint.name);
    armature.push_back(entry != project.motors.end() ? entry->second.rotorInertia : joint.armature);
  }
  if (withRotors || project.solver.dynamics != model->dynamicsKernel)
    model = derivedModel(model, withRotors ? armature : std::vector<double>{}, project.solver.dynamics);
  p.q0 = toSi(project.task.q0Degrees, *model);
  p.qf = toSi(project.task.qfDegrees, *model);
  p.qd0 = toSi(project.task.qd0Degrees, *model);
  p.qdf = toSi(project.task.qdfDegrees, *model);
  p.tf = project.task.tf;
  if (project.constraints.jointPosition) {  // the endpoints must lie inside the ranges enforced
    for (int i = 0; i < n; ++i) {
      const Joint& joint = model->joints[static_cast<size_t>(i)];
      if (!joint.hasPositionLimits) continue;
      for (const auto& [key, q] : {std::pair<const char*, const Eigen::VectorXd*>{"task.q0", &p.q0}, {"task.qf", &p.qf}}) {
        if ((*q)(i) < joint.lower - 1e-12 || (*q)(i) > joint.upper + 1e-12) {
          const double toUser = joint.type == JointType::Prismatic ? 1.0 : 180.0 / std::numbers::pi;
          throw ProjectError(source + ": " + key + "[" + std::to_string(i) + "]: " + std::to_string((*q)(i) * toUser) +
                             " is outside joint " + joint.name + "'s range [" + std::to_string(joint.lower * toUser) +
                             ", " + std::to_string(joint.upper * toUser) + "] (constraints.jointPosition is on)");
        }
      }
    }
  }
  p.W1 = project.weights.W1.matrix(n, "weights.W1");
  p.W2 = project.weights.W2.matrix(n, "weights.W2");
  p.R = project.weights.R.matrix(n, "weights.R");
  p.Wp = project.weights.Wp.matrix(n, "weights.Wp");
  p.Wv = project.weights.Wv.matrix(n, "weights.Wv");
  p.mp = project.mp;
  p.costates = project.solver.costates;
  p.constraints = project.constraints;
  if (log && p.constraints.torque) {
    for (int i = 0; i < n; ++i) {
      const Joint& joint = model->joints[static_cast<size_t>(i)];
      if (!(joint.effort > 0.0)) {
        log->push_back("constraints.torque: joint " + joint.name + " has no <limit effort>: its torque is bounded by the motor line only");
      } else if (project.motors.find(joint.name) == project.motors.end()) {
        log->push_back("constraints.torque: joint " + joint.name +
                       "'s motor is the URDF's effort itself: the bound only cuts where the motor line exceeds the stall torque");
      }
    }
  }
  p.model = std::move(model);
  return p;
}

UrdfOptions urdfOptionsFromProject(const Project& project) {
  UrdfOptions urdf;
  urdf.tipLink = project.tipLink;
  urdf.payloadOffset = project.payloadOffset;
  urdf.gravity = project.gravity;
  urdf.lockedPositions = project.lockedJoints;
  urdf.lockedPositionsInDegrees = true;
  return urdf;
}

bool sameUrdfLoad(const Project& a, const Project& b) {
  return a.urdfPath == b.urdfPath && a.tipLink == b.tipLink && a.payloadOffset == b.payloadOffset &&
         a.gravity == b.gravity && a.lockedJoints == b.lockedJoints;
}

LoadedProblem loadProblemFile(const std::string& projectPath, const std::vector<std::string>& overrides) {
  LoadedProblem out;
  out.project = loadProjectFile(projectPath, overrides);
  auto model = std::make_shared<const RobotModel>(loadUrdfFile(out.project.urdfPath, urdfOptionsFromProject(out.project)));
  for (const auto& locked : model->lockedJoints) {
    const bool prismatic = locked.type == JointType::Prismatic;
    out.log.push_back("joint " + locked.name + " (off the chain) locked at " +
                      std::to_string(prismatic ? locked.position : locked.position * 180.0 / std::numbers::pi) +
                      (prismatic ? " m" : " deg") + ": " + locked.reason);
  }
  out.urdfModel = model;
  out.problem = problemFromProject(out.project, std::move(model), &out.log);
  return out;
}

}  // namespace payload
