// The exact (AD) derivatives of costateTerms against central differences of the double
// dynamics: first order from forwardDynamics, second order from the first-order terms.
#include "core/dynamics/ForwardDynamics.hpp"
#include "tests/core/dynamics/DynamicsTestModels.hpp"

#include <gtest/gtest.h>

#include <functional>
#include <random>

using namespace payload;

namespace {

// ‖a − b‖max ≤ tol · max(1, ‖b‖max).
::testing::AssertionResult closeRelative(const Eigen::MatrixXd& a, const Eigen::MatrixXd& b, double tol) {
  if (a.rows() != b.rows() || a.cols() != b.cols()) return ::testing::AssertionFailure() << "size mismatch";
  const double scale = std::max(1.0, b.cwiseAbs().maxCoeff());
  const double err = (a - b).cwiseAbs().maxCoeff();
  if (err <= tol * scale) return ::testing::AssertionSuccess();
  return ::testing::AssertionFailure() << "max error " << err << " > " << tol << " × " << scale << "\nAD:\n"
                                       << a << "\nFD:\n"
                                       << b;
}

// Fourth-order central-difference Jacobian of f: R^m → R^k at x (truncation O(h⁴); the
// PUMA's small wrist inertias make q̈ large, so round-off needs h well above 1e-6).
Eigen::MatrixXd centralJacobian(const std::function<Eigen::VectorXd(const Eigen::VectorXd&)>& f,
                                const Eigen::VectorXd& x, double h) {
  const Eigen::VectorXd f0 = f(x);
  Eigen::MatrixXd J(f0.size(), x.size());
  const auto at = [&](int j, double step) {
    Eigen::VectorXd xs = x;
    xs(j) += step;
    return f(xs);
  };
  for (int j = 0; j < x.size(); ++j)
    J.col(j) = (8.0 * (at(j, h) - at(j, -h)) - (at(j, 2 * h) - at(j, -2 * h))) / (12.0 * h);
  return J;
}

struct Case {
  std::string name;
  RobotModel model;
  double torqueScale;  // N·m, size of the random U
};

std::vector<Case> cases() {
  return {{"twolink-in-code", testmodels::makeTwoLinkModel(), 50.0},
          {"twolink-urdf", testmodels::loadRepoModel("twolink"), 50.0},
          {"threelink-urdf", testmodels::loadRepoModel("threelink"), 20.0},
          {"puma560-urdf", testmodels::loadRepoModel("puma560"), 5.0},
          {"spatial-3-in-code", testmodels::makeRandomSpatialModel(3, 21), 5.0},
          {"spatial-6-prismatic-in-code", testmodels::makeRandomSpatialModel(6, 22, true), 5.0},
          {"spatial-8-in-code", testmodels::makeRandomSpatialModel(8, 23), 5.0}};
}

TEST(CostateTerms, MatchCentralDifferences) {
  std::mt19937 rng(2024);
  std::uniform_real_distribution<double> u(-1.0, 1.0), mass(0.0, 5.0);
  for (const Case& c : cases()) {
    SCOPED_TRACE(c.name);
    const RobotModel& model = c.model;
    const int n = model.dof();
    DynamicsWorkspace ws(model);
    DynamicsWorkspace wsFd(model);
    CostateTerms terms(n), fdTerms(n);
    for (int trial = 0; trial < 4; ++trial) {
      Eigen::VectorXd q(n), qd(n), U(n), lambda2(n);
      for (int i = 0; i < n; ++i) {
        q(i) = 3.0 * u(rng);
        qd(i) = 2.0 * u(rng);
        U(i) = c.torqueScale * u(rng);
        lambda2(i) = u(rng);
      }
      const double mp = mass(rng);
      costateTerms(ws, q, qd, U, lambda2, mp, terms, true);

      Eigen::VectorXd qdd;
      forwardDynamics(wsFd, q, qd, U, mp, qdd);
      EXPECT_TRUE(closeRelative(terms.qdd, qdd, 1e-12));

      const double h = 1e-4;
      const auto qddOfQ = [&](const Eigen::VectorXd& x) {
        Eigen::VectorXd a;
        forwardDynamics(wsFd, x, qd, U, mp, a);
        return a;
      };
      const auto qddOfQd = [&](const Eigen::VectorXd& x) {
        Eigen::VectorXd a;
        forwardDynamics(wsFd, q, x, U, mp, a);
        return a;
      };
      const auto qddOfU = [&](const Eigen::VectorXd& x) {
        Eigen::VectorXd a;
        forwardDynamics(wsFd, q, qd, x, mp, a);
        return a;
      };
      EXPECT_TRUE(closeRelative(terms.dqdd_dq, centralJacobian(qddOfQ, q, h), 1e-6));
      EXPECT_TRUE(closeRelative(terms.dqdd_dqd, centralJacobian(qddOfQd, qd, h), 1e-6));
      EXPECT_TRUE(closeRelative(terms.Z, centralJacobian(qddOfU, U, h), 1e-6));

      Eigen::VectorXd X(2 * n);
      X << q, qd;
      // φ = λ2ᵀ q̈ and its gradient g.
      const auto phiOfX = [&](const Eigen::VectorXd& x) {
        Eigen::VectorXd a;
        forwardDynamics(wsFd, x.head(n), x.tail(n), U, mp, a);
        return Eigen::VectorXd::Constant(1, lambda2.dot(a));
      };
      EXPECT_TRUE(closeRelative(terms.g, centralJacobian(phiOfX, X, h).transpose(), 1e-6));
      // ∂g/∂X by differences of the first-order g.
      const auto gOfX = [&](const Eigen::VectorXd& x) {
        costateTerms(wsFd, x.head(n), x.tail(n), U, lambda2, mp, fdTerms, false);
        return Eigen::VectorXd(fdTerms.g);
      };
      const Eigen::MatrixXd dgFd = centralJacobian(gOfX, X, h);
      EXPECT_TRUE(closeRelative(terms.dg_dX, dgFd, 1e-6));
      EXPECT_TRUE(closeRelative(terms.dg_dX, terms.dg_dX.transpose(), 1e-12));
      // ∂(Z λ2)/∂q by differences of Z from forwardDynamicsNZ.
      const auto zLambdaOfQ = [&](const Eigen::VectorXd& x) {
        Eigen::VectorXd N;
        Eigen::MatrixXd Z;
        forwardDynamicsNZ(wsFd, x, qd, mp, N, Z);
        return Eigen::VectorXd(Z * lambda2);
      };
      EXPECT_TRUE(closeRelative(terms.dZlambda_dq, centralJacobian(zLambdaOfQ, q, h), 1e-6));

      // The first-order call gives the same first-order terms.
      CostateTerms first(n);
      costateTerms(wsFd, q, qd, U, lambda2, mp, first, false);
      EXPECT_TRUE(closeRelative(first.dqdd_dq, terms.dqdd_dq, 1e-13));
      EXPECT_TRUE(closeRelative(first.g, terms.g, 1e-13));
      ForwardDynamicsDerivatives fdd;
      forwardDynamicsDerivatives(wsFd, q, qd, U, mp, fdd);
      EXPECT_TRUE(closeRelative(fdd.dqdd_dqd, terms.dqdd_dqd, 1e-13));
      EXPECT_TRUE(closeRelative(fdd.Z, terms.Z, 1e-13));
    }
  }
}

}  // namespace
