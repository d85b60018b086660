// The Hessian of the costate term by forward mode over the reverse sweep
// (DerivativeEngine::costateHessianReverse, what costateTerms uses) against the
// second-order forward-mode Hessian (costateHessian, Dual2) of the same ψ, on five arms
// with revolute and prismatic joints, random states, payloads and linear q̈ maps A.

#include "core/dynamics/DerivativeEngine.hpp"
#include "core/dynamics/Rnea.hpp"
#include "core/dynamics/RneaAdjoint.hpp"
#include "tests/core/dynamics/DynamicsTestModels.hpp"

#include <gtest/gtest.h>

#include <random>
#include <string>
#include <vector>

using namespace payload;

namespace {

TEST(CostateHessian, ForwardOverReverseEqualsSecondOrderForwardMode) {
  const std::vector<std::pair<std::string, RobotModel>> arms = {
      {"twolink-urdf", testmodels::loadRepoModel("twolink")},
      {"threelink-urdf", testmodels::loadRepoModel("threelink")},
      {"puma560-urdf", testmodels::loadRepoModel("puma560")},
      {"spatial-6-prismatic-in-code", testmodels::makeRandomSpatialModel(6, 41, true)},
      {"spatial-9-prismatic-in-code", testmodels::makeRandomSpatialModel(9, 42, true)}};
  std::mt19937 rng(5);
  std::uniform_real_distribution<double> u(-1.0, 1.0), mass(0.0, 5.0);
  for (const auto& [name, model] : arms) {
    SCOPED_TRACE(name);
    const int n = model.dof();
    const DynamicsModel dynamics(model);
    auto engine = DerivativeEngine::create(dynamics);
    DynamicsData<double> data(dynamics);
    RneaAdjointData adjoint(n);
    for (int trial = 0; trial < 3; ++trial) {
      Eigen::VectorXd q(n), qd(n), a0(n), mu(n);
      Eigen::MatrixXd A(n, 2 * n);
      for (int i = 0; i < n; ++i) {
        q(i) = 3.0 * u(rng);
        qd(i) = 2.0 * u(rng);
        a0(i) = 5.0 * u(rng);
        mu(i) = u(rng);
        for (int j = 0; j < 2 * n; ++j) A(i, j) = 4.0 * u(rng);
      }
      const double mp = mass(rng);
      Eigen::MatrixXd reference(2 * n, 2 * n), reverse(2 * n, 2 * n), dDmu_dX;
      engine->costateHessian(dynamics, q, qd, a0, A, mu, mp, reference);
      const Eigen::VectorXd zero = Eigen::VectorXd::Zero(n);
      rneaJacobianReverse(dynamics, data, adjoint, q, zero, mu, mp, Eigen::Vector3d::Zero(), dDmu_dX);
      engine->costateHessianReverse(dynamics, q, qd, a0, A, mu, mp, dDmu_dX, reverse);
      const double scale = std::max(1.0, reference.cwiseAbs().maxCoeff());
      EXPECT_LT((reverse - reference).cwiseAbs().maxCoeff(), 1e-11 * scale) << "trial " << trial;
      EXPECT_EQ((reverse - reverse.transpose()).cwiseAbs().maxCoeff(), 0.0);
      // Without the Aᵀ ∂(Dμ)/∂X term the result is not the Hessian (the term matters).
      Eigen::MatrixXd withoutPath(2 * n, 2 * n);
      engine->costateHessianReverse(dynamics, q, qd, a0, A, mu, mp, Eigen::MatrixXd::Zero(n, 2 * n), withoutPath);
      EXPECT_GT((withoutPath - reference).cwiseAbs().maxCoeff(), 1e-6 * scale);
    }
  }
}

}  // namespace
