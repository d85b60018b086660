#pragma once

// What the dynamics algorithms need from a RobotModel, precomputed once in double:
// per joint the pieces of its transform, per body its inertia about the body origin.
// The payload (a point mass mp at model.payloadOffset in the tip body frame) is added to
// the tip body at evaluation time, never stored.

#include "core/model/RobotModel.hpp"

#include <vector>

namespace payload {

struct JointConstants {
  bool prismatic = false;
  Eigen::Vector3d axis = Eigen::Vector3d::UnitZ();  // unit, joint (= body) frame
  // Rotation parent → body frame at angle q (revolute): R(q) = A0 + sin q·A1 + (1 − cos q)·A2,
  // i.e. placement.linear() · Rodrigues(axis, q) split by trigonometric factor.
  Eigen::Matrix3d A0 = Eigen::Matrix3d::Identity();
  Eigen::Matrix3d A1 = Eigen::Matrix3d::Zero();
  Eigen::Matrix3d A2 = Eigen::Matrix3d::Zero();
  // Body origin in the parent frame: p(q) = p0 + q·pAxis (pAxis = 0 for revolute joints), m.
  Eigen::Vector3d p0 = Eigen::Vector3d::Zero();
  Eigen::Vector3d pAxis = Eigen::Vector3d::Zero();
  double armature = 0.0;  // kg·m² (kg), reflected rotor inertia: τ_i += armature·q̈_i
};

// Mass properties about the body-frame origin, body-frame axes.
struct BodyConstants {
  double m = 0.0;                                // kg
  Eigen::Vector3d h = Eigen::Vector3d::Zero();   // kg·m, first moment m·com
  Eigen::Matrix3d Io = Eigen::Matrix3d::Zero();  // kg·m², rotational inertia about the origin
};

struct ChainConstants {
  std::vector<JointConstants> joints;
  std::vector<BodyConstants> bodies;
  Eigen::Vector3d payloadOffset = Eigen::Vector3d::Zero();  // m, tip body frame

  // Throws ModelError when the model is empty, inconsistent or has a zero joint axis.
  static ChainConstants fromModel(const RobotModel& model);

  int dof() const { return static_cast<int>(joints.size()); }
  // The tip body's inertia with the payload point mass mp (kg) added at payloadOffset.
  BodyConstants tipWithPayload(double mp) const;
};

}  // namespace payload
