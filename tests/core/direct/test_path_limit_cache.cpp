// The direct limit from the inverse-dynamics path kept for the process
// (core/direct/PathLimitCache.hpp): what it returns for a problem that differs only in weights,
// payload or formulation is what a fresh solve of that problem gives (the claim that those do
// not enter the limit, checked by solving), a change of the task or of the arm is solved
// anew, a cancelled solve is not kept, and a search that finds the limit kept gives the
// search of a fresh process.

#include "core/direct/DirectSeed.hpp"
#include "core/direct/PathLimitCache.hpp"
#include "core/io/ProjectOptions.hpp"
#include "core/io/ProjectProblem.hpp"
#include "core/ocp/MaxPayloadSearch.hpp"
#include "tests/support/LoadProblem.hpp"

#include <gtest/gtest.h>

#include <atomic>
#include <memory>
#include <string>

using namespace payload;

namespace {

constexpr const char* kPaper = "models/twolink/twolink.json";

direct::LimitOptions seedMesh() {
  direct::LimitOptions o;
  o.intervals = 30;
  o.maxRefinements = 0;
  return o;
}

TEST(PathLimitCache, OtherWeightsPayloadAndFormulationGetTheLimitAFreshSolveGives) {
  direct::clearPathLimitCache();
  const OptimalControlProblem p = payload::testing::loadProblem(kPaper);
  const direct::LimitResult first = direct::pathLimit(p, seedMesh());
  ASSERT_GT(first.intervals, 0) << first.message;
  EXPECT_EQ(direct::pathLimitCacheStats().misses, 1);

  OptimalControlProblem other = p;
  other.W2 = 0.25 * Eigen::MatrixXd::Identity(p.dof(), p.dof());
  other.R = 2.0 * p.R;
  other.mp = 3.0;  // kg
  other.costates = CostateFormulation::Exact;
  const direct::LimitResult kept = direct::pathLimit(other, seedMesh());
  EXPECT_EQ(direct::pathLimitCacheStats().hits, 1);
  const direct::LimitResult fresh = direct::findPayloadLimit(other, seedMesh());
  EXPECT_EQ(kept.mpLimit, fresh.mpLimit);  // bit for bit
  EXPECT_EQ(kept.iterations, fresh.iterations);
  EXPECT_EQ(kept.U, fresh.U);
}

TEST(PathLimitCache, AnotherTaskOrArmIsSolvedAnew) {
  direct::clearPathLimitCache();
  const OptimalControlProblem p = payload::testing::loadProblem(kPaper);
  const direct::LimitResult base = direct::pathLimit(p, seedMesh());

  OptimalControlProblem slower = p;
  slower.tf = 1.5;  // s
  const direct::LimitResult longer = direct::pathLimit(slower, seedMesh());
  EXPECT_EQ(direct::pathLimitCacheStats().misses, 2);
  EXPECT_GT(longer.mpLimit, base.mpLimit + 1.0);  // kg: more time carries more (tables of docs/reproduction.md)

  OptimalControlProblem weaker = p;
  weaker.stallTorque *= 0.5;
  (void)direct::pathLimit(weaker, seedMesh());
  EXPECT_EQ(direct::pathLimitCacheStats().misses, 3);

  OptimalControlProblem copy = p;  // an equal arm loaded again: another model, solved anew
  copy.model = std::make_shared<const RobotModel>(*p.model);
  (void)direct::pathLimit(copy, seedMesh());
  EXPECT_EQ(direct::pathLimitCacheStats().misses, 4);

  direct::LimitOptions finer = seedMesh();
  finer.intervals = 40;
  (void)direct::pathLimit(p, finer);
  EXPECT_EQ(direct::pathLimitCacheStats().misses, 5);
  EXPECT_EQ(direct::pathLimitCacheStats().hits, 0);
}

TEST(PathLimitCache, ACancelledSolveIsNotKept) {
  direct::clearPathLimitCache();
  const OptimalControlProblem p = payload::testing::loadProblem(kPaper);
  std::atomic<bool> cancel{true};
  direct::LimitOptions o = seedMesh();
  o.cancel = &cancel;
  const direct::LimitResult cut = direct::pathLimit(p, o);
  EXPECT_EQ(cut.status, "cancelled") << cut.message;
  const direct::LimitResult whole = direct::pathLimit(p, seedMesh());
  EXPECT_GT(whole.intervals, 0) << whole.message;
  EXPECT_EQ(direct::pathLimitCacheStats().misses, 2);
  EXPECT_EQ(direct::pathLimitCacheStats().hits, 0);
}

// Two exact searches of one task with other weights, as the GUI runs them after a weight
// slider moves: the second finds the first's limit from the path kept, and ends where the
// same search of a fresh process ends, with the same solves.
TEST(PathLimitCache, ASearchAfterAnotherOnTheSameTaskEndsAsInAFreshProcess) {
  const LoadedProblem l = loadProblemFile(std::string(PAYLOAD_SOURCE_DIR) + "/" + kPaper, {"solver.costates=\"exact\""});
  OptimalControlProblem second = l.problem;
  second.W2 = 0.05 * Eigen::MatrixXd::Identity(second.dof(), second.dof());
  auto search = [&](const OptimalControlProblem& p) {
    PayloadSearchOptions o = payloadSearchOptionsFrom(l.project.solver);
    direct::useDirectSeed(o);
    return findMaxPayload(p, o);
  };
  direct::clearPathLimitCache();
  const PayloadSearchResult alone = search(second);
  ASSERT_TRUE(alone.found) << alone.message;
  direct::clearPathLimitCache();
  (void)search(l.problem);
  const direct::PathLimitCacheStats before = direct::pathLimitCacheStats();
  const PayloadSearchResult after = search(second);
  EXPECT_GT(direct::pathLimitCacheStats().hits, before.hits);
  EXPECT_EQ(after.mpMax, alone.mpMax);
  EXPECT_EQ(after.solves, alone.solves);
  EXPECT_EQ(after.limitGuess, alone.limitGuess);
  EXPECT_EQ(after.searchEnd, alone.searchEnd);
}

// Problems built from one loaded arm with the same rotor inertias share one model copy (what
// the cache recognises); other rotor inertias get their own, carrying them.
TEST(PathLimitCache, ProblemsOfOneArmShareTheirModelWithRotorInertias) {
  const LoadedProblem l = loadProblemFile(std::string(PAYLOAD_SOURCE_DIR) + "/models/ur5/ur5-drives.json");
  ASSERT_NE(l.problem.model, l.urdfModel);  // a copy with the drives' inertias
  Project heavier = l.project;
  const OptimalControlProblem again = problemFromProject(l.project, l.urdfModel);
  EXPECT_EQ(again.model, l.problem.model);
  ASSERT_FALSE(heavier.motors.empty());
  auto& motor = heavier.motors.begin()->second;
  motor.rotorInertia = 2.0 * motor.rotorInertia + 0.01;  // kg·m²
  const OptimalControlProblem other = problemFromProject(heavier, l.urdfModel);
  EXPECT_NE(other.model, l.problem.model);
  const std::string& name = heavier.motors.begin()->first;
  for (const Joint& j : other.model->joints) {
    if (j.name != name) continue;
    EXPECT_EQ(j.armature, motor.rotorInertia);
  }
  EXPECT_TRUE(sameUrdfLoad(l.project, heavier));
  Project elsewhere = l.project;
  elsewhere.payloadOffset.x() += 0.1;  // m
  EXPECT_FALSE(sameUrdfLoad(l.project, elsewhere));
}

}  // namespace
