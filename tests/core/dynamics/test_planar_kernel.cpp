// The planar kernel (core/dynamics/Planar.hxx) against the spatial algorithms, its
// independent expectation: on chains of revolute joints about parallel axes, built with
// random placements (rotations and out-of-plane offsets), flipped axes, a common normal in
// no coordinate direction, full inertia tensors and gravity out of the plane, every quantity
// the solver uses — τ, D(q), the reverse-sweep gradient and Jacobian, the costate terms with
// their Hessian, both Hessian engines — must agree with RobotModel::dynamicsKernel =
// Spatial to round-off. And the kernel must be chosen only where it is exact.

#include "core/dynamics/Crba.hpp"
#include "core/dynamics/DerivativeEngine.hpp"
#include "core/dynamics/DynamicsWorkspace.hpp"
#include "core/dynamics/ForwardDynamics.hpp"
#include "core/dynamics/Rnea.hpp"
#include "core/dynamics/RneaAdjoint.hpp"
#include "tests/core/dynamics/DynamicsTestModels.hpp"

#include <gtest/gtest.h>

#include <random>
#include <string>
#include <vector>

using namespace payload;

namespace {

// A chain of n revolute joints whose axes are all parallel after the placements: joint 0's
// axis and placement are random; joint i's placement is random and its axis is ± the
// previous axis seen in its frame (minus on every joint in `flipped`).
RobotModel makeRandomPlanarModel(int n, unsigned seed, const std::vector<int>& flipped) {
  RobotModel m = testmodels::makeRandomSpatialModel(n, seed);
  m.name = std::string("random-planar-").append(std::to_string(n));
  std::mt19937 rng(seed + 1000);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  Eigen::Vector3d nPrev = m.joints[0].axis;  // the normal in body 0's frame
  for (int i = 1; i < n; ++i) {
    Joint& j = m.joints[static_cast<std::size_t>(i)];
    const Eigen::Vector3d nBody = j.placement.linear().transpose() * nPrev;
    bool flip = false;
    for (int f : flipped) flip = flip || f == i;
    j.axis = flip ? Eigen::Vector3d(-nBody) : nBody;
    j.type = i % 2 == 0 ? JointType::Continuous : JointType::Revolute;
    nPrev = nBody;
  }
  for (int i = 0; i < n; ++i) m.joints[static_cast<std::size_t>(i)].armature = 0.01 * (i % 3);  // kg·m², some 0
  m.gravity = Eigen::Vector3d(0.7, -1.9, -9.5);  // m/s², not in the plane
  return m;
}

RobotModel spatialCopy(const RobotModel& model) {
  RobotModel s = model;
  s.dynamicsKernel = DynamicsKernel::Spatial;
  return s;
}

double gap(const Eigen::MatrixXd& a, const Eigen::MatrixXd& b) {
  return (a - b).cwiseAbs().maxCoeff() / std::max(1.0, b.cwiseAbs().maxCoeff());
}

std::vector<std::pair<std::string, RobotModel>> planarArms() {
  return {{"twolink-urdf", testmodels::loadRepoModel("twolink")},
          {"twolink-in-code", testmodels::makeTwoLinkModel()},
          {"planar-3-flipped", makeRandomPlanarModel(3, 11, {2})},
          {"planar-5-flipped", makeRandomPlanarModel(5, 12, {1, 4})},
          {"planar-8", makeRandomPlanarModel(8, 13, {})}};
}

TEST(PlanarKernel, ChosenExactlyForParallelRevoluteAxes) {
  for (const auto& [name, model] : planarArms()) {
    SCOPED_TRACE(name);
    EXPECT_STREQ(dynamicsKernelName(model), "planar");
    EXPECT_STREQ(dynamicsKernelName(spatialCopy(model)), "spatial");
  }
  EXPECT_STREQ(dynamicsKernelName(testmodels::loadRepoModel("threelink")), "spatial");  // waist ⟂ shoulder
  EXPECT_STREQ(dynamicsKernelName(testmodels::loadRepoModel("puma560")), "spatial");
  EXPECT_STREQ(dynamicsKernelName(testmodels::makeRandomSpatialModel(4, 3)), "spatial");
  // An axis tilted by 1e-6 rad is not parallel: the planar kernel would drop its terms.
  RobotModel tilted = makeRandomPlanarModel(4, 14, {});
  tilted.joints[2].axis = (tilted.joints[2].axis + 1e-6 * tilted.joints[2].axis.unitOrthogonal()).normalized();
  EXPECT_STREQ(dynamicsKernelName(tilted), "spatial");
  // A mirrored placement (det = −1) keeps the axes parallel but turns the plane over: spatial.
  RobotModel mirrored = makeRandomPlanarModel(3, 15, {});
  mirrored.joints[1].placement.linear() *= -1.0;
  mirrored.joints[1].axis = -mirrored.joints[1].axis;
  EXPECT_STREQ(dynamicsKernelName(mirrored), "spatial");
  // A prismatic joint, even perpendicular to the normal, takes the spatial kernel.
  RobotModel prismatic = testmodels::makeTwoLinkModel();
  prismatic.joints[1].type = JointType::Prismatic;
  prismatic.joints[1].axis = Eigen::Vector3d::UnitX();
  EXPECT_STREQ(dynamicsKernelName(prismatic), "spatial");
}

TEST(PlanarKernel, AgreesWithTheSpatialAlgorithms) {
  std::mt19937 rng(2027);
  std::uniform_real_distribution<double> u(-1.0, 1.0), mass(0.0, 5.0);
  for (const auto& [name, planarModel] : planarArms()) {
    SCOPED_TRACE(name);
    const RobotModel spatialModel = spatialCopy(planarModel);
    const int n = planarModel.dof();
    const DynamicsModel dynamicsP(planarModel), dynamicsS(spatialModel);
    DynamicsData<double> dataP(dynamicsP), dataS(dynamicsS);
    ASSERT_TRUE(dynamicsP.planar.has_value());
    ASSERT_FALSE(dynamicsS.planar.has_value());
    RneaAdjointData adjP(n), adjS(n);
    DynamicsWorkspace wsP(planarModel), wsS(spatialModel);
    CostateTerms termsP(n), termsS(n);
    auto engineP = DerivativeEngine::create(dynamicsP);
    auto engineS = DerivativeEngine::create(dynamicsS);
    for (int trial = 0; trial < 4; ++trial) {
      Eigen::VectorXd q(n), qd(n), qdd(n), mu(n), U(n), lambda2(n);
      for (int i = 0; i < n; ++i) {
        q(i) = 3.0 * u(rng);
        qd(i) = 2.0 * u(rng);
        qdd(i) = 5.0 * u(rng);
        mu(i) = u(rng);
        U(i) = 20.0 * u(rng);
        lambda2(i) = u(rng);
      }
      const double mp = trial == 0 ? 0.0 : mass(rng);

      rnea(dynamicsP, dataP, q, qd, qdd, mp);
      rnea(dynamicsS, dataS, q, qd, qdd, mp);
      EXPECT_LT(gap(dataP.tau, dataS.tau), 1e-12) << "tau";
      crba(dynamicsP, dataP, q, mp);
      crba(dynamicsS, dataS, q, mp);
      EXPECT_LT(gap(dataP.D, dataS.D), 1e-12) << "D";

      Eigen::VectorXd gradP, gradS;
      const double psiP = rneaGradient(dynamicsP, dataP, adjP, q, qd, qdd, mp, planarModel.gravity, mu, gradP);
      const double psiS =
          rneaGradient(dynamicsS, dataS, adjS, q, qd, qdd, mp, spatialModel.gravity, mu, gradS);
      EXPECT_NEAR(psiP, psiS, 1e-12 * std::max(1.0, std::abs(psiS)));
      EXPECT_LT(gap(gradP, gradS), 1e-12) << "gradient";
      Eigen::MatrixXd jacP, jacS;
      rneaJacobianReverse(dynamicsP, dataP, adjP, q, qd, qdd, mp, planarModel.gravity, jacP);
      rneaJacobianReverse(dynamicsS, dataS, adjS, q, qd, qdd, mp, spatialModel.gravity, jacS);
      EXPECT_LT(gap(jacP, jacS), 1e-12) << "dtau/dX";

      costateTerms(wsP, q, qd, U, lambda2, mp, termsP, true);
      costateTerms(wsS, q, qd, U, lambda2, mp, termsS, true);
      EXPECT_LT(gap(termsP.qdd, termsS.qdd), 1e-11) << "qdd";
      EXPECT_LT(gap(termsP.dqdd_dq, termsS.dqdd_dq), 1e-11) << "dqdd/dq";
      EXPECT_LT(gap(termsP.dqdd_dqd, termsS.dqdd_dqd), 1e-11) << "dqdd/dqd";
      EXPECT_LT(gap(termsP.Z, termsS.Z), 1e-11) << "Z";
      EXPECT_LT(gap(termsP.g, termsS.g), 1e-11) << "g";
      EXPECT_LT(gap(termsP.dg_dX, termsS.dg_dX), 1e-10) << "dg/dX (Hessian)";
      EXPECT_LT(gap(termsP.dZlambda_dq, termsS.dZlambda_dq), 1e-11) << "d(Z lambda2)/dq";

      // The second-order forward-mode engine (Dual2) runs the planar kernel too.
      Eigen::MatrixXd A = Eigen::MatrixXd::Random(n, 2 * n), HP(2 * n, 2 * n), HS(2 * n, 2 * n);
      engineP->costateHessian(dynamicsP, q, qd, qdd, A, mu, mp, HP);
      engineS->costateHessian(dynamicsS, q, qd, qdd, A, mu, mp, HS);
      EXPECT_LT(gap(HP, HS), 1e-10) << "Dual2 Hessian";
    }
  }
}

}  // namespace
