// The certified search on the arms whose searches take seconds rather than tenths: the PUMA 560
// (6 joints) over two travel times, a six-joint arm with a gripper, and twenty random
// three-link tasks, each against the direct method's limit for the same problem
// (tests/support/SearchAndLimit.hpp). Label `slow`: registered in the default build only
// (about three minutes of one core there).

#include "core/direct/SearchEnd.hpp"
#include "core/ocp/OcpSolver.hpp"
#include "tests/support/SearchAndLimit.hpp"

#include <gtest/gtest.h>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <random>
#include <string>
#include <vector>

using namespace payload;

namespace {

using payload::testing::directLimit;
using payload::testing::exactSearch;
using payload::testing::tolerance;

// The PUMA 560's waist–shoulder–elbow move with the wrist turning (models/puma560), at
// tf = 1.5 s (the project's) and 2 s: the exact search reaches the direct limit at both
// (within max(e, 1 %)) and carries no less with more time.
TEST(CertifiedSearchSlow, Puma560ExactMeetsTheLimitAndRisesWithTheTravelTime) {
  double previous = 0.0;
  for (const char* tf : {"1.5", "2.0"}) {
    OptimalControlProblem p;
    PayloadSearchOptions o;
    PayloadSearchResult r = exactSearch("models/puma560/puma560.json", {std::string("task.tf=") + tf}, &p, &o);
    ASSERT_TRUE(r.found) << "tf = " << tf << ": " << r.message;
    direct::LimitResult limit;
    // 80 intervals: within 0.01 kg of the refined limit on this arm (docs/reproduction.md).
    const double mpLimit = directLimit(p, r.final().get(), &limit, true, 80);
    ASSERT_TRUE(std::isfinite(mpLimit)) << "tf = " << tf << ": " << limit.message;
    EXPECT_NEAR(r.mpMax, mpLimit, tolerance(mpLimit, o.accuracy)) << "tf = " << tf << ": " << r.searchEndEvidence;
    EXPECT_GE(r.mpMax, previous - o.accuracy) << "tf = " << tf;
    std::printf("tf = %s s: exact %.4f kg (%d solves), limit %.4f kg\n", tf, r.mpMax, r.solves, mpLimit);
    previous = std::max(previous, r.mpMax);
  }
}

// The six-joint cross-check arm of tests/core/data/arms (a world link, tool0, a gripper off the
// chain with a mimic finger, placeholder wrist inertias; not a shipped model). Its seeded
// solve at 8 kg converges only with split-only meshes (the mesh cycled at 190 nodes until the
// mesh cap before), and the search with the first guess reaches at least 95 % of the direct
// limit (its branch ends 2 % below it, docs/solvers.md; walked from mp_min it ended at 58 %).
TEST(CertifiedSearchSlow, SixJointArmWithAGripperComesNearTheLimit) {
  const char* project = "tests/core/data/arms/six_dof_gripper.json";
  const LoadedProblem loaded = loadProblemFile(std::string(PAYLOAD_SOURCE_DIR) + "/" + project, {"payload.mp=8"});
  OcpSolveOptions solve = payloadSearchOptionsFrom(loaded.project.solver).solve;
  direct::useDirectSeed(solve);
  const OcpResult at8 = solveOcp(loaded.problem, solve);
  EXPECT_TRUE(at8.converged()) << at8.bvp.message;

  OptimalControlProblem p;
  PayloadSearchOptions o;
  const PayloadSearchResult r = exactSearch(project, {}, &p, &o);
  ASSERT_TRUE(r.found) << r.message;
  EXPECT_TRUE(r.guessAccepted) << r.searchEndEvidence;
  const double mpLimit = directLimit(p, r.final().get(), nullptr, true, 150);
  ASSERT_TRUE(std::isfinite(mpLimit));
  EXPECT_GE(r.mpMax, 0.95 * mpLimit) << r.searchEndEvidence;
  EXPECT_LE(r.mpMax, mpLimit + tolerance(mpLimit, o.accuracy));  // no motion carries more
  std::printf("six-joint arm: exact %.4f kg (%d solves), limit on 150 intervals %.4f kg\n", r.mpMax, r.solves,
              mpLimit);
}

// Twenty three-link tasks drawn with a fixed seed (waist ∈ [−90°, 90°], shoulder ∈ [0°, 80°],
// elbow ∈ [−120°, −10°], tf ∈ [0.8, 1.5] s, at rest at both ends). Where the direct method
// finds a motion the exact search meets its limit; where it finds none even at mp = 0 the
// search says "infeasible", never a payload — and never "infeasible" where a motion exists.
TEST(CertifiedSearchSlow, RandomThreeLinkTasksMeetTheDirectLimit) {
  std::mt19937 random(23);
  std::uniform_real_distribution<double> waist(-90.0, 90.0), shoulder(0.0, 80.0), elbow(-120.0, -10.0),
      time(0.8, 1.5);
  int reachable = 0, met = 0;
  for (int task = 0; task < 20; ++task) {
    // One draw per statement: the order is fixed (argument evaluation order is not).
    double a[3], b[3];
    a[0] = waist(random);
    a[1] = shoulder(random);
    a[2] = elbow(random);
    b[0] = waist(random);
    b[1] = shoulder(random);
    b[2] = elbow(random);
    const double t = time(random);
    char q0[96], qf[96], tf[32];
    std::snprintf(q0, sizeof q0, "task.q0=[%.1f,%.1f,%.1f]", a[0], a[1], a[2]);
    std::snprintf(qf, sizeof qf, "task.qf=[%.1f,%.1f,%.1f]", b[0], b[1], b[2]);
    std::snprintf(tf, sizeof tf, "task.tf=%.2f", t);
    const std::string name = std::string(q0) + " " + qf + " " + tf;
    OptimalControlProblem p;
    PayloadSearchOptions o;
    const PayloadSearchResult r = exactSearch("models/threelink/threelink.json", {q0, qf, tf}, &p, &o);
    const auto limitStart = std::chrono::steady_clock::now();
    const double mpLimit = directLimit(p, r.final().get(), nullptr, true);
    const double limitTime = std::chrono::duration<double>(std::chrono::steady_clock::now() - limitStart).count();
    if (!std::isfinite(mpLimit)) {
      EXPECT_FALSE(r.found) << name << ": the search found " << r.mpMax << " kg where the direct method found no motion";
      continue;
    }
    ++reachable;
    ASSERT_TRUE(r.found) << name << ": " << r.status << ", " << r.message;
    EXPECT_NE(r.status, "infeasible") << name;
    const std::string mismatch = payload::testing::limitMismatch(r, mpLimit, o);
    EXPECT_EQ(mismatch, "") << name << ": " << r.searchEndEvidence;
    if (mismatch.empty()) ++met;
    std::printf("%s: exact %.4f kg (%s, %d solves, %.2f s), limit %.4f kg (%.2f s)\n", name.c_str(), r.mpMax,
                r.searchEnd.c_str(), r.solves, r.time_s, mpLimit, limitTime);
  }
  std::printf("%d of 20 tasks reachable, %d met the limit\n", reachable, met);
  EXPECT_GE(reachable, 10) << "the draw should give mostly reachable tasks";
  EXPECT_EQ(met, reachable);
}

}  // namespace
