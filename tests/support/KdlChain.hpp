#pragma once

// A RobotModel as an orocos-kdl chain (test-only peer). One KDL segment per moving body: the
// joint sits at the placement origin of the parent frame with its axis in the parent frame;
// the segment tip is the body frame; the inertia (about the centre of mass, body axes) is
// given in the body frame. The payload is a point mass added to the tip segment. Rotor
// inertia (Joint::armature) has no KDL counterpart: models with it are not comparable.

#include "core/model/RobotModel.hpp"

#include <kdl/chain.hpp>

#include <Eigen/Core>

namespace payload::testing {

inline KDL::Vector toKdl(const Eigen::Vector3d& v) { return KDL::Vector(v.x(), v.y(), v.z()); }

inline KDL::Rotation toKdl(const Eigen::Matrix3d& R) {
  return KDL::Rotation(R(0, 0), R(0, 1), R(0, 2), R(1, 0), R(1, 1), R(1, 2), R(2, 0), R(2, 1), R(2, 2));
}

inline KDL::Chain toKdlChain(const RobotModel& model, double mp) {
  KDL::Chain chain;
  for (int i = 0; i < model.dof(); ++i) {
    const Joint& j = model.joints[i];
    const Eigen::Matrix3d Rp = j.placement.linear();
    const Eigen::Vector3d pp = j.placement.translation();
    const KDL::Joint::JointType type =
        j.type == JointType::Prismatic ? KDL::Joint::TransAxis : KDL::Joint::RotAxis;
    const KDL::Joint joint(j.name, toKdl(pp), toKdl(Eigen::Vector3d(Rp * j.axis.normalized())), type);
    const BodyInertia& b = model.bodies[i];
    const Eigen::Matrix3d& I = b.inertiaAtCom;
    KDL::RigidBodyInertia inertia(
        b.mass, toKdl(b.com), KDL::RotationalInertia(I(0, 0), I(1, 1), I(2, 2), I(0, 1), I(0, 2), I(1, 2)));
    if (i == model.dof() - 1) inertia = inertia + KDL::RigidBodyInertia(mp, toKdl(model.payloadOffset));
    chain.addSegment(KDL::Segment(j.childLink, joint, KDL::Frame(toKdl(Rp), toKdl(pp)), inertia));
  }
  return chain;
}

}  // namespace payload::testing
