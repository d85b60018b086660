// The open-loop amplification σ_max(Φ(tf, 0)) of a motion (core/direct/LimitReplay,
// core/sim/OpenLoopReplay): against the closed form exp(A·tf) of an arm held still, whose
// linearisation is time-invariant, and the direct replay's figure against the indirect
// replay's on the same motion.

#include "core/direct/DirectLimit.hpp"
#include "core/direct/LimitReplay.hpp"
#include "core/dynamics/DynamicsWorkspace.hpp"
#include "core/dynamics/ForwardDynamics.hpp"
#include "core/ocp/HamiltonianSystem.hpp"
#include "core/ocp/OcpSolver.hpp"
#include "core/sim/OpenLoopReplay.hpp"
#include "tests/core/bvp/PaperCase.hpp"
#include "tests/support/LoadProblem.hpp"

#include <Eigen/SVD>
#include <gtest/gtest.h>

#include <cmath>

using namespace payload;

namespace {

// exp(M) by scaling and squaring of its Taylor series (M small after scaling).
Eigen::MatrixXd matrixExponential(const Eigen::MatrixXd& M) {
  int squarings = 0;
  double norm = M.cwiseAbs().rowwise().sum().maxCoeff();
  while (norm > 0.25) {
    norm /= 2.0;
    ++squarings;
  }
  const Eigen::MatrixXd S = M / std::pow(2.0, squarings);
  Eigen::MatrixXd E = Eigen::MatrixXd::Identity(M.rows(), M.cols()), term = E;
  for (int k = 1; k <= 20; ++k) {
    term = term * S / k;
    E += term;
  }
  for (int i = 0; i < squarings; ++i) E = E * E;
  return E;
}

double largestSingularValue(const Eigen::MatrixXd& M) {
  return Eigen::JacobiSVD<Eigen::MatrixXd>(M).singularValues()(0);
}

TEST(OpenLoopAmplification, OfAnArmHeldStillIsTheExponentialOfItsLinearisation) {
  // The two-link arm held at q0 by its gravity torque U* = G(q0) (Eq. 5 at q̇ = q̈ = 0): the
  // motion is constant, ẋ = f(x, U*) linearises to A = [0 I; ∂q̈/∂q ∂q̈/∂q̇] (central
  // differences of forward dynamics here), and Φ(tf, 0) = exp(A·tf).
  OptimalControlProblem problem = payload::testing::loadProblem("models/twolink/twolink.json");
  const int n = problem.dof();
  const double mp = 2.0;  // kg
  DynamicsWorkspace ws(*problem.model);
  Eigen::VectorXd G(n), zero = Eigen::VectorXd::Zero(n);
  biasForces(ws, problem.q0, zero, mp, G);  // N·m

  Eigen::MatrixXd A = Eigen::MatrixXd::Zero(2 * n, 2 * n);
  A.topRightCorner(n, n).setIdentity();
  const double h = 1e-6;
  for (int j = 0; j < 2 * n; ++j) {
    Eigen::VectorXd q = problem.q0, qd = zero, plus(n), minus(n);
    (j < n ? q(j) : qd(j - n)) += h;
    forwardDynamics(ws, q, qd, G, mp, plus);
    (j < n ? q(j) : qd(j - n)) -= 2.0 * h;
    forwardDynamics(ws, q, qd, G, mp, minus);
    A.block(n, j, n, 1) = (plus - minus) / (2.0 * h);
  }
  const double expected = largestSingularValue(matrixExponential(A * problem.tf));

  const int N = 20;
  direct::LimitResult held;
  held.intervals = N;
  held.meshPoints = 2 * N + 1;
  held.mpLimit = mp;
  held.t = Eigen::VectorXd::LinSpaced(2 * N + 1, 0.0, problem.tf);
  held.q = problem.q0.replicate(1, 2 * N + 1);
  held.qd = Eigen::MatrixXd::Zero(n, 2 * N + 1);
  held.U = G.replicate(1, 2 * N + 1);
  problem.qf = problem.q0;
  problem.qdf = problem.qd0 = zero;

  direct::LimitReplayOptions options;
  options.amplification = true;
  options.amplificationOnlyWhenDeparting = false;
  const direct::LimitReplayResult replay = direct::replayLimit(problem, held, options);
  ASSERT_TRUE(replay.ok) << replay.message;
  EXPECT_TRUE(replay.followsOpenLoop());  // held still, it stays
  EXPECT_TRUE(std::isnan(replay.departureTime));
  ASSERT_TRUE(std::isfinite(replay.amplification));
  EXPECT_GT(expected, 1.0);  // not a trivial identity
  EXPECT_NEAR(replay.amplification, expected, 1e-6 * expected);

  // Asked only when the replay departs: this one does not.
  options.amplificationOnlyWhenDeparting = true;
  EXPECT_TRUE(std::isnan(direct::replayLimit(problem, held, options).amplification));
}

TEST(OpenLoopAmplification, TheDirectAndTheIndirectReplayAgreeOnOneMotion) {
  // The paper's solution at 4 kg, replayed by core/sim (its own control law on the BVP's dense
  // output) and, sampled on 400 Hermite–Simpson intervals, by core/direct: two integrations of
  // Φ about (nearly) the same motion under (nearly) the same torque.
  const auto paper = payload::bvptest::loadPaperCase({"weights.W2=0.05", "payload.mp=4", "solver.tol=1e-4"});
  const OcpResult solved = solveOcp(paper.problem, paper.options(SolverMethod::Collocation));
  ASSERT_TRUE(solved.converged()) << solved.bvp.message;
  sim::ReplayOptions simOptions;
  simOptions.amplificationSegments = 40;
  simOptions.amplificationOnlyWhenDeparting = false;
  const sim::ReplayResult indirect = sim::replayOpenLoop(solved, simOptions);
  ASSERT_TRUE(indirect.ok) << indirect.message;
  ASSERT_TRUE(std::isfinite(indirect.amplification));

  const int n = paper.problem.dof(), N = 400;
  HamiltonianSystem system(solved.problem);
  direct::LimitResult sampled;
  sampled.intervals = N;
  sampled.meshPoints = 2 * N + 1;
  sampled.mpLimit = solved.problem.mp;
  sampled.t = Eigen::VectorXd::LinSpaced(2 * N + 1, 0.0, solved.problem.tf);
  sampled.q.resize(n, 2 * N + 1);
  sampled.qd.resize(n, 2 * N + 1);
  sampled.U.resize(n, 2 * N + 1);
  for (int j = 0; j <= 2 * N; ++j) {
    const Eigen::VectorXd y = solved.bvp.sample(sampled.t(j));
    sampled.q.col(j) = y.head(n);
    sampled.qd.col(j) = y.segment(n, n);
    sampled.U.col(j) = system.control(y).U;  // N·m, Eq. 23–24
  }
  direct::LimitReplayOptions options;
  options.amplification = true;
  options.amplificationOnlyWhenDeparting = false;
  const direct::LimitReplayResult direct = direct::replayLimit(solved.problem, sampled, options);
  ASSERT_TRUE(direct.ok) << direct.message;
  EXPECT_GT(indirect.amplification, 1.0);
  EXPECT_NEAR(direct.amplification, indirect.amplification, 1e-3 * indirect.amplification);
}

TEST(OpenLoopAmplification, IsTheGrowthOfAStartErrorOnAMovingArm) {
  // On a moving arm the pieces' Φ differ and their order matters: σ_max(Φ(tf, 0)) against
  // Φ by central differences of whole replays from perturbed start states X0 ± δ e_j.
  const auto paper = payload::bvptest::loadPaperCase({"weights.W2=0.05", "payload.mp=4", "solver.tol=1e-4"});
  const OcpResult solved = solveOcp(paper.problem, paper.options(SolverMethod::Collocation));
  ASSERT_TRUE(solved.converged()) << solved.bvp.message;
  sim::ReplayOptions options;
  options.amplificationSegments = sim::kAmplificationSegments;
  options.amplificationOnlyWhenDeparting = false;
  const sim::ReplayResult nominal = sim::replayOpenLoop(solved, options);
  ASSERT_TRUE(nominal.followsOpenLoop()) << nominal.message;
  const int n = solved.dof();
  const double delta = 1e-6;  // rad, rad/s
  Eigen::MatrixXd Phi(2 * n, 2 * n);
  for (int j = 0; j < 2 * n; ++j) {
    Eigen::VectorXd end[2];
    for (int side = 0; side < 2; ++side) {
      OcpResult moved = solved;
      const double d = side == 0 ? delta : -delta;
      (j < n ? moved.problem.q0(j) : moved.problem.qd0(j - n)) += d;
      const sim::ReplayResult r = sim::replayOpenLoop(moved);
      ASSERT_TRUE(r.ok) << r.message;
      end[side] = r.x.col(r.x.cols() - 1);
    }
    Phi.col(j) = (end[0] - end[1]) / (2.0 * delta);
  }
  const double expected = largestSingularValue(Phi);
  EXPECT_GT(expected, 1.0);
  EXPECT_NEAR(nominal.amplification, expected, 2e-3 * expected);
}

}  // namespace
