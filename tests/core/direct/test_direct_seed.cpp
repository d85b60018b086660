// The direct-seeded start of the indirect method (core/direct/DirectSeed): the fixed-payload
// transcription's derivatives against differences, its costates against the converged
// indirect costates (an independent method), the seeded solve where the cold start fails, and
// the search's first-payload status against the direct problem's feasibility.

#include "core/direct/DirectSeed.hpp"
#include "core/direct/HermiteSimpsonNlp.hpp"
#include "core/io/ProjectOptions.hpp"
#include "core/io/ProjectProblem.hpp"
#include "core/ocp/MaxPayloadSearch.hpp"
#include "core/ocp/OcpSolver.hpp"
#include "tests/support/LoadProblem.hpp"

#include <gtest/gtest.h>

#include <atomic>
#include <cmath>
#include <string>
#include <vector>

using namespace payload;

namespace {

constexpr const char* kPaper = "models/twolink/twolink.json";

direct::HermiteSimpsonNlp runningCostNlp(const OptimalControlProblem& p, int N) {
  const direct::WarmStart g = direct::inverseDynamicsGuess(p, p.mp, 2 * N + 1);
  Eigen::MatrixXd guess(3 * p.dof(), 2 * N + 1);
  guess << g.q, g.qd, g.U;
  return direct::HermiteSimpsonNlp(p, N, guess, p.mp, nullptr, nullptr, true,
                                   direct::HermiteSimpsonNlp::Objective::RunningCost);
}

// A point near, not on, a solution.
Eigen::VectorXd bentPoint(const direct::HermiteSimpsonNlp& nlp, const OptimalControlProblem& p, int N) {
  const direct::WarmStart g = direct::inverseDynamicsGuess(p, p.mp, 2 * N + 1);
  const int n = p.dof();
  Eigen::VectorXd x(nlp.variables());
  for (int j = 0; j < 2 * N + 1; ++j)
    for (int i = 0; i < n; ++i) {
      x(j * 3 * n + i) = g.q(i, j) + 0.1 * std::sin(1.0 + j + i);
      x(j * 3 * n + n + i) = g.qd(i, j) + 0.2 * std::cos(2.0 * j - i);
      x(j * 3 * n + 2 * n + i) = g.U(i, j) + 5.0 * std::sin(0.5 * j + i);
    }
  x(nlp.variables() - 1) = p.mp;
  return x;
}

// The running cost J/ρ by Simpson's rule (Eq. 7–9): its gradient against central differences
// of the objective, and the Lagrangian Hessian (objective factor 1) against differences of
// the gradient plus λᵀ times the (separately tested) constraint Jacobian. mp is fixed in this
// mode: its row and column are not compared.
TEST(DirectSeed, RunningCostDerivativesMatchDifferences) {
  OptimalControlProblem p = payload::testing::loadProblem(kPaper, {"weights.W1=0.3", "weights.W2=0.05"});
  p.mp = 2.0;  // kg
  const int N = 3;
  direct::HermiteSimpsonNlp nlp = runningCostNlp(p, N);
  const int nv = nlp.variables(), m = nlp.constraints(), mpIndex = nv - 1;
  Eigen::VectorXd x = bentPoint(nlp, p, N);
  Eigen::VectorXd grad(nv);
  ASSERT_TRUE(nlp.eval_grad_f(nv, x.data(), true, grad.data()));
  double worstGradient = 0.0;
  for (int c = 0; c < nv; ++c) {
    // J is quadratic: the central difference is exact but for rounding, so a long step
    // (J ≈ 5e4 here, W1/ρ = 3e4).
    const double step = 1e-3 * std::max(1.0, std::abs(x(c)));
    Eigen::VectorXd xp = x, xm = x;
    xp(c) += step;
    xm(c) -= step;
    const double fd = (nlp.objectiveValue(xp.data()) - nlp.objectiveValue(xm.data())) / (2.0 * step);
    worstGradient = std::max(worstGradient, std::abs(fd - grad(c)) / (1.0 + std::abs(fd)));
  }
  EXPECT_LT(worstGradient, 1e-7);

  Eigen::VectorXd lambda(m);
  for (int r = 0; r < m; ++r) lambda(r) = std::sin(0.7 * r + 0.3);
  auto lagrangianGradient = [&](const Eigen::VectorXd& at) {
    nlp.evaluate(at.data());
    Eigen::VectorXd out(nv);
    nlp.eval_grad_f(nv, at.data(), true, out.data());
    nlp.jacobianEntries([&](int r, int c, double v) { out(c) += lambda(r) * v; });
    return out;
  };
  Eigen::MatrixXd H = Eigen::MatrixXd::Zero(nv, nv);
  nlp.hessianEntries(
      x.data(), lambda.data(),
      [&](int r, int c, double v) {
        H(r, c) += v;
        if (r != c) H(c, r) += v;
      },
      1.0);
  double worst = 0.0;
  for (int c = 0; c < nv; ++c) {
    if (c == mpIndex) continue;
    const double step = 1e-5 * std::max(1.0, std::abs(x(c)));
    Eigen::VectorXd xp = x, xm = x;
    xp(c) += step;
    xm(c) -= step;
    const Eigen::VectorXd fd = (lagrangianGradient(xp) - lagrangianGradient(xm)) / (2.0 * step);
    for (int r = 0; r < nv; ++r)
      if (r != mpIndex) worst = std::max(worst, std::abs(fd(r) - H(r, c)) / (1.0 + std::abs(fd(r))));
  }
  EXPECT_LT(worst, 1e-5);
}

// The mapping from the NLP's multipliers to the indirect method's scaled costates ν = λ/ρ
// (DirectSeed.hpp: ν = −π at midpoints, −π ∓ ¾μ at nodes), checked against the converged
// indirect solution of the same problem (exact costates, mp = 4 kg: both motors saturate part
// of the time), at tol 1e-5. The states and costates converge to it as the mesh is refined.
TEST(DirectSeed, CostatesMatchTheConvergedIndirectCostates) {
  const OptimalControlProblem p = payload::testing::loadProblem(kPaper, {"solver.costates=\"exact\""});
  OcpSolveOptions o;
  o.tol = 1e-5;
  const OcpResult indirect = solveOcp(p, o);
  ASSERT_TRUE(indirect.converged()) << indirect.bvp.message;
  const int n = p.dof();
  const Eigen::VectorXd scale = indirect.bvp.y.cwiseAbs().rowwise().maxCoeff();
  std::vector<double> stateError, costateError;
  for (int N : {20, 80}) {
    direct::FixedPayloadOptions f;
    f.intervals = N;
    const direct::FixedPayloadResult d = direct::solveFixedPayload(p, f);
    ASSERT_TRUE(d.solved) << d.message;
    EXPECT_EQ(d.costateScale, indirect.costateScale);
    double worstState = 0.0, worstCostate = 0.0;
    for (int j = 0; j < d.t.size(); ++j) {
      const Eigen::VectorXd y = indirect.bvp.sample(d.t(j));
      for (int r = 0; r < 2 * n; ++r) {
        const double x = r < n ? d.q(r, j) : d.qd(r - n, j);
        worstState = std::max(worstState, std::abs(x - y(r)) / scale(r));
        worstCostate = std::max(worstCostate, std::abs(d.nu(r, j) - y(2 * n + r)) / scale(2 * n + r));
      }
    }
    stateError.push_back(worstState);
    costateError.push_back(worstCostate);
  }
  // Relative to each component's largest magnitude: within 3 % on 20 intervals, 0.3 % on 80
  // (the indirect solution's own tolerance is 1e-5), and falling at least fourfold.
  EXPECT_LT(costateError[0], 3e-2);
  EXPECT_LT(costateError[1], 3e-3);
  EXPECT_LT(costateError[1], costateError[0] / 4.0);
  EXPECT_LT(stateError[1], 1e-3);
}

// Two-link arm, tf = 3 s, exact costates, mp = 4 kg: neither cold start converges; the
// direct-seeded start does, onto the extremal that the loosened-limits continuation (an
// independent path) also reaches.
TEST(DirectSeed, ConvergesWhereTheColdStartFails) {
  const OptimalControlProblem p =
      payload::testing::loadProblem(kPaper, {"task.tf=3", "solver.costates=\"exact\"", "payload.mp=4"});
  OcpSolveOptions cold;
  cold.continuation = false;
  const OcpResult failed = solveOcp(p, cold);
  ASSERT_FALSE(failed.converged()) << "the cold start converged: pick a harder case";

  OcpSolveOptions seeded = cold;
  direct::FixedPayloadOptions fixed;
  fixed.frontier = false;
  direct::useDirectSeed(seeded, fixed);
  const OcpResult r = solveOcp(p, seeded);
  ASSERT_TRUE(r.converged()) << r.bvp.message << " / " << r.directSeedMessage;
  EXPECT_EQ(r.start, "direct");
  EXPECT_EQ(r.directSeed, "seeded");
  EXPECT_LE(r.terminalError, 1e-3);

  const OcpResult continued = solveOcp(p, OcpSolveOptions{});
  ASSERT_TRUE(continued.converged()) << continued.bvp.message;
  double worst = 0.0;
  for (int k = 0; k <= 300; ++k) {
    const double t = p.tf * k / 300.0;
    const Eigen::VectorXd a = r.bvp.sample(t), b = continued.bvp.sample(t);
    worst = std::max(worst, (a.head(2 * p.dof()) - b.head(2 * p.dof())).cwiseAbs().maxCoeff());
  }
  EXPECT_LT(worst, 1e-2);  // rad, rad/s
}

// "infeasible" only when the direct method finds no feasible motion at mp_min. The paper's
// formulation at tf = 3 s (continuation off) has no indirect solution from its own starts,
// but the direct problem at mp_min is feasible (solved here on its own): the status names
// the solver, never "infeasible".
TEST(DirectSeed, NotInfeasibleWhenTheDirectProblemIsFeasible) {
  const LoadedProblem l = loadProblemFile(std::string(PAYLOAD_SOURCE_DIR) + "/" + kPaper,
                                          {"task.tf=3", "solver.continuation=false"});
  PayloadSearchOptions o = payloadSearchOptionsFrom(l.project.solver);
  direct::FixedPayloadOptions fixed;
  fixed.frontier = false;  // the fixed-payload problem at once (a shorter test)
  direct::useDirectSeed(o.solve, fixed);
  const PayloadSearchResult r = findMaxPayload(l.problem, o);
  OptimalControlProblem atMin = l.problem;
  atMin.mp = o.mpMin;
  const direct::FixedPayloadResult d = direct::solveFixedPayload(atMin, direct::FixedPayloadOptions{});
  ASSERT_TRUE(d.solved) << d.message;
  EXPECT_NE(r.status, "infeasible") << r.message;
  if (!r.found) {
    EXPECT_EQ(r.status, "solver_failed") << r.message;
    EXPECT_NE(r.message.find("not infeasibility"), std::string::npos) << r.message;
  }
}

// The seed honours the cancel flag: set before the seeded attempt, it ends at once as
// cancelled (no IPOPT iterations run on), and a search stops with "cancelled".
TEST(DirectSeed, CancelStopsTheSeededAttempt) {
  const LoadedProblem l = loadProblemFile(std::string(PAYLOAD_SOURCE_DIR) + "/" + kPaper, {"solver.costates=\"exact\""});
  std::atomic<bool> cancel{true};
  OcpSolveOptions o = solveOptionsFrom(l.project.solver);
  o.cancel = &cancel;
  direct::useDirectSeed(o);
  const OcpResult r = solveSeeded(l.problem, o);
  EXPECT_EQ(r.bvp.status, bvp::BvpStatus::Cancelled) << r.bvp.message;
  EXPECT_LT(r.time_s, 1.0);
  PayloadSearchOptions s = payloadSearchOptionsFrom(l.project.solver);
  s.solve.cancel = &cancel;
  direct::useDirectSeed(s.solve);
  const PayloadSearchResult search = findMaxPayload(l.problem, s);
  EXPECT_EQ(search.status, "cancelled") << search.message;
}

}  // namespace
