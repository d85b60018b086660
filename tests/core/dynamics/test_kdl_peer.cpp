// The mass matrix D(q) and gravity vector G(q) against orocos-kdl's ChainDynParam, with the
// KDL chain built from the same RobotModel (a second, independent implementation).
#include "core/dynamics/ForwardDynamics.hpp"
#include "tests/core/dynamics/DynamicsTestModels.hpp"

#include <gtest/gtest.h>
#include <kdl/chain.hpp>
#include <kdl/chaindynparam.hpp>
#include <kdl/jntarray.hpp>
#include <kdl/jntspaceinertiamatrix.hpp>

#include <random>

namespace {

using namespace payload;

KDL::Vector toKdl(const Eigen::Vector3d& v) { return KDL::Vector(v.x(), v.y(), v.z()); }

KDL::Rotation toKdl(const Eigen::Matrix3d& R) {
  return KDL::Rotation(R(0, 0), R(0, 1), R(0, 2), R(1, 0), R(1, 1), R(1, 2), R(2, 0), R(2, 1), R(2, 2));
}

// One KDL segment per moving body: the joint sits at the placement origin of the parent
// frame with its axis in the parent frame; the segment tip is the body frame; the inertia
// (about the centre of mass, body axes) is given in the body frame. The payload is a point
// mass added to the tip segment.
KDL::Chain toKdlChain(const RobotModel& model, double mp) {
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

void expectAgreesWithKdl(const RobotModel& model) {
  const int n = model.dof();
  std::mt19937 rng(77);
  std::uniform_real_distribution<double> u(-3.0, 3.0), mass(0.0, 5.0);
  DynamicsWorkspace ws(model);
  Eigen::MatrixXd D;
  Eigen::VectorXd G;
  for (int trial = 0; trial < 50; ++trial) {
    const double mp = mass(rng);
    const KDL::Chain chain = toKdlChain(model, mp);  // ChainDynParam keeps a reference to it
    KDL::ChainDynParam kdl(chain, toKdl(model.gravity));
    KDL::JntArray q(n), gk(n);
    KDL::JntSpaceInertiaMatrix Dk(n);
    for (int i = 0; i < n; ++i) q(i) = u(rng);
    ASSERT_EQ(kdl.JntToMass(q, Dk), 0);
    ASSERT_EQ(kdl.JntToGravity(q, gk), 0);
    massMatrix(model, ws, q.data, mp, D);
    biasForces(model, ws, q.data, Eigen::VectorXd::Zero(n), mp, G);
    EXPECT_LE((D - Dk.data).cwiseAbs().maxCoeff(), 1e-9) << model.name << " D at q = " << q.data.transpose();
    EXPECT_LE((G - gk.data).cwiseAbs().maxCoeff(), 1e-9) << model.name << " G at q = " << q.data.transpose();
  }
}

TEST(KdlPeer, Puma560FromUrdf) { expectAgreesWithKdl(testmodels::loadRepoModel("puma560")); }
TEST(KdlPeer, ThreeLinkFromUrdf) { expectAgreesWithKdl(testmodels::loadRepoModel("threelink")); }
TEST(KdlPeer, SpatialChainInCode) { expectAgreesWithKdl(testmodels::makeRandomSpatialModel(6, 41, true)); }

}  // namespace
