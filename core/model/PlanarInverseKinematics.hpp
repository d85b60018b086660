#pragma once

// Inverse kinematics of planar arms: where the joints must be for the payload point to sit
// at a given point of the arm's plane. A model is planar when every joint is revolute (or
// continuous) and all joint axes are parallel: then the payload point moves in a plane
// normal to that axis (offsets along the axis only shift that plane). Two links: closed
// form (law of cosines) with an elbow-up / elbow-down choice; more links: damped least
// squares from a starting guess, with an iteration cap.

#include "core/model/RobotModel.hpp"

#include <Eigen/Core>

#include <optional>
#include <string>
#include <vector>

namespace payload {

// The in-plane picture of a planar arm, taken from the model at q = 0.
struct PlanarArm {
  Eigen::Vector3d axis;  // unit, world: the common joint axis direction
  Eigen::Vector3d u, v;  // unit, world: in-plane coordinates (x and z when the axis is ±y)
  bool xz = false;       // u = world x and v = world z (the two-link arm's x–z plane)
  Eigen::Vector2d shoulder = Eigen::Vector2d::Zero();  // m, (u, v) of joint 1's origin
  // m, in-plane vectors at q = 0: joint i's origin → joint i+1's (the last: → payload point).
  std::vector<Eigen::Vector2d> links;
  // +1 when a positive q_i turns the arm counter-clockwise in (u, v), −1 otherwise.
  std::vector<double> sense;
  std::vector<double> lower, upper;  // rad, the joint limits (±inf when none)
  double minReach = 0.0;             // m, from the shoulder (joint limits ignored)
  double maxReach = 0.0;             // m

  int dof() const { return static_cast<int>(links.size()); }
  // (u, v) of a world point (its offset along the axis dropped), m.
  Eigen::Vector2d toPlane(const Eigen::Vector3d& world) const;
  // Payload point in (u, v) for q (rad), m.
  Eigen::Vector2d tip(const Eigen::VectorXd& q) const;
  // Joint i's origin in (u, v) for q (rad), m; i = dof() gives the payload point.
  Eigen::Vector2d jointPoint(const Eigen::VectorXd& q, int i) const;
};

// The planar picture of the model, or nothing when the model is not planar (a prismatic
// joint, axes not parallel, no joints).
std::optional<PlanarArm> planarArmOf(const RobotModel& model);

enum class Elbow { Up, Down };  // two links: the elbow above / below the other solution's

struct PlanarIkResult {
  bool ok = false;
  Eigen::VectorXd q;      // rad, within the joint limits when ok
  std::string why;        // the reason when not ok, in words with the numbers
  int iterations = 0;     // damped least squares only (0 for the closed form)
  double residual = 0.0;  // m, |tip(q) − target|
};

struct PlanarIkOptions {
  int maxIterations = 200;   // damped least squares cap
  double damping = 1e-3;     // m, the λ of (JJᵀ + λ²I)
  double tolerance = 1e-12;  // m, stop when |tip − target| is below
};

// Joint angles that put the payload point at `target` (m, (u, v) of the plane). `guess`
// (rad, dof entries; empty = zeros) picks among the 2π-shifted angles (the one nearest the
// guess within the limits) and starts the iteration for more than two links; `elbow` is
// used for two links only. Never throws for an unreachable point: ok = false and `why`.
PlanarIkResult planarInverseKinematics(const PlanarArm& arm, const Eigen::Vector2d& target, Elbow elbow,
                                       const Eigen::VectorXd& guess = {},
                                       const PlanarIkOptions& options = {});

}  // namespace payload
