#pragma once

// What the pictures need of an arm's kinematics: the joint origins and payload point for a
// configuration (a stick figure), the configuration at a time of a sampled trajectory, and
// the outline of the reachable workspace of the payload point in the x–z plane.

#include "core/model/RobotModel.hpp"

#include <Eigen/Core>

#include <algorithm>
#include <memory>
#include <vector>

namespace payload {
template <class Scalar>
struct DynamicsData;
struct DynamicsModel;
struct Trajectory;
}  // namespace payload

namespace payload::widgets {

class ArmGeometry {
 public:
  explicit ArmGeometry(std::shared_ptr<const RobotModel> model);
  ~ArmGeometry();

  const RobotModel& model() const { return *model_; }
  // m, world: root origin, each body origin (joint i's frame), then the payload point.
  std::vector<Eigen::Vector3d> stickPoints(const Eigen::VectorXd& q) const;
  // World pose of each body for q.
  std::vector<Eigen::Isometry3d> bodyFrames(const Eigen::VectorXd& q) const;
  // Outline of where the payload point can be, projected on x–z: closed polylines (outer
  // boundary, and an inner one when there is a hole), from a sampling of the joint limits.
  const std::vector<std::vector<Eigen::Vector2d>>& workspaceOutline() const;

 private:
  std::shared_ptr<const RobotModel> model_;
  std::shared_ptr<const DynamicsModel> dynamics_;
  std::unique_ptr<DynamicsData<double>> data_;
  mutable std::vector<std::vector<Eigen::Vector2d>> outline_;
  mutable bool outlineDone_ = false;
};

// What both arm views derive from an arm and its visuals when the arm changes: which
// bodies have a mesh (drawn thin sticks over them), and the scale of the picture, the
// stick figure's length at q = 0 (m, at least 0.2).
struct ArmViewScale {
  std::vector<bool> bodyHasMesh;
  double reach = 0.2;  // m
};
template <class Visuals>
ArmViewScale armViewScale(const ArmGeometry* arm, const Visuals& visuals) {
  ArmViewScale s;
  const int n = arm ? arm->model().dof() : 0;
  s.bodyHasMesh.assign(static_cast<size_t>(n), false);
  for (const auto& v : visuals)
    if (v.body >= 0 && v.body < n && !v.mesh.vertices.empty()) s.bodyHasMesh[static_cast<size_t>(v.body)] = true;
  if (arm) {
    const auto pts = arm->stickPoints(Eigen::VectorXd::Zero(n));
    double length = 0.0;
    for (size_t i = 1; i < pts.size(); ++i) length += (pts[i] - pts[i - 1]).norm();
    s.reach = std::max(length, 0.2);
  }
  return s;
}

// q (rad) at time t (s) of a sampled trajectory, linear between samples, clamped to [0, tf].
Eigen::VectorXd configurationAt(const Trajectory& trajectory, double t);

}  // namespace payload::widgets
