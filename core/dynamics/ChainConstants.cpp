#include "core/dynamics/ChainConstants.hpp"

#include <cmath>
#include <string>

namespace payload {

namespace {

Eigen::Matrix3d skew(const Eigen::Vector3d& a) {
  Eigen::Matrix3d K;
  K << 0.0, -a.z(), a.y(), a.z(), 0.0, -a.x(), -a.y(), a.x(), 0.0;
  return K;
}

// Inertia about the origin of a mass m at c with inertia Ic about c (parallel axes).
Eigen::Matrix3d inertiaAboutOrigin(double m, const Eigen::Vector3d& c, const Eigen::Matrix3d& Ic) {
  return Ic + m * (c.squaredNorm() * Eigen::Matrix3d::Identity() - c * c.transpose());
}

}  // namespace

ChainConstants ChainConstants::fromModel(const RobotModel& model) {
  const std::string where = "dynamics: model '" + model.name + "'" +
                            (model.sourceFile.empty() ? std::string() : " (" + model.sourceFile + ")");
  if (model.joints.empty()) throw ModelError(where + " has no actuated joints");
  if (model.joints.size() != model.bodies.size())
    throw ModelError(where + " has " + std::to_string(model.joints.size()) + " joints but " +
                     std::to_string(model.bodies.size()) + " bodies");
  ChainConstants c;
  c.payloadOffset = model.payloadOffset;
  c.joints.resize(model.joints.size());
  c.bodies.resize(model.bodies.size());
  for (std::size_t i = 0; i < model.joints.size(); ++i) {
    const Joint& joint = model.joints[i];
    const double norm = joint.axis.norm();
    if (!(norm > 1e-12)) throw ModelError(where + ": joint '" + joint.name + "' has a zero axis");
    JointConstants& jc = c.joints[i];
    jc.prismatic = joint.type == JointType::Prismatic;
    if (!(joint.armature >= 0.0) || !std::isfinite(joint.armature)) {
      throw ModelError(where + ": joint '" + joint.name + "' has a negative or non-finite armature");
    }
    jc.armature = joint.armature;
    jc.axis = joint.axis / norm;
    const Eigen::Matrix3d Rp = joint.placement.linear();
    jc.p0 = joint.placement.translation();
    if (jc.prismatic) {
      jc.A0 = Rp;
      jc.pAxis = Rp * jc.axis;
    } else {
      const Eigen::Matrix3d K = skew(jc.axis);
      jc.A0 = Rp;
      jc.A1 = Rp * K;
      jc.A2 = Rp * K * K;
    }
    const BodyInertia& b = model.bodies[i];
    if (!(b.mass >= 0.0)) throw ModelError(where + ": link '" + joint.childLink + "' has a negative mass");
    c.bodies[i].m = b.mass;
    c.bodies[i].h = b.mass * b.com;
    c.bodies[i].Io = inertiaAboutOrigin(b.mass, b.com, b.inertiaAtCom);
  }
  return c;
}

BodyConstants ChainConstants::tipWithPayload(double mp) const {
  BodyConstants b = bodies.back();
  b.m += mp;
  b.h += mp * payloadOffset;
  b.Io += inertiaAboutOrigin(mp, payloadOffset, Eigen::Matrix3d::Zero());
  return b;
}

}  // namespace payload
