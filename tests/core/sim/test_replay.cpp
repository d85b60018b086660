// Open-loop replay of the paper's solutions: the torque profile alone, applied to the
// arm's forward dynamics, must take it from X0 to Xf along the BVP trajectory.
#include "tests/core/bvp/PaperCase.hpp"

#include "core/ocp/HamiltonianSystem.hpp"
#include "core/ocp/MaxPayloadSearch.hpp"
#include "core/ocp/OcpSolver.hpp"
#include "core/sim/OpenLoopReplay.hpp"

#include <gtest/gtest.h>

#include <cstdlib>

using namespace payload;

namespace {

using payload::bvptest::loadPaperCase;

void expectReplayWithin(const OcpResult& result, double bound, const char* what) {
  ASSERT_TRUE(result.converged()) << what << ": " << result.bvp.message;
  const sim::ReplayResult replay = sim::replayOpenLoop(result);
  ASSERT_TRUE(replay.ok) << what << ": " << replay.message;
  EXPECT_LE(replay.terminalMaxAbs, bound) << what << ": max |X(tf) − Xf|";
  EXPECT_LE(replay.maxDeviationQ, bound) << what << ": max |q − q_bvp|, rad";
  EXPECT_LE(replay.maxDeviationQd, bound) << what << ": max |q̇ − q̇_bvp|, rad/s";
  EXPECT_LE(replay.terminalError, 1e-3) << what << ": Eq. 26";
  EXPECT_TRUE(replay.followsOpenLoop()) << what;  // bound ≤ 1e-3, a tenth of the tolerance
}

TEST(Replay, ShootingSolutionAtFourKilograms) {
  const auto paper = loadPaperCase({"weights.W2=0.05", "payload.mp=4"});
  expectReplayWithin(solveOcp(paper.problem, paper.options(SolverMethod::Shooting)), 1e-3, "shooting");
}

TEST(Replay, CollocationSolutionAtFourKilogramsWithTolerance1e4) {
  // At the project's tol = 1e-3 the collocation torques replay to ≈ 2.5e-3 rad/s (see
  // CollocationReplayErrorFollowsTheTolerance and docs/solvers.md); 1e-4 is needed for 1e-3.
  const auto paper = loadPaperCase({"weights.W2=0.05", "payload.mp=4", "solver.tol=1e-4"});
  expectReplayWithin(solveOcp(paper.problem, paper.options(SolverMethod::Collocation)), 1e-3, "collocation");
}

TEST(Replay, CollocationReplayErrorFollowsTheTolerance) {
  const auto loose = loadPaperCase({"weights.W2=0.05", "payload.mp=4", "solver.tol=1e-3"});
  const auto tight = loadPaperCase({"weights.W2=0.05", "payload.mp=4", "solver.tol=1e-4"});
  const OcpResult a = solveOcp(loose.problem, loose.options(SolverMethod::Collocation));
  const OcpResult b = solveOcp(tight.problem, tight.options(SolverMethod::Collocation));
  ASSERT_TRUE(a.converged() && b.converged());
  const sim::ReplayResult ra = sim::replayOpenLoop(a), rb = sim::replayOpenLoop(b);
  ASSERT_TRUE(ra.ok && rb.ok);
  // Ten times tighter: at least three times closer; and Eq. 26 within ε at either.
  EXPECT_LT(rb.maxDeviation(), ra.maxDeviation() / 3.0);
  EXPECT_LT(rb.terminalMaxAbs, ra.terminalMaxAbs / 3.0);
  EXPECT_LE(ra.terminalError, loose.project.solver.search.epsilon);
}

TEST(Replay, AtTheMaximumPayload) {
  const auto paper = loadPaperCase();
  PayloadSearchOptions o;
  o.mpMin = paper.project.solver.search.mpMin;
  o.step = paper.project.solver.search.step;
  o.accuracy = paper.project.solver.search.accuracy;
  o.epsilon = paper.project.solver.search.epsilon;
  o.solve = paper.options(SolverMethod::Collocation);
  const PayloadSearchResult search = findMaxPayload(paper.problem, o);
  ASSERT_TRUE(search.found) << search.message;
  OptimalControlProblem atMax = paper.problem;
  atMax.mp = search.mpMax;
  // Warm from the search's final solution: the limits are active over most of the motion.
  OcpSolveOptions shooting = paper.options(SolverMethod::Shooting);
  expectReplayWithin(solveOcp(atMax, shooting, search.final().get()), 1e-3, "shooting at mp_max");
  OcpSolveOptions collocation = paper.options(SolverMethod::Collocation);
  collocation.tol = 1e-4;
  expectReplayWithin(solveOcp(atMax, collocation, search.final().get()), 1e-3,
                     "collocation (1e-4) at mp_max");
}

TEST(Replay, DetectsAWrongTorqueProfile) {
  const auto paper = loadPaperCase({"weights.W2=0.05", "payload.mp=4"});
  OcpResult wrong = solveOcp(paper.problem, paper.options(SolverMethod::Shooting));
  ASSERT_TRUE(wrong.converged());
  // 1 % more costate: 1 % more torque wherever the control is off its limits.
  const int n = paper.problem.dof();
  wrong.bvp.y.bottomRows(2 * n) *= 1.01;
  wrong.bvp.yp.bottomRows(2 * n) *= 1.01;
  const sim::ReplayResult replay = sim::replayOpenLoop(wrong);
  ASSERT_TRUE(replay.ok);
  EXPECT_GT(replay.terminalMaxAbs, 1e-2);
  EXPECT_GT(replay.maxDeviation(), 1e-2);
  EXPECT_FALSE(replay.followsOpenLoop());
}

TEST(Replay, MeetsEverySwitchOfTheSampledControl) {
  const auto paper = loadPaperCase({"weights.W2=0.05", "payload.mp=4"});
  const OcpResult result = solveOcp(paper.problem, paper.options(SolverMethod::Shooting));
  ASSERT_TRUE(result.converged());
  const Trajectory trajectory = sampleTrajectory(result, 20001);
  long crossings = 0;  // 0 ↔ ±1 crosses one switching function, +1 ↔ −1 two
  for (int k = 1; k < trajectory.saturated.cols(); ++k)
    for (int i = 0; i < trajectory.saturated.rows(); ++i)
      crossings += std::abs(trajectory.saturated(i, k) - trajectory.saturated(i, k - 1));
  ASSERT_GT(crossings, 0);
  EXPECT_EQ(sim::replayOpenLoop(result).switches, crossings);
}

TEST(Replay, NothingToReplay) {
  const sim::ReplayResult replay = sim::replayOpenLoop(OcpResult{});
  EXPECT_FALSE(replay.ok);
  EXPECT_FALSE(replay.message.empty());
}

}  // namespace
