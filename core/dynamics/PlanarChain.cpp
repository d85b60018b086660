#include "core/dynamics/PlanarChain.hpp"

#include <cmath>

namespace payload {

namespace {

constexpr double kParallelTolerance = 1e-12;  // |axis × n| below which two unit axes are parallel

// An orthonormal pair e1, e2 with e1 × e2 = N (N unit).
Eigen::Matrix<double, 3, 2> planeBasis(const Eigen::Vector3d& N) {
  const Eigen::Vector3d helper = std::abs(N.x()) < 0.9 ? Eigen::Vector3d::UnitX() : Eigen::Vector3d::UnitY();
  const Eigen::Vector3d e1 = N.cross(helper).normalized();
  Eigen::Matrix<double, 3, 2> E;
  E.col(0) = e1;
  E.col(1) = N.cross(e1);
  return E;
}

}  // namespace

std::optional<PlanarChain> PlanarChain::forModel(const RobotModel& model, const ChainConstants& chain) {
  if (model.dynamicsKernel == DynamicsKernel::Spatial) return std::nullopt;
  return detect(model, chain);
}

std::optional<PlanarChain> PlanarChain::detect(const RobotModel& model, const ChainConstants& chain) {
  const int n = chain.dof();
  if (n == 0 || static_cast<int>(model.joints.size()) != n) return std::nullopt;
  for (const JointConstants& jc : chain.joints)
    if (jc.prismatic) return std::nullopt;

  PlanarChain planar;
  planar.joints.resize(static_cast<std::size_t>(n));
  planar.bodies.resize(static_cast<std::size_t>(n));
  // The common normal in the root frame: joint 0's axis after its placement.
  const Eigen::Matrix3d P0 = model.joints[0].placement.linear();
  const Eigen::Vector3d N = (P0 * chain.joints[0].axis).normalized();
  planar.rootBasis = planeBasis(N);

  Eigen::Matrix<double, 3, 2> Eparent = planar.rootBasis;
  Eigen::Vector3d nParent = N;
  for (int i = 0; i < n; ++i) {
    const auto k = static_cast<std::size_t>(i);
    const Eigen::Matrix3d P = model.joints[k].placement.linear();
    if (!(P.determinant() > 0.0)) return std::nullopt;  // a reflection would turn the plane over
    const Eigen::Vector3d& axis = chain.joints[k].axis;  // unit
    const Eigen::Vector3d nBody = P.transpose() * nParent;
    if (axis.cross(nBody).norm() > kParallelTolerance) return std::nullopt;
    PlanarJoint& pj = planar.joints[k];
    pj.sigma = axis.dot(nBody) > 0.0 ? 1.0 : -1.0;
    pj.p = Eparent.transpose() * chain.joints[k].p0;
    pj.armature = chain.joints[k].armature;
    const Eigen::Matrix<double, 3, 2> Ebody = P.transpose() * Eparent;
    const BodyConstants& b = chain.bodies[k];
    PlanarBody& pb = planar.bodies[k];
    pb.m = b.m;
    pb.h = Ebody.transpose() * b.h;
    pb.Izz = nBody.dot(b.Io * nBody);
    Eparent = Ebody;
    nParent = nBody;
  }
  planar.payloadOffset = Eparent.transpose() * chain.payloadOffset;
  return planar;
}

}  // namespace payload
