#pragma once

// What the pictures need of an arm's kinematics: the joint origins and payload point for a
// configuration (a stick figure), the configuration at a time of a sampled trajectory, and
// the outline of the reachable workspace of the payload point in the x–z plane.

#include "core/model/RobotModel.hpp"

#include <Eigen/Core>

#include <memory>
#include <vector>

namespace payload {
template <class Scalar>
struct DynamicsData;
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
  std::unique_ptr<DynamicsData<double>> data_;
  mutable std::vector<std::vector<Eigen::Vector2d>> outline_;
  mutable bool outlineDone_ = false;
};

// q (rad) at time t (s) of a sampled trajectory, linear between samples, clamped to [0, tf].
Eigen::VectorXd configurationAt(const Trajectory& trajectory, double t);

}  // namespace payload::widgets
