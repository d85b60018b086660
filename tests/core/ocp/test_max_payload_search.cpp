// The payload search's fail-fast rule (solver.searchFailFast): with it, a failed warm attempt
// gets one mesh; without it, a second, refined one. Read from the project file like every
// solver setting.

#include "core/io/Project.hpp"
#include "core/io/ProjectOptions.hpp"
#include "core/io/ProjectProblem.hpp"
#include "core/ocp/MaxPayloadSearch.hpp"
#include "core/ocp/OptimalControlProblem.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <atomic>
#include <string>
#include <vector>

using namespace payload;

namespace {

const std::string kPaperCase = std::string(PAYLOAD_SOURCE_DIR) + "/models/twolink/twolink.json";

struct Attempts {
  int failed = 0;
  int failedWithASecondMesh = 0;
  double mpMax = 0.0;
};

Attempts search(const std::vector<std::string>& overrides) {
  const LoadedProblem loaded = loadProblemFile(kPaperCase, overrides);
  PayloadSearchOptions options = payloadSearchOptionsFrom(loaded.project.solver);
  Attempts a;
  bool first = true;
  options.onTried = [&](const OcpResult& r, bool ok) {
    if (first) {  // the cold first payload is not a warm attempt
      first = false;
      return;
    }
    if (ok) return;
    ++a.failed;
    if (r.bvp.stats.meshRefinements > 0) ++a.failedWithASecondMesh;
  };
  a.mpMax = findMaxPayload(loaded.problem, options).mpMax;
  return a;
}

TEST(MaxPayloadSearch, FailFastGivesAFailedAttemptOneMesh) {
  const Attempts fast = search({});
  ASSERT_GT(fast.failed, 0);
  EXPECT_EQ(fast.failedWithASecondMesh, 0);
  const Attempts thorough = search({"solver.searchFailFast=false"});
  ASSERT_GT(thorough.failed, 0);
  EXPECT_GT(thorough.failedWithASecondMesh, 0);
  // Both searches accept only converged payloads with Eq. 26 below ε; on the paper's case
  // (W2 = 0) they find the same mp_max (Table 2).
  EXPECT_DOUBLE_EQ(fast.mpMax, thorough.mpMax);
}

// A failed warm attempt is retried from the seed once per payload: the paper's walk comes
// back to a payload it failed at (5.5625 kg, after accepting 5.53125 kg), and there the first
// seeded attempt's failure stands. A seed that never gives a start leaves the search as it is
// without one.
TEST(MaxPayloadSearch, TheSeededRetryIsMadeOncePerPayload) {
  const LoadedProblem loaded = loadProblemFile(kPaperCase);
  PayloadSearchOptions options = payloadSearchOptionsFrom(loaded.project.solver);
  const double unseeded = findMaxPayload(loaded.problem, options).mpMax;
  std::vector<double> seededAt;  // kg
  options.solve.seed = [&](const OptimalControlProblem& p, const OcpResult*, double, const std::atomic<bool>*) {
    seededAt.push_back(p.mp);
    Seed none;
    none.outcome = Seed::Outcome::Failed;
    none.message = "no start";
    return none;
  };
  std::vector<double> failedAt;  // kg, of the warm attempts (a seeded one without a start solves nothing)
  options.onTried = [&](const OcpResult& r, bool ok) {
    if (!ok && r.bvp.nodes() > 0) failedAt.push_back(r.problem.mp);
  };
  const PayloadSearchResult result = findMaxPayload(loaded.problem, options);
  EXPECT_EQ(result.mpMax, unseeded);
  std::vector<double> distinct = seededAt;
  std::sort(distinct.begin(), distinct.end());
  distinct.erase(std::unique(distinct.begin(), distinct.end()), distinct.end());
  EXPECT_EQ(distinct.size(), seededAt.size());
  std::vector<double> failedDistinct = failedAt;
  std::sort(failedDistinct.begin(), failedDistinct.end());
  failedDistinct.erase(std::unique(failedDistinct.begin(), failedDistinct.end()), failedDistinct.end());
  ASSERT_LT(failedDistinct.size(), failedAt.size());  // some payload failed twice
  EXPECT_EQ(seededAt.size(), failedDistinct.size());   // one seeded attempt per failed payload
}

// The paper's formulation at tf = 1.4 s: the fail-fast search stops at 7.06 kg without
// showing an end (no fold, no limit). It is walked again with a second mesh for every
// attempt and then ends at a fold, where an independent solve_bvp search of the same
// formulation with a 20,000-node cap ends too (7.203 kg, tests/bench/scipy_maxpayload.py
// --tf 1.4 --max-nodes 20000; docs/reproduction.md).
TEST(MaxPayloadSearch, AFailFastSearchWithoutAnEndIsWalkedAgainWithTwoMeshes) {
  const LoadedProblem loaded = loadProblemFile(kPaperCase, {"task.tf=1.4"});
  ASSERT_TRUE(loaded.project.solver.search.failFast);
  const PayloadSearchResult r = findMaxPayload(loaded.problem, payloadSearchOptionsFrom(loaded.project.solver));
  ASSERT_TRUE(r.found) << r.message;
  EXPECT_TRUE(r.thoroughPass);
  EXPECT_EQ(r.searchEnd, "fold") << r.searchEndEvidence;
  EXPECT_NEAR(r.mpMax, 7.203, 0.03);
  // A search that shows its end on the first walk is not walked again (Table 2's case).
  const LoadedProblem paper = loadProblemFile(kPaperCase);
  const PayloadSearchResult table2 = findMaxPayload(paper.problem, payloadSearchOptionsFrom(paper.project.solver));
  EXPECT_EQ(table2.searchEnd, "fold");
  EXPECT_FALSE(table2.thoroughPass);
}

TEST(MaxPayloadSearch, FailFastIsAProjectSetting) {
  EXPECT_TRUE(loadProjectFile(kPaperCase).solver.search.failFast);
  const Project off = loadProjectFile(kPaperCase, {"solver.searchFailFast=false"});
  EXPECT_FALSE(off.solver.search.failFast);
  EXPECT_FALSE(payloadSearchOptionsFrom(off.solver).failFast);
  // Saved and read back.
  EXPECT_FALSE(loadProjectString(projectToJson(off), std::string(PAYLOAD_SOURCE_DIR) + "/models/twolink", {},
                                 "again.json")
                   .solver.search.failFast);
  try {
    loadProjectFile(kPaperCase, {"solver.searchFailFast=3"});
    FAIL() << "a number was accepted";
  } catch (const ProjectError& e) {
    EXPECT_NE(std::string(e.what()).find("solver.searchFailFast: must be true or false"), std::string::npos)
        << e.what();
  }
}

// solver.threads: the search on two threads gives the one-thread search's payloads and
// trajectories bit for bit (each point is evaluated by the same code on its own copy of the
// system; only who evaluates it changes).
TEST(MaxPayloadSearch, TwoThreadsGiveTheOneThreadResultsExactly) {
  const LoadedProblem one = loadProblemFile(kPaperCase);
  const LoadedProblem two = loadProblemFile(kPaperCase, {"solver.threads=2"});
  EXPECT_EQ(one.project.solver.solve.threads, 1);
  EXPECT_EQ(two.project.solver.solve.threads, 2);
  const PayloadSearchResult serial = findMaxPayload(one.problem, payloadSearchOptionsFrom(one.project.solver));
  const PayloadSearchResult parallel = findMaxPayload(two.problem, payloadSearchOptionsFrom(two.project.solver));
  ASSERT_TRUE(serial.found);
  ASSERT_TRUE(parallel.found);
  EXPECT_EQ(parallel.mpMax, serial.mpMax);
  EXPECT_EQ(parallel.accepted, serial.accepted);
  EXPECT_EQ(parallel.solves, serial.solves);
  EXPECT_EQ(parallel.newtonIterations, serial.newtonIterations);
  const OcpResult& a = *serial.runs.back();
  const OcpResult& b = *parallel.runs.back();
  ASSERT_EQ(a.bvp.y.cols(), b.bvp.y.cols());
  EXPECT_EQ((a.bvp.y - b.bvp.y).cwiseAbs().maxCoeff(), 0.0);
}

TEST(MaxPayloadSearch, ThreadsIsAProjectSettingWithBounds) {
  const Project p = loadProjectFile(kPaperCase, {"solver.threads=3"});
  EXPECT_EQ(payloadSearchOptionsFrom(p.solver).solve.threads, 3);
  EXPECT_EQ(loadProjectString(projectToJson(p), std::string(PAYLOAD_SOURCE_DIR) + "/models/twolink").solver.solve.threads, 3);  // round trip
  for (const char* bad : {"solver.threads=0", "solver.threads=17", "solver.threads=1.5", "solver.threads=\"2\""}) {
    try {
      loadProjectFile(kPaperCase, {bad});
      ADD_FAILURE() << bad << " was accepted";
    } catch (const std::exception& e) {
      EXPECT_NE(std::string(e.what()).find("solver.threads"), std::string::npos) << e.what();
    }
  }
}

}  // namespace
