// The mass matrix D(q) and gravity vector G(q) against orocos-kdl's ChainDynParam, with the
// KDL chain built from the same RobotModel (a second, independent implementation).
#include "core/dynamics/ForwardDynamics.hpp"
#include "tests/core/dynamics/DynamicsTestModels.hpp"
#include "tests/support/KdlChain.hpp"

#include <gtest/gtest.h>
#include <kdl/chain.hpp>
#include <kdl/chaindynparam.hpp>
#include <kdl/jntarray.hpp>
#include <kdl/jntspaceinertiamatrix.hpp>

#include <random>

using namespace payload;

namespace {

using payload::testing::toKdl;  // tests/support/KdlChain.hpp
using payload::testing::toKdlChain;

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
    massMatrix(ws, q.data, mp, D);
    biasForces(ws, q.data, Eigen::VectorXd::Zero(n), mp, G);
    EXPECT_LE((D - Dk.data).cwiseAbs().maxCoeff(), 1e-9) << model.name << " D at q = " << q.data.transpose();
    EXPECT_LE((G - gk.data).cwiseAbs().maxCoeff(), 1e-9) << model.name << " G at q = " << q.data.transpose();
  }
}

TEST(KdlPeer, Puma560FromUrdf) { expectAgreesWithKdl(testmodels::loadRepoModel("puma560")); }
TEST(KdlPeer, ThreeLinkFromUrdf) { expectAgreesWithKdl(testmodels::loadRepoModel("threelink")); }
TEST(KdlPeer, SpatialChainInCode) { expectAgreesWithKdl(testmodels::makeRandomSpatialModel(6, 41, true)); }

}  // namespace
