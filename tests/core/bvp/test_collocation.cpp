// The collocation solver against closed-form solutions, its Jacobian against finite
// differences, and its failure modes.
#include "core/bvp/BvpProblem.hpp"
#include "core/bvp/CollocationSolver.hpp"
#include "core/bvp/CollocationSystem.hpp"
#include "core/bvp/MeshRefinement.hpp"

#include "tests/core/bvp/ClosedFormProblems.hpp"

#include <gtest/gtest.h>

#include <atomic>
#include <cmath>
#include <functional>
#include <numbers>

using namespace payload::bvp;

namespace {

using payload::bvptest::Bratu;
using payload::bvptest::Harmonic;

// ε y'' = y, y(0) = 1, y(1) = 0: boundary layer at x = 0, y = sinh((1 − x)/√ε) / sinh(1/√ε).
class BoundaryLayer : public BvpProblem {
 public:
  explicit BoundaryLayer(double epsilon) : epsilon_(epsilon) {}
  int dimension() const override { return 2; }
  void evaluate(double, const Eigen::VectorXd& y, Eigen::VectorXd& f, Eigen::MatrixXd* J) override {
    f.resize(2);
    f << y(1), y(0) / epsilon_;
    if (J) *J << 0, 1, 1 / epsilon_, 0;
  }
  void boundary(const Eigen::VectorXd& ya, const Eigen::VectorXd& yb, Eigen::VectorXd& g, Eigen::MatrixXd* A,
                Eigen::MatrixXd* B) override {
    g.resize(2);
    g << ya(0) - 1.0, yb(0);
    if (A) *A << 1, 0, 0, 0;
    if (B) *B << 0, 0, 1, 0;
  }
  double exact(double x) const {
    const double k = 1 / std::sqrt(epsilon_);
    return std::sinh(k * (1 - x)) / std::sinh(k);
  }

 private:
  double epsilon_;
};

// y'' = y with a condition coupling both ends, y(0) + y(1) = 1, and y'(0) = 0:
// y = cosh t / (1 + cosh 1). Not separated, so the general sparse LU is used.
class CoupledEnds : public BvpProblem {
 public:
  int dimension() const override { return 2; }
  void evaluate(double, const Eigen::VectorXd& y, Eigen::VectorXd& f, Eigen::MatrixXd* J) override {
    f.resize(2);
    f << y(1), y(0);
    if (J) *J << 0, 1, 1, 0;
  }
  void boundary(const Eigen::VectorXd& ya, const Eigen::VectorXd& yb, Eigen::VectorXd& g, Eigen::MatrixXd* A,
                Eigen::MatrixXd* B) override {
    g.resize(2);
    g << ya(0) + yb(0) - 1.0, ya(1);
    if (A) *A << 1, 0, 0, 1;
    if (B) *B << 1, 0, 0, 0;
  }
};

Eigen::VectorXd uniformMesh(double a, double b, int n) { return Eigen::VectorXd::LinSpaced(n, a, b); }

TEST(Collocation, HarmonicMatchesSine) {
  Harmonic problem;
  const Eigen::VectorXd t = uniformMesh(0, std::numbers::pi / 2, 5);
  const Eigen::MatrixXd y = Eigen::MatrixXd::Zero(2, 5);
  const BvpSolution solution = solveCollocation(problem, t, y);
  ASSERT_TRUE(solution.converged()) << solution.message;
  for (double s = 0; s <= std::numbers::pi / 2; s += 0.01) {
    EXPECT_NEAR(solution.sample(s)(0), std::sin(s), 1e-4);
    EXPECT_NEAR(solution.sample(s)(1), std::cos(s), 1e-3);
  }
}

TEST(Collocation, BandedAndSparseFactorisationsAgree) {
  // Separated conditions take the banded LU, coupled ones the sparse LU; both solve.
  Harmonic separated;
  CollocationSystem banded(separated, uniformMesh(0, 1, 6));
  Eigen::VectorXd r;
  ASSERT_TRUE(banded.evaluate(Eigen::MatrixXd::Constant(2, 6, 0.3), r, true));
  EXPECT_TRUE(banded.banded());
  CoupledEnds coupled;
  CollocationSystem sparse(coupled, uniformMesh(0, 1, 6));
  ASSERT_TRUE(sparse.evaluate(Eigen::MatrixXd::Constant(2, 6, 0.3), r, true));
  EXPECT_FALSE(sparse.banded());
  const BvpSolution solution = solveCollocation(coupled, uniformMesh(0, 1, 5), Eigen::MatrixXd::Zero(2, 5));
  ASSERT_TRUE(solution.converged()) << solution.message;
  for (double t = 0; t <= 1.0; t += 0.05)
    EXPECT_NEAR(solution.sample(t)(0), std::cosh(t) / (1 + std::cosh(1.0)), 1e-4);
}

TEST(Collocation, FourthOrderOnUniformMeshes) {
  // With a tolerance so loose that no node is added, the error at the mesh points falls
  // by 2⁴ when h halves.
  Harmonic problem;
  CollocationOptions loose;
  loose.tol = 10.0;
  double errors[2];
  const int sizes[2] = {6, 11};
  for (int k = 0; k < 2; ++k) {
    const Eigen::VectorXd t = uniformMesh(0, std::numbers::pi / 2, sizes[k]);
    const BvpSolution solution = solveCollocation(problem, t, Eigen::MatrixXd::Zero(2, sizes[k]), loose);
    ASSERT_TRUE(solution.converged()) << solution.message;
    ASSERT_EQ(solution.nodes(), sizes[k]);
    double worst = 0;
    for (int i = 0; i < solution.nodes(); ++i)
      worst = std::max(worst, std::abs(solution.y(0, i) - std::sin(solution.t(i))));
    errors[k] = worst;
  }
  EXPECT_NEAR(std::log2(errors[0] / errors[1]), 4.0, 0.3);
}

TEST(Collocation, BratuMatchesClosedForm) {
  // Default tolerance: relative error of the order of relTol = 1e-3 (max y ≈ 0.14).
  Bratu problem(1.0);
  BvpSolution solution = solveCollocation(problem, uniformMesh(0, 1, 4), Eigen::MatrixXd::Zero(2, 4));
  ASSERT_TRUE(solution.converged()) << solution.message;
  EXPECT_LT(solution.stats.maxResidual, 1e-3);
  for (double x = 0; x <= 1.0; x += 0.05) EXPECT_NEAR(solution.sample(x)(0), problem.exact(x), 2e-4);
  // A tight tolerance converges to the closed form.
  CollocationOptions tight;
  tight.tol = 1e-8;
  tight.absTol = 1e-11;
  solution = solveCollocation(problem, uniformMesh(0, 1, 4), Eigen::MatrixXd::Zero(2, 4), tight);
  ASSERT_TRUE(solution.converged()) << solution.message;
  for (double x = 0; x <= 1.0; x += 0.05) EXPECT_NEAR(solution.sample(x)(0), problem.exact(x), 1e-9);
}

TEST(Collocation, BoundaryLayerRefinesWhereTheLayerIs) {
  BoundaryLayer problem(1e-3);
  const BvpSolution solution = solveCollocation(problem, uniformMesh(0, 1, 6), Eigen::MatrixXd::Zero(2, 6));
  ASSERT_TRUE(solution.converged()) << solution.message;
  // The mesh is graded: where |f| is above the threshold absTol/relTol (the layer, x < 0.3)
  // the intervals are much finer than where the solution has decayed (x > 0.6).
  auto meanInterval = [&](double from, double to) {
    int count = 0;
    for (int i = 0; i < solution.nodes(); ++i) count += solution.t(i) >= from && solution.t(i) <= to;
    return (to - from) / std::max(1, count - 1);
  };
  EXPECT_LT(meanInterval(0.0, 0.3), 0.5 * meanInterval(0.6, 1.0));
  for (double x = 0; x <= 1.0; x += 0.01) EXPECT_NEAR(solution.sample(x)(0), problem.exact(x), 2e-3);
}

TEST(Collocation, RefinementAddsAndRemovesNodes) {
  // Interval residuals: loud (one point), very loud (split in five), and a quiet run of
  // three intervals (merged into two); the new values lie on the cubic interpolant (here
  // exact: y = t³).
  const Eigen::VectorXd t = uniformMesh(0, 1, 7);
  Eigen::MatrixXd y(1, 7), f(1, 7);
  for (int i = 0; i < 7; ++i) {
    y(0, i) = std::pow(t(i), 3);
    f(0, i) = 3 * t(i) * t(i);
  }
  Eigen::VectorXd residuals(6);
  residuals << 2e-3, 0.5, 5e-4, 1e-6, 1e-6, 1e-6;
  Eigen::VectorXd newT;
  Eigen::MatrixXd newY;
  refineMesh(t, y, f, residuals, 1e-3, newT, newY);
  ASSERT_EQ(newT.size(), 7 + 1 + 4 - 1);
  EXPECT_NEAR(newT(1), t(0) + 0.5 * (t(1) - t(0)), 1e-15);
  EXPECT_NEAR(newT(3), t(1) + (t(2) - t(1)) / 5, 1e-15);
  EXPECT_NEAR(newT(6), t(1) + 4 * (t(2) - t(1)) / 5, 1e-15);
  EXPECT_NEAR(newT(9), 0.5 * (t(3) + t(6)), 1e-15);
  for (int k = 0; k < newT.size(); ++k) EXPECT_NEAR(newY(0, k), std::pow(newT(k), 3), 1e-14);

  // Split only (the meshes after CollocationOptions::mergeMeshes): the same splits, the quiet
  // run kept, every old node still there.
  refineMesh(t, y, f, residuals, 1e-3, newT, newY, false);
  ASSERT_EQ(newT.size(), 7 + 1 + 4);
  for (int i = 0; i < t.size(); ++i)
    EXPECT_TRUE((newT.array() == t(i)).any()) << "node " << i << " at " << t(i) << " was removed";
}

TEST(Collocation, JacobianMatchesFiniteDifferences) {
  Bratu problem(2.0);
  const Eigen::VectorXd t = uniformMesh(0, 1, 5);
  Eigen::MatrixXd Y(2, 5);
  Y << 0.1, 0.3, 0.5, 0.2, 0.05, 1.0, 0.4, -0.2, -0.6, -0.9;
  CollocationSystem system(problem, t);
  Eigen::VectorXd r0, rp, rm;
  ASSERT_TRUE(system.evaluate(Y, r0, true));
  ASSERT_TRUE(system.factored());
  // J·e_k recovered by solving with the factorisation: J (J⁻¹ J e_k) ... instead compare
  // J⁻¹ (r(Y + h e_k) − r(Y − h e_k)) / 2h with e_k.
  const double h = 1e-6;
  for (int k = 0; k < Y.size(); ++k) {
    Eigen::MatrixXd Yp = Y, Ym = Y;
    Yp.data()[k] += h;
    Ym.data()[k] -= h;
    CollocationSystem plain(problem, t);
    ASSERT_TRUE(plain.evaluate(Yp, rp, false));
    ASSERT_TRUE(plain.evaluate(Ym, rm, false));
    const Eigen::VectorXd column = system.solve((rp - rm) / (2 * h));
    for (int j = 0; j < column.size(); ++j) EXPECT_NEAR(column(j), j == k ? 1.0 : 0.0, 1e-6) << "k=" << k;
  }
}

TEST(Collocation, BratuBeyondTheFoldHasNoSolution) {
  // For λ above ≈ 3.5138 Bratu's problem has no solution: the solver must say so, in bounded work.
  Bratu problem(5.0);
  CollocationOptions options;
  options.timeCap = 10.0;
  const BvpSolution solution =
      solveCollocation(problem, uniformMesh(0, 1, 10), Eigen::MatrixXd::Zero(2, 10), options);
  EXPECT_FALSE(solution.converged());
  EXPECT_NE(solution.status, BvpStatus::TimeCap) << "should fail fast: " << solution.message;
  EXPECT_FALSE(solution.message.empty());
}

TEST(Collocation, CancelledBeforeTheFirstStep) {
  Bratu problem(1.0);
  std::atomic<bool> cancel{true};
  CollocationOptions options;
  options.cancel = &cancel;
  const BvpSolution solution =
      solveCollocation(problem, uniformMesh(0, 1, 4), Eigen::MatrixXd::Zero(2, 4), options);
  EXPECT_EQ(solution.status, BvpStatus::Cancelled);
  EXPECT_EQ(solution.stats.newtonIterations, 0);
}

TEST(Collocation, CancelledFromTheProgressCallback) {
  BoundaryLayer problem(1e-4);
  std::atomic<bool> cancel{false};
  int calls = 0;
  CollocationOptions options;
  options.cancel = &cancel;
  options.progress = [&](const BvpProgress& p) {
    ++calls;
    EXPECT_EQ(p.nodes, p.t->size());
    if (p.newtonIteration >= 2) cancel = true;
  };
  const BvpSolution solution =
      solveCollocation(problem, uniformMesh(0, 1, 4), Eigen::MatrixXd::Zero(2, 4), options);
  EXPECT_EQ(solution.status, BvpStatus::Cancelled);
  EXPECT_EQ(solution.stats.newtonIterations, 2);
  EXPECT_GE(calls, 2);
}

class NotANumber : public Harmonic {
 public:
  void evaluate(double t, const Eigen::VectorXd& y, Eigen::VectorXd& f, Eigen::MatrixXd* J) override {
    Harmonic::evaluate(t, y, f, J);
    if (t > 1.0) f(1) = std::nan("");
  }
};

TEST(Collocation, NonFiniteValuesEndTheSolve) {
  NotANumber problem;
  const BvpSolution solution =
      solveCollocation(problem, uniformMesh(0, std::numbers::pi / 2, 5), Eigen::MatrixXd::Zero(2, 5));
  EXPECT_EQ(solution.status, BvpStatus::NonFinite);
}

TEST(Collocation, NodeAndIterationCaps) {
  BoundaryLayer problem(1e-6);
  CollocationOptions options;
  options.nodeCap = 30;
  BvpSolution solution =
      solveCollocation(problem, uniformMesh(0, 1, 5), Eigen::MatrixXd::Zero(2, 5), options);
  EXPECT_EQ(solution.status, BvpStatus::NodeCap) << solution.message;
  EXPECT_LE(solution.nodes(), 30);

  options.nodeCap = 2000;
  options.maxNewtonIterations = 1;
  Bratu bratu(1.0);
  solution = solveCollocation(bratu, uniformMesh(0, 1, 5), Eigen::MatrixXd::Zero(2, 5), options);
  EXPECT_EQ(solution.status, BvpStatus::IterationCap) << solution.message;
}

TEST(Collocation, BadInputIsRefused) {
  Harmonic problem;
  Eigen::VectorXd t(3);
  t << 0, 1, 0.5;
  EXPECT_EQ(solveCollocation(problem, t, Eigen::MatrixXd::Zero(2, 3)).status, BvpStatus::BadInput);
  EXPECT_EQ(solveCollocation(problem, uniformMesh(0, 1, 3), Eigen::MatrixXd::Zero(3, 3)).status,
            BvpStatus::BadInput);
}

}  // namespace
