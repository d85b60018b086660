#pragma once

// Test-side forward kinematics written from the RobotModel chain semantics alone
// (T_i = T_{i-1} · placement_i · motion_i(q_i)), independent of any library code.

#include "core/model/RobotModel.hpp"

#include <Eigen/Geometry>

#include <vector>

namespace payload::test {

// World pose of every body frame T_0 .. T_{n-1}.
inline std::vector<Eigen::Isometry3d> chainFrames(const RobotModel& model, const Eigen::VectorXd& q) {
  std::vector<Eigen::Isometry3d> frames;
  Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
  for (int i = 0; i < model.dof(); ++i) {
    const Joint& joint = model.joints[static_cast<size_t>(i)];
    Eigen::Isometry3d motion = Eigen::Isometry3d::Identity();
    if (joint.type == JointType::Prismatic)
      motion.translation() = joint.axis * q(i);
    else
      motion.linear() = Eigen::AngleAxisd(q(i), joint.axis).toRotationMatrix();
    T = T * joint.placement * motion;
    frames.push_back(T);
  }
  return frames;
}

// World position of the payload point, m.
inline Eigen::Vector3d payloadPoint(const RobotModel& model, const Eigen::VectorXd& q) {
  return chainFrames(model, q).back() * model.payloadOffset;
}

}  // namespace payload::test
