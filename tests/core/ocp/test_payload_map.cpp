// The workspace map (core/ocp/PayloadMap): its cells against the paper's search run by hand on
// the same goal configurations, the thread count, out-of-reach cells and resuming from a cut-off
// CSV. The two-link arm of models/twolink: L1 = L2 = 1 m, shoulder at the origin, both joints
// about −y, so the payload point is (cos q1 + cos(q1 + q2), 0, sin q1 + sin(q1 + q2)) m.

#include "core/io/ProjectOptions.hpp"
#include "core/model/PlanarInverseKinematics.hpp"
#include "core/ocp/MaxPayloadSearch.hpp"
#include "core/ocp/PayloadMap.hpp"
#include "tests/support/LoadProblem.hpp"

#include <gtest/gtest.h>

#include <atomic>
#include <cmath>
#include <numbers>
#include <stdexcept>
#include <string>
#include <vector>

using namespace payload;

namespace {

constexpr double kPi = std::numbers::pi;

// A coarser accuracy e than the paper's (0.05 kg, not 0.01): fewer solves per cell, the same
// code path.
const std::vector<std::string> kFaster = {"solver.payloadAccuracy=0.05"};

OptimalControlProblem twoLink() {
  return payload::testing::loadProblem("models/twolink/twolink.json", kFaster);
}

// x ∈ {0, 1.1, 2.2} m, z ∈ {0.5, 1, 1.5} m: the column x = 2.2 m is beyond L1 + L2 = 2 m.
MapGrid threeByThree(const OptimalControlProblem& p) {
  MapGrid g = planarGridFrame(*planarArmOf(*p.model), payloadPointAt(*p.model, p.q0));
  g.a0 = 0.0;
  g.a1 = 2.2;
  g.b0 = 0.5;
  g.b1 = 1.5;
  g.nx = 3;
  g.nz = 3;
  return g;
}

Eigen::Vector2d tip(const Eigen::VectorXd& q) {  // m, (x, z)
  return {std::cos(q(0)) + std::cos(q(0) + q(1)), std::sin(q(0)) + std::sin(q(0) + q(1))};
}

double nearestTurn(double angle, double near) {
  return angle + 2.0 * kPi * std::round((near - angle) / (2.0 * kPi));
}

// The two elbow solutions by the law of cosines, each angle shifted by whole turns nearest the
// start q0; the one nearer q0 (Euclidean, rad).
Eigen::VectorXd nearestSolution(const Eigen::Vector2d& target, const Eigen::VectorXd& q0) {
  const double c2 = (target.squaredNorm() - 2.0) / 2.0;  // cos q2, L1 = L2 = 1 m
  Eigen::VectorXd best;
  for (double sign : {1.0, -1.0}) {
    const double q2 = sign * std::acos(c2);
    const double q1 = std::atan2(target.y(), target.x()) - std::atan2(std::sin(q2), 1.0 + std::cos(q2));
    Eigen::VectorXd q(2);
    q << nearestTurn(q1, q0(0)), nearestTurn(q2, q0(1));
    if (best.size() == 0 || (q - q0).norm() < (best - q0).norm()) best = q;
  }
  return best;
}

TEST(PayloadMap, TwoLinkThreeByThreeEqualsTheSearchRunByHandOnEachCell) {
  const OptimalControlProblem p = twoLink();
  const std::vector<MapCell> cells = mapCells(p, threeByThree(p), {});
  ASSERT_EQ(cells.size(), 9u);
  const PayloadSearchOptions search = payloadSearchOptionsFrom(
      loadProjectFile(std::string(PAYLOAD_SOURCE_DIR) + "/models/twolink/twolink.json", kFaster).solver);
  const std::vector<MapCellOutcome> map = runPayloadMap(p, cells, MapVary::Goal, search, {});
  int solved = 0;
  for (const MapCell& c : cells) {
    const double x = 1.1 * c.ix, z = 0.5 + 0.5 * c.iz;  // m, the grid by hand
    EXPECT_EQ(c.index, 3 * c.iz + c.ix);
    EXPECT_NEAR(c.point.x(), x, 1e-15);
    EXPECT_NEAR(c.point.y(), 0.0, 1e-15);
    EXPECT_NEAR(c.point.z(), z, 1e-15);
    const MapCellOutcome& o = map[static_cast<size_t>(c.index)];
    EXPECT_TRUE(o.computed);
    if (std::hypot(x, z) > 2.0) {
      EXPECT_FALSE(c.reachable) << c.index;
      EXPECT_FALSE(o.found);
      EXPECT_TRUE(o.searchEnd.empty());
      EXPECT_EQ(o.solves, 0);
      continue;
    }
    ASSERT_TRUE(c.reachable) << c.index << ": " << c.why;
    EXPECT_LT((tip(c.q) - Eigen::Vector2d(x, z)).norm(), 1e-9);
    const Eigen::VectorXd expected = nearestSolution({x, z}, p.q0);
    EXPECT_NEAR(c.q(0), expected(0), 1e-9) << c.index;
    EXPECT_NEAR(c.q(1), expected(1), 1e-9) << c.index;
    // By hand: the project's problem with the goal at this configuration, the project's search.
    OptimalControlProblem byHand = p;
    byHand.qf = c.q;
    const PayloadSearchResult r = findMaxPayload(byHand, search);
    EXPECT_EQ(o.found, r.found) << c.index;
    EXPECT_EQ(o.mpMax, r.mpMax) << c.index;  // bit for bit
    EXPECT_EQ(o.status, r.status) << c.index;
    EXPECT_EQ(o.searchEnd, r.searchEnd) << c.index;
    EXPECT_FALSE(o.searchEnd.empty()) << c.index;  // a found payload says how its search ended
    EXPECT_EQ(o.solves, r.solves) << c.index;
    EXPECT_EQ(o.status, "found") << c.index;
    ++solved;
  }
  EXPECT_EQ(solved, 6);
}

TEST(PayloadMap, TwoThreadsGiveTheNumbersOfOne) {
  const OptimalControlProblem p = twoLink();
  const std::vector<MapCell> cells = mapCells(p, threeByThree(p), {});
  const PayloadSearchOptions search = payloadSearchOptionsFrom(
      loadProjectFile(std::string(PAYLOAD_SOURCE_DIR) + "/models/twolink/twolink.json", kFaster).solver);
  MapRunOptions one, two;
  two.threads = 2;
  std::atomic<int> calls{0};
  two.done = [&](const MapCell&, const MapCellOutcome&) { calls.fetch_add(1); };
  const auto a = runPayloadMap(p, cells, MapVary::Goal, search, one);
  const auto b = runPayloadMap(p, cells, MapVary::Goal, search, two);
  EXPECT_EQ(calls.load(), 9);  // every cell reported once, the unreachable ones included
  for (size_t i = 0; i < cells.size(); ++i) {
    EXPECT_EQ(a[i].mpMax, b[i].mpMax) << i;
    EXPECT_EQ(a[i].status, b[i].status) << i;
    EXPECT_EQ(a[i].solves, b[i].solves) << i;
    EXPECT_EQ(a[i].found, b[i].found) << i;
  }
}

TEST(PayloadMap, PointsOutOfReachOrOffThePlaneAreUnreachableNotErrors) {
  const OptimalControlProblem p = twoLink();
  MapGrid g = threeByThree(p);
  g.a0 = 2.01;  // |p| > L1 + L2 = 2 m everywhere
  g.a1 = 3.0;
  const std::vector<MapCell> far = mapCells(p, g, {});
  ASSERT_EQ(far.size(), 9u);
  for (const MapCell& c : far) {
    EXPECT_FALSE(c.reachable);
    EXPECT_NE(c.why.find("reaches"), std::string::npos) << c.why;
  }
  MapGrid off = threeByThree(p);
  off.origin.y() = 0.25;  // m off the arm's x–z plane
  for (const MapCell& c : mapCells(p, off, {})) {
    EXPECT_FALSE(c.reachable);
    EXPECT_NE(c.why.find("off the planar arm's plane"), std::string::npos) << c.why;
  }
  // Start varied instead: the same points, the goal kept.
  MapOptions start;
  start.vary = MapVary::Start;
  const auto cells = mapCells(p, threeByThree(p), start);
  EXPECT_FALSE(cells[2].reachable);
  ASSERT_TRUE(cells[0].reachable);
  EXPECT_EQ(cellProblem(p, cells[0], MapVary::Start).qf, p.qf);
  EXPECT_EQ(cellProblem(p, cells[0], MapVary::Start).q0, cells[0].q);
  // Bad grids are refused by name.
  MapGrid bad = threeByThree(p);
  bad.a1 = std::nan("");
  EXPECT_THROW(mapCells(p, bad, {}), std::invalid_argument);
  bad = threeByThree(p);
  bad.nx = 0;
  EXPECT_NE(gridProblem(bad), "");
}

std::string csvOf(const std::vector<std::vector<std::string>>& rows) {
  std::string s = joinCsv(mapCsvColumns(false)) + "\n";
  for (const auto& f : rows)
    if (!f.empty()) s += joinCsv(f) + "\n";
  return s;
}

// The lines without their last field (time_s, a wall time: not part of the result).
std::vector<std::string> withoutTimes(const std::string& csv) {
  std::vector<std::string> out;
  size_t begin = 0;
  while (begin < csv.size()) {
    const size_t end = csv.find('\n', begin);
    const std::string line = csv.substr(begin, end - begin);
    out.push_back(line.substr(0, line.rfind(',')));
    begin = end + 1;
  }
  return out;
}

TEST(PayloadMap, ResumingACutOffCsvGivesTheSameFile) {
  const OptimalControlProblem p = twoLink();
  const std::vector<MapCell> cells = mapCells(p, threeByThree(p), {});
  const PayloadSearchOptions search = payloadSearchOptionsFrom(
      loadProjectFile(std::string(PAYLOAD_SOURCE_DIR) + "/models/twolink/twolink.json", kFaster).solver);
  std::vector<std::vector<std::string>> full(cells.size());
  MapRunOptions run;
  run.done = [&](const MapCell& c, const MapCellOutcome& o) {
    full[static_cast<size_t>(c.index)] = mapCsvFields(c, o);
  };
  runPayloadMap(p, cells, MapVary::Goal, search, run);
  const std::string whole = csvOf(full);

  // A partial file as a run stopped mid-line leaves it: the header, four cells in finishing
  // order (not cell order), half of a fifth line.
  std::string partial = joinCsv(mapCsvColumns(false)) + "\n";
  for (int i : {4, 0, 2, 7}) partial += joinCsv(full[static_cast<size_t>(i)]) + "\n";
  partial += joinCsv(full[1]).substr(0, 12);
  bool truncated = false;
  const auto known = readMapCsv(partial, cells, false, &truncated);
  EXPECT_TRUE(truncated);
  ASSERT_EQ(known.size(), 4u);

  std::vector<std::vector<std::string>> resumed(cells.size());
  MapRunOptions rest;
  rest.skip.assign(cells.size(), 0);
  for (const auto& [i, f] : known) {
    resumed[static_cast<size_t>(i)] = f;
    rest.skip[static_cast<size_t>(i)] = 1;
  }
  int solvedAgain = 0;
  rest.done = [&](const MapCell& c, const MapCellOutcome& o) {
    resumed[static_cast<size_t>(c.index)] = mapCsvFields(c, o);
    solvedAgain += c.reachable ? 1 : 0;
  };
  runPayloadMap(p, cells, MapVary::Goal, search, rest);
  EXPECT_EQ(solvedAgain, 3);  // six reachable cells, three of them (0, 4, 7) in the file
  EXPECT_EQ(withoutTimes(csvOf(resumed)), withoutTimes(whole));
  // The resumed cells keep their own lines, time included.
  EXPECT_EQ(resumed[4], full[4]);

  // A file of another grid is refused, naming the line.
  MapGrid other = threeByThree(p);
  other.a1 = 2.0;
  const auto otherCells = mapCells(p, other, {});
  try {
    readMapCsv(whole, otherCells, false);
    ADD_FAILURE() << "another grid's file was accepted";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("line 3: cell 1 has x = 1.1"), std::string::npos) << e.what();
  }
  EXPECT_THROW(readMapCsv(whole, cells, true), std::runtime_error);  // the header of a --limit map
}

TEST(PayloadMap, CommentLinesOfAShardsCsvAreSkipped) {
  // A shard's CSV ends with '# shard K/N' and '# study {...}'; stdout's with a '#' summary.
  const OptimalControlProblem p = twoLink();
  const std::vector<MapCell> cells = mapCells(p, threeByThree(p), {});
  std::string text = joinCsv(mapCsvColumns(false)) + "\n";
  for (int i : {1, 4, 7}) text += joinCsv(mapCsvFields(cells[static_cast<size_t>(i)], {})) + "\n";
  text += "# shard 1/3\n# study {\"verb\":\"map\"}\n# 3 of 9 cells (3 unreachable)\n";
  bool truncated = true;
  const auto known = readMapCsv(text, cells, false, &truncated);
  EXPECT_FALSE(truncated);
  ASSERT_EQ(known.size(), 3u);
  EXPECT_EQ(known.begin()->first, 1);
  EXPECT_EQ(known.rbegin()->first, 7);
}

}  // namespace
