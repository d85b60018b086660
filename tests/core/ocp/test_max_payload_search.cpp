// The payload search's fail-fast rule (solver.searchFailFast): with it, a failed warm attempt
// gets one mesh; without it, a second, refined one. Read from the project file like every
// solver setting.

#include "core/io/Project.hpp"
#include "core/ocp/MaxPayloadSearch.hpp"
#include "core/ocp/OptimalControlProblem.hpp"

#include <gtest/gtest.h>

#include <string>
#include <vector>

namespace {

using namespace payload;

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

TEST(MaxPayloadSearch, FailFastIsAProjectSetting) {
  EXPECT_TRUE(loadProjectFile(kPaperCase).solver.searchFailFast);
  const Project off = loadProjectFile(kPaperCase, {"solver.searchFailFast=false"});
  EXPECT_FALSE(off.solver.searchFailFast);
  EXPECT_FALSE(payloadSearchOptionsFrom(off.solver).failFast);
  // Saved and read back.
  EXPECT_FALSE(loadProjectString(projectToJson(off), std::string(PAYLOAD_SOURCE_DIR) + "/models/twolink", {},
                                 "again.json")
                   .solver.searchFailFast);
  try {
    loadProjectFile(kPaperCase, {"solver.searchFailFast=3"});
    FAIL() << "a number was accepted";
  } catch (const ProjectError& e) {
    EXPECT_NE(std::string(e.what()).find("solver.searchFailFast: must be true or false"), std::string::npos)
        << e.what();
  }
}

}  // namespace
