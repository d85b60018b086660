// Every solve ends on the caps of the project's solver settings with the status that names
// the cap: the Newton cap, the node cap and the wall-time cap of one
// optimal-control solve (collocation and multiple shooting), the time cap of the payload
// search and of the direct limit; and a non-finite value in the problem (a NaN link mass,
// a NaN motor) ends each of them cleanly, with a reason, instead of a hang or a throw.

#include "core/direct/DirectLimit.hpp"
#include "core/io/Project.hpp"
#include "core/io/ProjectOptions.hpp"
#include "core/io/ProjectProblem.hpp"
#include "core/ocp/MaxPayloadSearch.hpp"
#include "core/ocp/OcpSolver.hpp"

#include <gtest/gtest.h>

#include <chrono>
#include <cmath>
#include <limits>
#include <memory>
#include <string>
#include <vector>

namespace {

using payload::SolverMethod;
using payload::bvp::BvpStatus;

// A time cap is checked between evaluations like the cancel flag, but these scenarios run on
// a shared CI machine without best-of-N repeats: a scheduler's time slice or two of slack.
constexpr double kCapOverrun_s = 0.25;
const double kNaN = std::numeric_limits<double>::quiet_NaN();

payload::LoadedProblem load(const std::vector<std::string>& overrides,
                            const std::string& file = "models/twolink/twolink.json") {
  return payload::loadProblemFile(std::string(PAYLOAD_SOURCE_DIR) + "/" + file, overrides);
}

payload::OcpResult solve(const payload::LoadedProblem& loaded, SolverMethod method) {
  payload::OcpSolveOptions options = payload::solveOptionsFrom(loaded.project.solver);
  options.method = method;
  return payload::solveOcp(loaded.problem, options);
}

// The problem with link `link`'s mass replaced by NaN.
payload::OptimalControlProblem withNaNMass(payload::OptimalControlProblem problem, int link) {
  auto model = std::make_shared<payload::RobotModel>(*problem.model);
  model->bodies.at(static_cast<size_t>(link)).mass = kNaN;
  problem.model = model;
  return problem;
}

class OcpCaps : public ::testing::TestWithParam<SolverMethod> {};

TEST_P(OcpCaps, NewtonCapEndsWithIterationCap) {
  // Two Newton steps are not enough for the paper's case from any start.
  const payload::LoadedProblem loaded = load({"solver.maxNewtonIterations=2"});
  const payload::OcpResult r = solve(loaded, GetParam());
  EXPECT_EQ(r.bvp.status, BvpStatus::IterationCap) << r.bvp.message;
  EXPECT_LE(r.bvp.stats.newtonIterations, 2);
  EXPECT_FALSE(r.bvp.message.empty());
  // Uncapped, the same case converges: the cap is what stopped it.
  EXPECT_TRUE(solve(load({}), GetParam()).converged());
}

TEST_P(OcpCaps, WallTimeCapEndsWithTimeCap) {
  // The six-joint arm on a 2001-node first mesh at tol 1e-7 takes seconds uncapped, by
  // either method, whichever attempt is running when the cap falls.
  const payload::LoadedProblem loaded =
      load({"solver.initialNodes=2001", "solver.nodeCap=20000", "solver.tol=1e-7", "solver.timeCap=0.25"},
           "models/puma560/puma560.json");
  const auto start = std::chrono::steady_clock::now();
  const payload::OcpResult r = solve(loaded, GetParam());
  const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  EXPECT_EQ(r.bvp.status, BvpStatus::TimeCap) << r.bvp.message;
  // One sparse LU of a Newton step (48,000 unknowns here) cannot be interrupted: the cap
  // may overrun by that much (≈ 0.2 s on the loaded 2-core machine).
  EXPECT_LE(wall, 0.25 + kCapOverrun_s + 0.3);
  EXPECT_FALSE(r.bvp.message.empty());
}

TEST_P(OcpCaps, NaNMassEndsWithNonFinite) {
  const payload::LoadedProblem loaded = load({});
  payload::OcpSolveOptions options = payload::solveOptionsFrom(loaded.project.solver);
  options.method = GetParam();
  const payload::OcpResult r = payload::solveOcp(withNaNMass(loaded.problem, 1), options);
  EXPECT_EQ(r.bvp.status, BvpStatus::NonFinite) << r.bvp.message;
  EXPECT_NE(r.bvp.message.find("non-finite"), std::string::npos) << r.bvp.message;
  EXPECT_NE(r.bvp.message.find("mass"), std::string::npos) << "the reason names the value: " << r.bvp.message;
}

TEST_P(OcpCaps, NaNStallTorqueEndsWithNonFinite) {
  const payload::LoadedProblem loaded = load({});
  payload::OptimalControlProblem problem = loaded.problem;
  problem.stallTorque(0) = kNaN;
  payload::OcpSolveOptions options = payload::solveOptionsFrom(loaded.project.solver);
  options.method = GetParam();
  const payload::OcpResult r = payload::solveOcp(problem, options);
  EXPECT_EQ(r.bvp.status, BvpStatus::NonFinite) << r.bvp.message;
  EXPECT_NE(r.bvp.message.find("stall torque"), std::string::npos) << r.bvp.message;
}

INSTANTIATE_TEST_SUITE_P(Methods, OcpCaps,
                         ::testing::Values(SolverMethod::Collocation, SolverMethod::Shooting),
                         [](const auto& info) {
                           return std::string(info.param == SolverMethod::Collocation ? "Collocation"
                                                                                      : "Shooting");
                         });

TEST(OcpCaps, NodeCapEndsWithNodeCap) {
  // Collocation only (multiple shooting has a fixed number of segments): a tolerance of
  // 1e-8 needs far more than 60 nodes.
  const payload::LoadedProblem loaded = load({"solver.nodeCap=60", "solver.tol=1e-8"});
  const payload::OcpResult r = solve(loaded, SolverMethod::Collocation);
  EXPECT_EQ(r.bvp.status, BvpStatus::NodeCap) << r.bvp.message;
  EXPECT_LE(r.bvp.nodes(), 60);
  EXPECT_NE(r.bvp.message.find("cap"), std::string::npos) << r.bvp.message;
}

TEST(SearchCaps, SearchTimeCapEndsWithTimeCap) {
  const payload::LoadedProblem loaded =
      load({"solver.payloadAccuracy=1e-12", "solver.tol=1e-6", "solver.searchTimeCap=0.15"});
  const payload::PayloadSearchResult r =
      payload::findMaxPayload(loaded.problem, payload::payloadSearchOptionsFrom(loaded.project.solver));
  EXPECT_EQ(r.status, "time_cap") << r.message;
  EXPECT_LE(r.time_s, 0.15 + kCapOverrun_s);
}

TEST(SearchCaps, SearchTimeCapDuringTheFirstSolveIsATimeCap) {
  // The cap falls inside the first (cold, continuation) solve: the search says time_cap,
  // not "infeasible".
  const payload::LoadedProblem loaded =
      load({"task.tf=1.5", "solver.mp_min=4", "solver.tol=1e-6", "solver.searchTimeCap=0.1"});
  const payload::PayloadSearchResult r =
      payload::findMaxPayload(loaded.problem, payload::payloadSearchOptionsFrom(loaded.project.solver));
  EXPECT_EQ(r.status, "time_cap") << r.message;
  EXPECT_FALSE(r.found);
  EXPECT_LE(r.time_s, 0.1 + kCapOverrun_s);
}

TEST(SearchCaps, NaNMassEndsWithNonFinite) {
  const payload::LoadedProblem loaded = load({});
  const payload::PayloadSearchResult r = payload::findMaxPayload(
      withNaNMass(loaded.problem, 0), payload::payloadSearchOptionsFrom(loaded.project.solver));
  EXPECT_EQ(r.status, "non_finite") << r.message;
  EXPECT_FALSE(r.found);
  EXPECT_NE(r.message.find("mass"), std::string::npos) << r.message;
}

TEST(DirectCaps, TimeAndIterationCaps) {
  const payload::LoadedProblem loaded = load({});
  payload::direct::LimitOptions options;
  options.intervals = 40;
  options.timeCap = 0.05;
  const auto start = std::chrono::steady_clock::now();
  payload::direct::LimitResult r = payload::direct::findPayloadLimit(loaded.problem, options);
  const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  EXPECT_EQ(r.status, "time_cap") << r.message;
  // IPOPT 3.11's cap is on CPU time (max_cpu_time), so on a loaded machine the wall time
  // runs over it by the time the process waited: bounded, not to the 50 ms of the others.
  EXPECT_LE(wall, 2.0);

  options.timeCap = 600.0;
  options.maxIterations = 3;
  r = payload::direct::findPayloadLimit(loaded.problem, options);
  EXPECT_FALSE(r.ok);
  ASSERT_FALSE(r.meshes.empty());
  EXPECT_EQ(r.meshes.back().status, "iteration_cap") << r.message;
  EXPECT_LE(r.meshes.back().iterations, 3);
}

TEST(DirectCaps, NaNMassEndsCleanly) {
  // The direct limit refuses a problem with a NaN before building anything, naming it.
  const payload::LoadedProblem loaded = load({});
  payload::direct::LimitOptions options;
  options.intervals = 20;
  const payload::direct::LimitResult r =
      payload::direct::findPayloadLimit(withNaNMass(loaded.problem, 1), options);
  EXPECT_FALSE(r.ok);
  EXPECT_EQ(r.status, "non_finite") << r.message;
  EXPECT_NE(r.message.find("mass"), std::string::npos) << r.message;
  EXPECT_NE(r.message.find("link2"), std::string::npos) << r.message;
}

}  // namespace
