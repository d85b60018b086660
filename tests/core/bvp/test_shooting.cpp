// The multiple-shooting solver and its CVODES segment integrator against closed forms
// (values, transition matrices, a kink located by rootfinding), a second method
// (collocation) for warm starts, and its failure modes, caps and cancellation.
#include "core/bvp/BvpProblem.hpp"
#include "core/bvp/CollocationSolver.hpp"
#include "core/bvp/ShootingIntegrator.hpp"
#include "core/bvp/ShootingSolver.hpp"

#include "tests/core/bvp/ClosedFormProblems.hpp"

#include <gtest/gtest.h>

#include <atomic>
#include <cmath>
#include <limits>
#include <numbers>

using namespace payload::bvp;

namespace {

using payload::bvptest::Bratu;
using payload::bvptest::Harmonic;

// y1' = 1, y2' = |y1 − ½|: a kink at y1 = ½. From y(0) = (0, 0): y2(1) = ¼ and
// ∂y(1)/∂y(0) = I (∂y2(1)/∂y1(0) = ∫ sign(t − ½) dt = 0).
class Kink : public BvpProblem {
 public:
  int dimension() const override { return 2; }
  void evaluate(double, const Eigen::VectorXd& y, Eigen::VectorXd& f, Eigen::MatrixXd* J) override {
    f.resize(2);
    f << 1.0, std::abs(y(0) - 0.5);
    if (J) {
      J->setZero(2, 2);
      (*J)(1, 0) = y(0) >= 0.5 ? 1.0 : -1.0;
    }
  }
  void boundary(const Eigen::VectorXd& ya, const Eigen::VectorXd& yb, Eigen::VectorXd& g, Eigen::MatrixXd* A,
                Eigen::MatrixXd* B) override {
    g.resize(2);
    g << ya(0), ya(1);
    if (A) A->setIdentity(2, 2);
    if (B) B->setZero(2, 2);
    (void)yb;
  }
};

class NotANumber : public Harmonic {
 public:
  void evaluate(double t, const Eigen::VectorXd& y, Eigen::VectorXd& f, Eigen::MatrixXd* J) override {
    Harmonic::evaluate(t, y, f, J);
    if (t > 0.5) f(1) = std::numeric_limits<double>::quiet_NaN();
  }
};

SegmentSettings tightSettings(int d) {
  SegmentSettings s;
  s.relTol = 1e-10;
  s.absTol = Eigen::VectorXd::Constant(d, 1e-12);
  return s;
}

TEST(ShootingIntegrator, TransitionMatrixOfTheHarmonicOscillatorIsARotation) {
  Harmonic problem;
  SegmentIntegrator integrator(problem, tightSettings(2));
  Eigen::VectorXd y0(2), y1;
  y0 << 0.3, -0.2;
  Eigen::MatrixXd Phi;
  const double h = 0.7;
  ASSERT_EQ(integrator.integrate(0.1, 0.1 + h, y0, y1, &Phi), SegmentOutcome::Ok) << integrator.message();
  Eigen::Matrix2d rotation;
  rotation << std::cos(h), std::sin(h), -std::sin(h), std::cos(h);
  EXPECT_LT((Phi - rotation).cwiseAbs().maxCoeff(), 1e-8);
  EXPECT_LT((y1 - rotation * y0).cwiseAbs().maxCoeff(), 1e-9);
  // A second call (re-initialised solver memory, sensitivities switched off) agrees.
  Eigen::VectorXd again;
  ASSERT_EQ(integrator.integrate(0.1, 0.1 + h, y0, again), SegmentOutcome::Ok);
  EXPECT_LT((again - y1).cwiseAbs().maxCoeff(), 1e-9);
}

TEST(ShootingIntegrator, StopsAtTheKinkAndGetsTheExactIntegral) {
  Kink problem;
  SegmentSettings s = tightSettings(2);
  s.switching = [](double, const Eigen::VectorXd& y, Eigen::VectorXd& g) {
    g.resize(1);
    g(0) = y(0) - 0.5;
  };
  s.switchingCount = 1;
  SegmentIntegrator integrator(problem, s);
  Eigen::VectorXd y0 = Eigen::VectorXd::Zero(2), y1;
  Eigen::MatrixXd Phi;
  SegmentRecord record;
  ASSERT_EQ(integrator.integrate(0.0, 1.0, y0, y1, &Phi, &record), SegmentOutcome::Ok)
      << integrator.message();
  EXPECT_EQ(integrator.totalSwitches(), 1);
  EXPECT_NEAR(y1(0), 1.0, 1e-12);
  EXPECT_NEAR(y1(1), 0.25, 1e-9);
  EXPECT_LT((Phi - Eigen::Matrix2d::Identity()).cwiseAbs().maxCoeff(), 1e-8);
  // The switch time is a recorded point.
  bool found = false;
  for (double t : record.t) found = found || std::abs(t - 0.5) < 1e-9;
  EXPECT_TRUE(found);
  ASSERT_FALSE(record.t.empty());
  EXPECT_DOUBLE_EQ(record.t.back(), 1.0);
}

TEST(Shooting, HarmonicMatchesSineWithDenseOutput) {
  Harmonic problem;
  const double b = std::numbers::pi / 2;
  const Eigen::VectorXd t = Eigen::VectorXd::LinSpaced(5, 0.0, b);
  ShootingOptions options;
  options.tol = 1e-4;
  options.segments = 4;
  const BvpSolution solution = solveShooting(problem, t, Eigen::MatrixXd::Zero(2, 5), options);
  ASSERT_EQ(solution.status, BvpStatus::Converged) << solution.message;
  // Linear: one Newton step, a second one to confirm.
  EXPECT_LE(solution.stats.newtonIterations, 3);
  double error = 0.0;
  for (int k = 0; k <= 1000; ++k) {
    const double x = b * k / 1000;
    const Eigen::VectorXd y = solution.sample(x);
    error = std::max({error, std::abs(y(0) - std::sin(x)), std::abs(y(1) - std::cos(x))});
  }
  EXPECT_LT(error, 1e-5);
  EXPECT_DOUBLE_EQ(solution.t(0), 0.0);
  EXPECT_DOUBLE_EQ(solution.t(solution.nodes() - 1), b);
}

TEST(Shooting, BratuMatchesClosedForm) {
  Bratu problem(1.0);
  const Eigen::VectorXd t = Eigen::VectorXd::LinSpaced(11, 0.0, 1.0);
  ShootingOptions options;
  options.tol = 1e-5;
  options.segments = 10;
  const BvpSolution solution = solveShooting(problem, t, Eigen::MatrixXd::Zero(2, 11), options);
  ASSERT_EQ(solution.status, BvpStatus::Converged) << solution.message;
  double error = 0.0;
  for (int k = 0; k <= 200; ++k) {
    const double x = k / 200.0;
    error = std::max(error, std::abs(solution.sample(x)(0) - problem.exact(x)));
  }
  EXPECT_LT(error, 1e-6);
}

TEST(Shooting, WarmStartFromCollocationTakesItsNodes) {
  Bratu problem(2.0);
  CollocationOptions c;
  c.tol = 1e-4;
  const BvpSolution collocation =
      solveCollocation(problem, Eigen::VectorXd::LinSpaced(7, 0.0, 1.0), Eigen::MatrixXd::Zero(2, 7), c);
  ASSERT_TRUE(collocation.converged());
  ShootingOptions options;
  options.tol = 1e-5;
  options.segments = 5;
  int calls = 0;
  bool nodesOnMesh = true;
  options.progress = [&](const BvpProgress& p) {
    if (++calls > 1) return;
    EXPECT_EQ(p.nodes, 6);  // M + 1
    for (int k = 0; k < p.t->size(); ++k) {
      bool onMesh = false;
      for (int i = 0; i < collocation.nodes(); ++i) onMesh = onMesh || (*p.t)(k) == collocation.t(i);
      nodesOnMesh = nodesOnMesh && onMesh;
    }
  };
  const BvpSolution solution = solveShooting(problem, collocation.t, collocation.y, options);
  ASSERT_EQ(solution.status, BvpStatus::Converged) << solution.message;
  EXPECT_TRUE(nodesOnMesh);
  EXPECT_LE(solution.stats.newtonIterations, 4);
  for (int k = 0; k <= 20; ++k) EXPECT_NEAR(solution.sample(k / 20.0)(0), problem.exact(k / 20.0), 1e-6);
}

TEST(Shooting, BratuBeyondTheFoldHasNoSolution) {
  Bratu problem(4.0);  // no solution above λ ≈ 3.5138
  ShootingOptions options;
  options.segments = 10;
  const BvpSolution solution =
      solveShooting(problem, Eigen::VectorXd::LinSpaced(11, 0.0, 1.0), Eigen::MatrixXd::Zero(2, 11), options);
  EXPECT_NE(solution.status, BvpStatus::Converged);
}

TEST(Shooting, CancelledBeforeTheFirstStep) {
  Harmonic problem;
  std::atomic<bool> cancel{true};
  ShootingOptions options;
  options.cancel = &cancel;
  const BvpSolution solution =
      solveShooting(problem, Eigen::VectorXd::LinSpaced(5, 0.0, 1.5), Eigen::MatrixXd::Zero(2, 5), options);
  EXPECT_EQ(solution.status, BvpStatus::Cancelled);
  // Nothing integrated (the slopes at the nodes are the only evaluations).
  EXPECT_EQ(solution.stats.newtonIterations, 0);
  EXPECT_EQ(solution.stats.jacobianEvaluations, 0);
  EXPECT_LE(problem.calls, solution.nodes());
}

TEST(Shooting, CancelledInsideTheIntegration) {
  // The flag is raised from inside the 10th right-hand side evaluation: the integrator
  // must notice it there, not after the Newton iteration.
  Harmonic problem;
  std::atomic<bool> cancel{false};
  problem.cancelAfter = 10;
  problem.flag = &cancel;
  ShootingOptions options;
  options.tol = 1e-6;
  options.segments = 2;
  options.cancel = &cancel;
  const BvpSolution solution =
      solveShooting(problem, Eigen::VectorXd::LinSpaced(5, 0.0, 1.5), Eigen::MatrixXd::Zero(2, 5), options);
  EXPECT_EQ(solution.status, BvpStatus::Cancelled);
  EXPECT_EQ(solution.stats.newtonIterations, 0);
  // The 10 integration calls plus the slopes at the 3 nodes of the reported guess.
  EXPECT_LE(problem.calls, 10 + solution.nodes());
}

TEST(Shooting, CancelledFromTheProgressCallback) {
  Bratu problem(3.4);  // near the fold: several Newton steps from zero
  std::atomic<bool> cancel{false};
  ShootingOptions options;
  options.cancel = &cancel;
  options.tol = 1e-8;
  int reports = 0;
  options.progress = [&](const BvpProgress&) {
    if (++reports >= 1) cancel = true;
  };
  const BvpSolution solution =
      solveShooting(problem, Eigen::VectorXd::LinSpaced(11, 0.0, 1.0), Eigen::MatrixXd::Zero(2, 11), options);
  EXPECT_EQ(solution.status, BvpStatus::Cancelled);
  EXPECT_EQ(solution.stats.newtonIterations, 1);
}

TEST(Shooting, IterationAndTimeCaps) {
  Bratu problem(3.4);
  ShootingOptions options;
  options.tol = 1e-8;
  options.maxNewtonIterations = 1;
  const Eigen::VectorXd t = Eigen::VectorXd::LinSpaced(11, 0.0, 1.0);
  BvpSolution solution = solveShooting(problem, t, Eigen::MatrixXd::Zero(2, 11), options);
  EXPECT_EQ(solution.status, BvpStatus::IterationCap);
  EXPECT_EQ(solution.stats.newtonIterations, 1);
  options.maxNewtonIterations = 50;
  options.timeCap = 0.0;
  solution = solveShooting(problem, t, Eigen::MatrixXd::Zero(2, 11), options);
  EXPECT_EQ(solution.status, BvpStatus::TimeCap);
}

TEST(Shooting, NonFiniteValuesEndTheSolve) {
  NotANumber problem;
  const BvpSolution solution =
      solveShooting(problem, Eigen::VectorXd::LinSpaced(5, 0.0, 1.5), Eigen::MatrixXd::Zero(2, 5));
  EXPECT_EQ(solution.status, BvpStatus::NonFinite) << solution.message;
}

TEST(Shooting, BadInputIsRefused) {
  Harmonic problem;
  EXPECT_EQ(
      solveShooting(problem, Eigen::VectorXd::LinSpaced(1, 0.0, 0.0), Eigen::MatrixXd::Zero(2, 1)).status,
      BvpStatus::BadInput);
  Eigen::VectorXd t(3);
  t << 0.0, 1.0, 0.5;
  EXPECT_EQ(solveShooting(problem, t, Eigen::MatrixXd::Zero(2, 3)).status, BvpStatus::BadInput);
  EXPECT_EQ(
      solveShooting(problem, Eigen::VectorXd::LinSpaced(3, 0.0, 1.0), Eigen::MatrixXd::Zero(3, 3)).status,
      BvpStatus::BadInput);
}

}  // namespace
