// The reverse sweep of RneaAdjoint against two independent expectations: the forward-mode
// AD costate terms (costateTerms' g) and central differences of ψ = μᵀ τ(q, q̇, q̈).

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

struct Case {
  std::string name;
  RobotModel model;
};

std::vector<Case> cases() {
  return {{"twolink-urdf", testmodels::loadRepoModel("twolink")},
          {"threelink-urdf", testmodels::loadRepoModel("threelink")},
          {"puma560-urdf", testmodels::loadRepoModel("puma560")},
          {"spatial-6-prismatic-in-code", testmodels::makeRandomSpatialModel(6, 31, true)},
          {"spatial-9-prismatic-in-code", testmodels::makeRandomSpatialModel(9, 32, true)}};
}

double maxRelativeGap(const Eigen::VectorXd& a, const Eigen::VectorXd& b) {
  return (a - b).cwiseAbs().maxCoeff() / std::max(1.0, b.cwiseAbs().maxCoeff());
}

TEST(RneaAdjoint, GradientMatchesForwardModeAndCentralDifferences) {
  std::mt19937 rng(77);
  std::uniform_real_distribution<double> u(-1.0, 1.0), mass(0.0, 5.0);
  for (const Case& c : cases()) {
    SCOPED_TRACE(c.name);
    const RobotModel& model = c.model;
    const int n = model.dof();
    const DynamicsModel dynamics(model);
    DynamicsData<double> data(dynamics);
    RneaAdjointData adjoint(n);
    for (int trial = 0; trial < 4; ++trial) {
      Eigen::VectorXd q(n), qd(n), qdd(n), mu(n);
      for (int i = 0; i < n; ++i) {
        q(i) = 3.0 * u(rng);
        qd(i) = 2.0 * u(rng);
        qdd(i) = 5.0 * u(rng);
        mu(i) = u(rng);
      }
      const double mp = mass(rng);
      Eigen::VectorXd grad;
      const double psi = rneaGradient(dynamics, data, adjoint, q, qd, qdd, mp, model.gravity, mu, grad);
      ASSERT_EQ(grad.size(), 2 * n);

      // ψ itself is μᵀ τ of a plain RNEA call.
      DynamicsData<double> plain(dynamics);
      rnea(dynamics, plain, q, qd, qdd, mp);
      EXPECT_NEAR(psi, mu.dot(plain.tau), 1e-12 * std::max(1.0, std::abs(psi)));

      // Central differences of ψ along each coordinate of X = [q; q̇] (h = 1e-5: error ~h²).
      auto psiAt = [&](const Eigen::VectorXd& x, const Eigen::VectorXd& xd) {
        rnea(dynamics, plain, x, xd, qdd, mp);
        return mu.dot(plain.tau);
      };
      Eigen::VectorXd differences(2 * n);
      const double h = 1e-5;
      for (int j = 0; j < n; ++j) {
        Eigen::VectorXd qp = q, qm = q, qdp = qd, qdm = qd;
        qp(j) += h;
        qm(j) -= h;
        qdp(j) += h;
        qdm(j) -= h;
        differences(j) = (psiAt(qp, qd) - psiAt(qm, qd)) / (2.0 * h);
        differences(n + j) = (psiAt(q, qdp) - psiAt(q, qdm)) / (2.0 * h);
      }
      EXPECT_LT(maxRelativeGap(grad, differences), 1e-7);
    }
  }
}

TEST(RneaAdjoint, CostateGradientEqualsTheForwardModeCostateTerms) {
  std::mt19937 rng(78);
  std::uniform_real_distribution<double> u(-1.0, 1.0), mass(0.0, 5.0);
  for (const Case& c : cases()) {
    SCOPED_TRACE(c.name);
    const RobotModel& model = c.model;
    const int n = model.dof();
    DynamicsWorkspace reverse(model), forward(model);
    CostateTerms terms(n);
    for (int trial = 0; trial < 4; ++trial) {
      Eigen::VectorXd q(n), qd(n), U(n), lambda2(n);
      for (int i = 0; i < n; ++i) {
        q(i) = 3.0 * u(rng);
        qd(i) = 2.0 * u(rng);
        U(i) = 5.0 * u(rng);
        lambda2(i) = u(rng);
      }
      const double mp = mass(rng);
      Eigen::VectorXd qdd, g;
      costateGradient(reverse, q, qd, U, lambda2, mp, qdd, g);
      costateTerms(forward, q, qd, U, lambda2, mp, terms, false);
      EXPECT_LT(maxRelativeGap(qdd, terms.qdd), 1e-12);
      EXPECT_LT(maxRelativeGap(g, terms.g), 1e-10);
    }
  }
}

}  // namespace
