// Multiple shooting against collocation on the paper's two-link case: the same extremal
// at mp = 4 kg, W2 = 0.05, and the same maximum payload.
#include "tests/core/bvp/PaperCase.hpp"

#include "core/ocp/MaxPayloadSearch.hpp"
#include "core/ocp/OcpSolver.hpp"

#include <gtest/gtest.h>

#include <cmath>

using namespace payload;

namespace {

using payload::bvptest::loadPaperCase;

struct Deviation {
  double q = 0.0, qd = 0.0;
};

// Max over [0, tf] (4001 samples of both dense outputs) of |Δq| (rad) and |Δq̇| (rad/s).
Deviation compare(const OcpResult& a, const OcpResult& b) {
  const int n = a.dof();
  Deviation d;
  for (int k = 0; k <= 4000; ++k) {
    const double t = a.problem.tf * k / 4000.0;
    const Eigen::VectorXd ya = a.bvp.sample(t), yb = b.bvp.sample(t);
    d.q = std::max(d.q, (ya.head(n) - yb.head(n)).cwiseAbs().maxCoeff());
    d.qd = std::max(d.qd, (ya.segment(n, n) - yb.segment(n, n)).cwiseAbs().maxCoeff());
  }
  return d;
}

TEST(PaperCrossCheck, ShootingAndCollocationAgreeAtFourKilograms) {
  const auto paper = loadPaperCase({"weights.W2=0.05", "payload.mp=4"});
  const OcpResult collocation = solveOcp(paper.problem, paper.options(SolverMethod::Collocation));
  const OcpResult shooting = solveOcp(paper.problem, paper.options(SolverMethod::Shooting));
  ASSERT_TRUE(collocation.converged()) << collocation.bvp.message;
  ASSERT_TRUE(shooting.converged()) << shooting.bvp.message;
  EXPECT_LE(shooting.terminalError, paper.project.solver.search.epsilon);
  // The shooting trajectory is the integrated one: its ends are where CVODES took them.
  EXPECT_NEAR(shooting.bvp.t(shooting.bvp.nodes() - 1), paper.problem.tf, 1e-12);
  const Deviation d = compare(collocation, shooting);
  EXPECT_LE(d.q, 1e-3) << "rad";
  EXPECT_LE(d.qd, 1e-3) << "rad/s";
  // The costates (what the torques come from) agree too, relative to their size.
  const int n = paper.problem.dof();
  double costate = 0.0, size = 0.0;
  for (int k = 0; k <= 400; ++k) {
    const double t = paper.problem.tf * k / 400.0;
    const Eigen::VectorXd a = collocation.bvp.sample(t).tail(2 * n), b = shooting.bvp.sample(t).tail(2 * n);
    costate = std::max(costate, (a - b).cwiseAbs().maxCoeff());
    size = std::max(size, a.cwiseAbs().maxCoeff());
  }
  EXPECT_LE(costate, 1e-2 * size);
}

TEST(PumaCrossCheck, ShootingAndCollocationAgreeOnTheSixJointArm) {
  // models/puma560/puma560.json: six joints, 24 unknowns per node, no limit active at 2 kg.
  const auto puma = loadPaperCase({}, "models/puma560/puma560.json");
  const OcpResult collocation = solveOcp(puma.problem, puma.options(SolverMethod::Collocation));
  const OcpResult shooting = solveOcp(puma.problem, puma.options(SolverMethod::Shooting), &collocation);
  ASSERT_TRUE(collocation.converged()) << collocation.bvp.message;
  ASSERT_TRUE(shooting.converged()) << shooting.bvp.message;
  EXPECT_LE(shooting.terminalError, puma.project.solver.search.epsilon);
  const Deviation d = compare(collocation, shooting);
  EXPECT_LE(d.q, 1e-3) << "rad";
  EXPECT_LE(d.qd, 1e-3) << "rad/s";
}

TEST(PaperCrossCheck, WarmStartFromCollocationConvergesInFewSteps) {
  const auto paper = loadPaperCase({"weights.W2=0.05", "payload.mp=4"});
  const OcpResult collocation = solveOcp(paper.problem, paper.options(SolverMethod::Collocation));
  ASSERT_TRUE(collocation.converged());
  const OcpResult shooting = solveOcp(paper.problem, paper.options(SolverMethod::Shooting), &collocation);
  ASSERT_TRUE(shooting.converged()) << shooting.bvp.message;
  EXPECT_EQ(shooting.start, "warm");
  EXPECT_LE(shooting.newtonIterations, 3);
  const Deviation d = compare(collocation, shooting);
  EXPECT_LE(d.q, 1e-3);
  EXPECT_LE(d.qd, 1e-3);
}

TEST(PaperCrossCheck, MaximumPayloadAgrees) {
  const auto paper = loadPaperCase();
  auto search = [&](SolverMethod method) {
    PayloadSearchOptions o;
    o.mpMin = paper.project.solver.search.mpMin;
    o.step = paper.project.solver.search.step;
    o.accuracy = paper.project.solver.search.accuracy;
    o.epsilon = paper.project.solver.search.epsilon;
    o.solve = paper.options(method);
    return findMaxPayload(paper.problem, o);
  };
  const PayloadSearchResult collocation = search(SolverMethod::Collocation);
  const PayloadSearchResult shooting = search(SolverMethod::Shooting);
  ASSERT_TRUE(collocation.found) << collocation.message;
  ASSERT_TRUE(shooting.found) << shooting.message;
  EXPECT_EQ(shooting.status, "found");
  EXPECT_NEAR(shooting.mpMax, collocation.mpMax, 0.02);
  // Both final trajectories ride the limits for most of the motion (the paper's Fig. 4).
  ASSERT_EQ(shooting.saturationFraction.size(), 2);
  for (int i = 0; i < 2; ++i)
    EXPECT_NEAR(shooting.saturationFraction(i), collocation.saturationFraction(i), 0.05) << "motor " << i + 1;
}

}  // namespace
