// The maximum-payload search with the direct-seeded start, against the direct method's limit
// (an independent computation: the largest payload of any motion the dynamics and motor
// bounds allow, Hermite–Simpson + IPOPT): exact costates reach it on the paper's arm over a
// range of travel times, on the three-link arm and on random two-link tasks; the search's
// end is certified ("limit") when they meet.

#include "core/direct/LimitReplay.hpp"
#include "core/direct/SearchEnd.hpp"
#include "tests/support/SearchAndLimit.hpp"

#include <gtest/gtest.h>

#include <algorithm>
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

constexpr const char* kPaper = "models/twolink/twolink.json";

TEST(CertifiedSearch, ExactMaxPayloadDoesNotFallWithTheTravelTime) {
  double previous = 0.0;
  for (double tf : {0.8, 0.9, 1.0, 1.1, 1.2, 1.3, 1.4, 1.5}) {
    const PayloadSearchResult r = exactSearch(kPaper, {"task.tf=" + std::to_string(tf)});
    ASSERT_TRUE(r.found) << "tf = " << tf << ": " << r.message;
    // More time never makes the task harder: the shorter task's motion, slowed down, is
    // available. Up to the search's resolution e = 0.01 kg.
    EXPECT_GE(r.mpMax, previous - 0.01) << "tf = " << tf;
    previous = std::max(previous, r.mpMax);
  }
}

TEST(CertifiedSearch, ExactMeetsTheDirectLimitOnTheTwoAndThreeLinkArms) {
  for (const char* project : {kPaper, "models/threelink/threelink.json"}) {
    OptimalControlProblem p;
    PayloadSearchResult r = exactSearch(project, {}, &p);
    ASSERT_TRUE(r.found) << project << ": " << r.message;
    direct::LimitResult limit;
    const double mpLimit = directLimit(p, r.final().get(), &limit);
    ASSERT_TRUE(std::isfinite(mpLimit)) << project << ": " << limit.message;
    EXPECT_NEAR(r.mpMax, mpLimit, tolerance(mpLimit, 0.01)) << project;
    direct::certifySearchEnd(r, limit, 0.01);
    EXPECT_EQ(r.searchEnd, "limit") << project << ": " << r.searchEndEvidence;
  }
}

// Twenty tasks of the paper's arm, endpoints and travel time drawn with a fixed seed
// (q1 ∈ [0°, 180°], q2 ∈ [−150°, 0°], tf ∈ [0.8, 1.5] s, at rest at both ends). Each is
// reachable: the direct method finds a motion for some payload ≥ 0. Met: within max(e, 1 %)
// of the limit, or above it with a motion the open-loop replay confirms (one task,
// q0 = (32.7°, −23.4°), qf = (160°, −29°), tf = 1.09 s: 1.92 kg, where IPOPT's limit on these
// meshes is a local maximum at 1.26 kg; its 20-interval mesh warm from the indirect motion
// gives 1.90 kg, the finer meshes fall back to 1.26).
TEST(CertifiedSearch, RandomTwoLinkTasksMeetTheDirectLimit) {
  std::mt19937 random(17);
  std::uniform_real_distribution<double> q1(0.0, 180.0), q2(-150.0, 0.0), time(0.8, 1.5);
  int met = 0;
  for (int task = 0; task < 20; ++task) {
    // One draw per statement: the order is fixed (argument evaluation order is not).
    const double a1 = q1(random);
    const double a2 = q2(random);
    const double b1 = q1(random);
    const double b2 = q2(random);
    const double t = time(random);
    char q0[64], qf[64], tf[32];
    std::snprintf(q0, sizeof q0, "task.q0=[%.1f,%.1f]", a1, a2);
    std::snprintf(qf, sizeof qf, "task.qf=[%.1f,%.1f]", b1, b2);
    std::snprintf(tf, sizeof tf, "task.tf=%.2f", t);
    OptimalControlProblem p;
    PayloadSearchOptions o;
    const PayloadSearchResult r = exactSearch(kPaper, {q0, qf, tf}, &p, &o);
    const std::string name = std::string(q0) + " " + qf + " " + tf;
    const double mpLimit = directLimit(p, r.final().get(), nullptr, true);
    ASSERT_TRUE(std::isfinite(mpLimit)) << name << ": not reachable";
    ASSERT_TRUE(r.found) << name << ": " << r.message;
    const std::string mismatch = payload::testing::limitMismatch(r, mpLimit, o);
    EXPECT_EQ(mismatch, "") << name << ": " << r.searchEndEvidence;
    if (mismatch.empty()) ++met;
  }
  EXPECT_EQ(met, 20);
}

}  // namespace

namespace {

TEST(CertifiedSearch, AFinerMeshThatLosesTheLimitIsSolvedAgainFromTheIndirectMotion) {
  // A task of the random two-link test: the 20-interval mesh, warm from the indirect motion,
  // gives 1.90 kg; the 38-interval mesh started from that solution alone falls to a local
  // maximum at 1.26 kg, a third lower. The indirect motion is the
  // independent expectation: its torques, replayed open loop, carry its payload to Xf, so
  // the limit refined from it is at least that payload (less the search's resolution).
  OptimalControlProblem p;
  PayloadSearchOptions o;
  const PayloadSearchResult r = exactSearch(kPaper, {"task.q0=[32.7,-23.4]", "task.qf=[160,-29]", "task.tf=1.09"},
                                            &p, &o);
  ASSERT_TRUE(r.found && r.final()) << r.message;
  const sim::ReplayResult replay = sim::replayOpenLoop(*r.final());
  ASSERT_TRUE(replay.followsOpenLoop()) << "the indirect motion itself does not replay";
  direct::LimitOptions lo;  // as payload-cli limit: 20 intervals first, refined to e/2
  lo.refineTol = 0.5 * o.accuracy;
  lo.timeCap = 60.0;
  const direct::WarmStart warm = direct::warmStartFrom(*r.final());
  const direct::LimitResult limit = direct::findPayloadLimit(p, lo, &warm);
  ASSERT_TRUE(limit.ok) << limit.message;
  EXPECT_GE(limit.mpLimit, r.mpMax - o.accuracy);
  EXPECT_TRUE(std::any_of(limit.meshes.begin(), limit.meshes.end(),
                          [](const direct::MeshSolve& m) { return m.restartedFromWarm; }))
      << "no mesh was solved again (did the refinement stop losing the payload by itself?)";
  EXPECT_TRUE(direct::replayLimit(p, limit).followsOpenLoop());
}

}  // namespace
