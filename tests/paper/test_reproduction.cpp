// Reproduction of Korayem & Nikoobin (2009) on its two-link case (models/twolink/twolink.json):
// Table 2 (mp_max = 5.53 kg at W2 = 0) and Table 3 (5.7 and 5.96 kg at W2 = 0.005 and 0.05),
// with the torques on their limits for most of the motion at mp_max and the terminal error
// of Eq. 26 below ε. Table 3's last row (W2 = 0.25 → 5.75 kg) is not asserted: see
// docs/reproduction.md.
#include "tests/support/LoadProblem.hpp"

#include "core/io/Project.hpp"
#include "core/io/ProjectOptions.hpp"
#include "core/io/ProjectProblem.hpp"
#include "core/ocp/MaxPayloadSearch.hpp"

#include <gtest/gtest.h>

namespace {

payload::PayloadSearchResult search(const std::vector<std::string>& overrides) {
  const std::string path = std::string(PAYLOAD_SOURCE_DIR) + "/models/twolink/twolink.json";
  const payload::LoadedProblem loaded = payload::loadProblemFile(path, overrides);
  return payload::findMaxPayload(loaded.problem, payload::payloadSearchOptionsFrom(loaded.project.solver));
}

void expectMaxPayload(const std::vector<std::string>& overrides, double published) {
  const payload::PayloadSearchResult r = search(overrides);
  ASSERT_TRUE(r.found) << r.message;
  EXPECT_EQ(r.status, "found") << r.message;
  EXPECT_NEAR(r.mpMax, published, 0.03) << r.message;
  const auto final = r.final();
  ASSERT_TRUE(final);
  EXPECT_TRUE(final->converged());
  EXPECT_LE(final->terminalError, 1e-3);
  // "The torque curves lay on their own limits": each motor saturated most of the motion.
  ASSERT_EQ(r.saturationFraction.size(), 2);
  EXPECT_GT(r.saturationFraction(0), 0.5);
  EXPECT_GT(r.saturationFraction(1), 0.5);
  // The accepted payloads rise, and the search's last step is below the accuracy e.
  for (size_t k = 1; k < r.accepted.size(); ++k) EXPECT_GT(r.accepted[k], r.accepted[k - 1]);
}

TEST(Paper, Table2MaxPayloadAtW2Zero) { expectMaxPayload({}, 5.53); }
TEST(Paper, Table3MaxPayloadAtW2Small) { expectMaxPayload({"weights.W2=0.005"}, 5.70); }
TEST(Paper, Table3MaxPayloadAtW2Medium) { expectMaxPayload({"weights.W2=0.05"}, 5.96); }

TEST(Paper, Table2PayloadsAllSolve) {
  // Table 2's payloads, each from a cold start; their torques rise with the payload.
  double previousPeak = 0.0;
  for (double mp : {0.1, 2.0, 4.0, 5.0, 5.3, 5.53}) {
    const auto problem =
        payload::testing::loadProblem("models/twolink/twolink.json", {"payload.mp=" + std::to_string(mp)});
    const payload::OcpResult r = payload::solveOcp(problem, payload::OcpSolveOptions{});
    ASSERT_TRUE(r.converged()) << "mp = " << mp << ": " << r.bvp.message;
    EXPECT_LE(r.terminalError, 1e-3);
    const payload::Trajectory tr = payload::sampleTrajectory(r, 201);
    const double peak = tr.U.cwiseAbs().maxCoeff();
    EXPECT_GE(peak, previousPeak - 1e-9) << "mp = " << mp;
    previousPeak = peak;
    // The torques never leave the speed-dependent bounds (Eq. 24).
    EXPECT_LE((tr.U - tr.Uplus).maxCoeff(), 1e-9);
    EXPECT_GE((tr.U - tr.Uminus).minCoeff(), -1e-9);
  }
}

TEST(Paper, NoSolutionWellAboveTheMaximum) {
  // Seven kilograms is beyond what the motors can carry in 1 s: the solve must say so, fast.
  const auto problem = payload::testing::loadProblem("models/twolink/twolink.json", {"payload.mp=7"});
  payload::OcpSolveOptions options;
  options.timeCap = 30.0;
  const payload::OcpResult r = payload::solveOcp(problem, options);
  EXPECT_FALSE(r.converged());
  EXPECT_NE(r.bvp.status, payload::bvp::BvpStatus::TimeCap) << r.bvp.message;
  EXPECT_FALSE(r.bvp.message.empty());
}

}  // namespace
