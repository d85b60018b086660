// Cancellation is honoured within 50 ms from every phase of every solve:
// the continuation driver of solveOcp, Newton inside collocation, mesh refinement, the
// CVODES integration inside multiple shooting, the maximum-payload search and IPOPT. Each
// scenario would run for seconds if left alone; a second thread sets the flag once the
// solve is inside the phase, and the test measures from that store to the call returning.
#include "tests/core/cancel_and_caps/Canceller.hpp"
#include "tests/support/LoadProblem.hpp"

#include "core/bvp/BvpProblem.hpp"
#include "core/bvp/CollocationSolver.hpp"
#include "core/bvp/ShootingSolver.hpp"
#include "core/direct/DirectLimit.hpp"
#include "core/io/ProjectOptions.hpp"
#include "core/io/ProjectProblem.hpp"
#include "core/ocp/HamiltonianSystem.hpp"
#include "core/ocp/MaxPayloadSearch.hpp"
#include "core/ocp/OcpSolver.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <string>

namespace {

using namespace std::chrono_literals;
using payload::faulttest::Canceller;
using payload::faulttest::kCancelBound_ms;
using Clock = std::chrono::steady_clock;

double msSince(Clock::time_point start) {
  return std::chrono::duration<double, std::milli>(Clock::now() - start).count();
}

void report(const char* phase, double latency_ms, double total_ms) {
  std::printf("[cancel] %-28s latency %7.2f ms (solve ran %8.1f ms)\n", phase, latency_ms, total_ms);
}

// The latency is wall time on a machine that may be shared: a run preempted right after
// the flag was set measures the scheduler, not the polling. Up to three runs; the best
// must meet the bound (every run is printed).
template <class Run>
double bestOf(Run run) {
  double best = 1e300;
  for (int attempt = 0; attempt < 3 && best > kCancelBound_ms; ++attempt) best = std::min(best, run());
  return best;
}

const char* kTwoLink = "models/twolink/twolink.json";
const char* kPuma = "models/puma560/puma560.json";

TEST(CancelLatency, ContinuationDriver) {
  // The paper's task in 1.5 s at 4 kg lands in the continuation (the cold starts fail), and
  // at a tight tolerance that takes seconds.
  const payload::LoadedProblem loaded = payload::loadProblemFile(
      std::string(PAYLOAD_SOURCE_DIR) + "/" + kTwoLink, {"task.tf=1.5", "payload.mp=4", "solver.tol=1e-6"});
  auto once = [&]() -> double {
    Canceller canceller(30ms);
    payload::OcpSolveOptions options = payload::solveOptionsFrom(loaded.project.solver);
    options.cancel = canceller.flag();
    options.progress = [&](const payload::OcpProgress& p) {
      if (p.stage == "continuation" && p.continuationStep >= 1) canceller.arm();
    };
    const auto start = Clock::now();
    const payload::OcpResult r = payload::solveOcp(loaded.problem, options);
    const double latency = canceller.returned();
    report("continuation", latency, msSince(start));
    EXPECT_TRUE(canceller.fired()) << "the solve ended before the cancel: " << r.bvp.message;
    if (!canceller.fired()) return 1e300;
    EXPECT_EQ(r.bvp.status, payload::bvp::BvpStatus::Cancelled) << r.bvp.message;
    EXPECT_FALSE(r.converged());
    return latency;
  };
  EXPECT_LE(bestOf(once), kCancelBound_ms);
}

// The six-joint arm (24 unknowns per node) on a 2001-node first mesh at a tight tolerance:
// every Newton step assembles and factors a 48,000-unknown system. `threads`: the
// solver.threads setting (the stop then arrives on whichever thread evaluates).
double collocationNewtonLatency(const char* threads) {
  const payload::LoadedProblem loaded = payload::loadProblemFile(
      std::string(PAYLOAD_SOURCE_DIR) + "/" + kPuma, {"solver.initialNodes=2001", "solver.nodeCap=20000",
                                                      "solver.tol=1e-7", "solver.continuation=false", threads});
  auto once = [&]() -> double {
    Canceller canceller(15ms);
    payload::OcpSolveOptions options = payload::solveOptionsFrom(loaded.project.solver);
    options.cancel = canceller.flag();
    options.progress = [&](const payload::OcpProgress& p) {
      if (p.newtonIteration >= 1) canceller.arm();
    };
    const auto start = Clock::now();
    const payload::OcpResult r = payload::solveOcp(loaded.problem, options);
    const double latency = canceller.returned();
    report("collocation Newton", latency, msSince(start));
    EXPECT_TRUE(canceller.fired()) << "the solve ended before the cancel: " << r.bvp.message;
    if (!canceller.fired()) return 1e300;
    EXPECT_EQ(r.bvp.status, payload::bvp::BvpStatus::Cancelled) << r.bvp.message;
    return latency;
  };
  return bestOf(once);
}

TEST(CancelLatency, CollocationNewton) { EXPECT_LE(collocationNewtonLatency("solver.threads=1"), kCancelBound_ms); }

TEST(CancelLatency, CollocationNewtonOnTwoThreads) {
  EXPECT_LE(collocationNewtonLatency("solver.threads=2"), kCancelBound_ms);
}

// Forwards to the arm's Hamiltonian system; sets the flag at the first evaluation the mesh
// check makes (its Lobatto points lie strictly inside an interval, at 0.17 and 0.83 of it:
// collocation only evaluates at nodes and midpoints).
class RefinementSpy : public payload::bvp::BvpProblem {
 public:
  RefinementSpy(payload::bvp::BvpProblem& inner, Canceller& canceller)
      : inner_(inner), canceller_(canceller) {}
  int dimension() const override { return inner_.dimension(); }
  void evaluate(double t, const Eigen::VectorXd& y, Eigen::VectorXd& f, Eigen::MatrixXd* J) override {
    if (!J && mesh_.size() >= 2 && !canceller_.fired()) {
      const int i = payload::bvp::findInterval(mesh_, t);
      const double s = (t - mesh_(i)) / (mesh_(i + 1) - mesh_(i));
      if (s > 0.1 && s < 0.3) canceller_.cancelNow();
    }
    inner_.evaluate(t, y, f, J);
  }
  void boundary(const Eigen::VectorXd& ya, const Eigen::VectorXd& yb, Eigen::VectorXd& g, Eigen::MatrixXd* A,
                Eigen::MatrixXd* B) override {
    inner_.boundary(ya, yb, g, A, B);
  }
  Eigen::VectorXd mesh_;

 private:
  payload::bvp::BvpProblem& inner_;
  Canceller& canceller_;
};

TEST(CancelLatency, MeshRefinement) {
  // From the converged six-joint solution interpolated onto 2001 nodes, asked for a much
  // tighter tolerance: Newton converges on the first mesh, and the flag is set as the mesh
  // check starts (4,000 evaluations of the 24-dimensional system, then the new mesh).
  const payload::LoadedProblem loaded =
      payload::loadProblemFile(std::string(PAYLOAD_SOURCE_DIR) + "/" + kPuma, {"solver.continuation=false"});
  const payload::OcpResult solved =
      payload::solveOcp(loaded.problem, payload::solveOptionsFrom(loaded.project.solver));
  ASSERT_TRUE(solved.converged()) << solved.bvp.message;
  const int nodes = 2001;
  const Eigen::VectorXd t = Eigen::VectorXd::LinSpaced(nodes, 0.0, solved.bvp.t(solved.bvp.nodes() - 1));
  Eigen::MatrixXd y(solved.bvp.dimension(), nodes);
  for (int k = 0; k < nodes; ++k) y.col(k) = solved.bvp.sample(t(k));

  payload::HamiltonianSystem system(solved.problem);
  auto once = [&]() -> double {
    Canceller canceller(0ms);
    RefinementSpy spy(system, canceller);
    spy.mesh_ = t;
    payload::bvp::CollocationOptions options;
    options.tol = 1e-8;
    options.nodeCap = 100000;
    options.cancel = canceller.flag();
    options.progress = [&](const payload::bvp::BvpProgress& p) { spy.mesh_ = *p.t; };
    const auto start = Clock::now();
    const payload::bvp::BvpSolution r = payload::bvp::solveCollocation(spy, t, y, options);
    const double latency = canceller.returned();
    report("mesh refinement", latency, msSince(start));
    EXPECT_TRUE(canceller.fired()) << "the solve never checked its mesh: " << r.message;
    if (!canceller.fired()) return 1e300;
    EXPECT_EQ(r.status, payload::bvp::BvpStatus::Cancelled) << r.message;
    EXPECT_EQ(r.stats.meshRefinements, 0) << "the cancel must stop the solve before the next mesh";
    return latency;
  };
  EXPECT_LE(bestOf(once), kCancelBound_ms);
}

// Forwards to the arm's Hamiltonian system; arms the canceller after `after` evaluations
// (well inside an integration: CVODES calls f several times per step).
class CountingProblem : public payload::bvp::BvpProblem {
 public:
  CountingProblem(payload::bvp::BvpProblem& inner, Canceller& canceller, long after)
      : inner_(inner), canceller_(canceller), after_(after) {}
  int dimension() const override { return inner_.dimension(); }
  void evaluate(double t, const Eigen::VectorXd& y, Eigen::VectorXd& f, Eigen::MatrixXd* J) override {
    if (++calls_ == after_) canceller_.arm();
    inner_.evaluate(t, y, f, J);
  }
  void boundary(const Eigen::VectorXd& ya, const Eigen::VectorXd& yb, Eigen::VectorXd& g, Eigen::MatrixXd* A,
                Eigen::MatrixXd* B) override {
    inner_.boundary(ya, yb, g, A, B);
  }
  long calls() const { return calls_; }

 private:
  payload::bvp::BvpProblem& inner_;
  Canceller& canceller_;
  long after_;
  long calls_ = 0;
};

TEST(CancelLatency, ShootingIntegration) {
  // Multiple shooting of the six-joint arm on one segment at a CVODES tolerance of 1e-12,
  // sensitivities in the error test: one integration is thousands of BDF steps, and the
  // flag lands inside it (the solver checks it only between Newton steps otherwise).
  const payload::LoadedProblem loaded =
      payload::loadProblemFile(std::string(PAYLOAD_SOURCE_DIR) + "/" + kPuma, {"solver.continuation=false"});
  const payload::OcpResult solved =
      payload::solveOcp(loaded.problem, payload::solveOptionsFrom(loaded.project.solver));
  ASSERT_TRUE(solved.converged()) << solved.bvp.message;
  payload::HamiltonianSystem system(solved.problem);
  auto once = [&]() -> double {
    Canceller canceller(10ms);
    CountingProblem counting(system, canceller, 50);
    payload::bvp::ShootingOptions options;
    options.tol = 1e-8;
    options.integratorTolFactor = 1e-4;
    options.segments = 1;
    options.nodesFromMesh = false;
    options.maxStepsPerSegment = 10000000;
    options.cancel = canceller.flag();
    const auto start = Clock::now();
    const payload::bvp::BvpSolution r =
        payload::bvp::solveShooting(counting, solved.bvp.t, solved.bvp.y, options);
    const double latency = canceller.returned();
    report("shooting CVODES integration", latency, msSince(start));
    EXPECT_TRUE(canceller.fired()) << "the solve ended before the cancel: " << r.message;
    if (!canceller.fired()) return 1e300;
    EXPECT_EQ(r.status, payload::bvp::BvpStatus::Cancelled) << r.message;
    EXPECT_EQ(r.stats.newtonIterations, 0) << "the flag was meant to land in the first integration";
    return latency;
  };
  EXPECT_LE(bestOf(once), kCancelBound_ms);
}

TEST(CancelLatency, MaximumPayloadSearch) {
  // The paper's search at a fine accuracy (seconds of solves); the flag lands after the first
  // accepted payload, somewhere inside a warm-started solve.
  const payload::LoadedProblem loaded = payload::loadProblemFile(
      std::string(PAYLOAD_SOURCE_DIR) + "/" + kTwoLink, {"solver.payloadAccuracy=1e-4", "solver.tol=1e-5"});
  auto once = [&]() -> double {
    Canceller canceller(25ms);
    payload::PayloadSearchOptions options = payload::payloadSearchOptionsFrom(loaded.project.solver);
    options.solve.cancel = canceller.flag();
    options.onAccepted = [&](const std::shared_ptr<const payload::OcpResult>&) { canceller.arm(); };
    const auto start = Clock::now();
    const payload::PayloadSearchResult r = payload::findMaxPayload(loaded.problem, options);
    const double latency = canceller.returned();
    report("maximum-payload search", latency, msSince(start));
    EXPECT_TRUE(canceller.fired()) << "the search ended before the cancel: " << r.message;
    if (!canceller.fired()) return 1e300;
    EXPECT_EQ(r.status, "cancelled") << r.message;
    EXPECT_TRUE(r.found);  // the payloads accepted before the cancel are kept
    return latency;
  };
  EXPECT_LE(bestOf(once), kCancelBound_ms);
}

TEST(CancelLatency, IpoptIntermediateCallback) {
  // The direct limit of the six-joint arm on 160 intervals (≈ 5,800 variables), exact
  // Hessian: IPOPT runs for seconds; the flag lands after its second iteration.
  const auto problem = payload::testing::loadProblem(kPuma);
  auto once = [&]() -> double {
    Canceller canceller(5ms);
    payload::direct::LimitOptions options;
    options.intervals = 160;
    options.cancel = canceller.flag();
    options.progress = [&](const payload::direct::LimitProgress& p) {
      if (p.iteration >= 2) canceller.arm();
    };
    const auto start = Clock::now();
    const payload::direct::LimitResult r = payload::direct::findPayloadLimit(problem, options);
    const double latency = canceller.returned();
    report("IPOPT", latency, msSince(start));
    EXPECT_TRUE(canceller.fired()) << "IPOPT ended before the cancel: " << r.message;
    if (!canceller.fired()) return 1e300;
    EXPECT_EQ(r.status, "cancelled") << r.message;
    return latency;
  };
  EXPECT_LE(bestOf(once), kCancelBound_ms);
}

}  // namespace
