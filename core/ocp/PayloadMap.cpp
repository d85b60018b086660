#include "core/ocp/PayloadMap.hpp"

#include "core/ocp/ParallelFor.hpp"

#include "core/dynamics/DynamicsData.hpp"
#include "core/dynamics/Kinematics.hpp"
#include "core/model/PlanarInverseKinematics.hpp"

#include <algorithm>
#include <charconv>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <exception>
#include <limits>
#include <mutex>
#include <optional>
#include <sstream>
#include <stdexcept>
#include <thread>

namespace payload {

namespace {

constexpr double kOffPlane = 1e-6;  // m: a point farther off a planar arm's plane is out of its reach
constexpr double kParallel = 1e-9;  // |u × v| of unit axes below: parallel

double spacing(double lo, double hi, int count, int k) {
  if (count <= 1) return 0.5 * (lo + hi);
  return lo + (hi - lo) * static_cast<double>(k) / static_cast<double>(count - 1);
}

// The two-link planar solution for `branch`; Nearest takes the elbow solution nearer `fixed`
// (rad, Euclidean), elbow up on a tie, the other one when one is outside the joint ranges.
PlanarIkResult twoLinkCell(const PlanarArm& arm, const Eigen::Vector2d& target, MapBranch branch,
                           const Eigen::VectorXd& fixed) {
  if (branch == MapBranch::ElbowUp) return planarInverseKinematics(arm, target, Elbow::Up, fixed);
  if (branch == MapBranch::ElbowDown) return planarInverseKinematics(arm, target, Elbow::Down, fixed);
  const PlanarIkResult up = planarInverseKinematics(arm, target, Elbow::Up, fixed);
  const PlanarIkResult down = planarInverseKinematics(arm, target, Elbow::Down, fixed);
  if (!up.ok) return down.ok ? down : up;
  if (!down.ok) return up;
  return (down.q - fixed).norm() < (up.q - fixed).norm() ? down : up;
}

}  // namespace

double MapGrid::a(int ix) const { return spacing(a0, a1, nx, ix); }
double MapGrid::b(int iz) const { return spacing(b0, b1, nz, iz); }
Eigen::Vector3d MapGrid::point(int ix, int iz) const { return origin + a(ix) * u + b(iz) * v; }

std::string gridProblem(const MapGrid& g) {
  if (g.nx < 1 || g.nz < 1) return "the grid needs at least one cell along each axis";
  if (!g.origin.allFinite() || !g.u.allFinite() || !g.v.allFinite() || !std::isfinite(g.a0) ||
      !std::isfinite(g.a1) || !std::isfinite(g.b0) || !std::isfinite(g.b1))
    return "a number of the grid (origin, axes or extents) is not finite";
  if (g.nx > 1 && !(g.a0 < g.a1)) return "the first extent needs A < B when it has more than one cell";
  if (g.nz > 1 && !(g.b0 < g.b1)) return "the second extent needs A < B when it has more than one cell";
  if (std::abs(g.u.norm() - 1.0) > 1e-12 || std::abs(g.v.norm() - 1.0) > 1e-12)
    return "the axes must be unit vectors";
  if (g.u.cross(g.v).norm() < kParallel) return "the two axes are parallel";
  return "";
}

MapGrid planarGridFrame(const PlanarArm& arm, const Eigen::Vector3d& through) {
  MapGrid g;
  g.u = arm.u;
  g.v = arm.v;
  g.origin = arm.axis * arm.axis.dot(through);  // m: the plane's offset along the joint axis
  return g;
}

Eigen::Vector3d payloadPointAt(const RobotModel& model, const Eigen::VectorXd& q) {
  const DynamicsModel dynamics(model);
  DynamicsData<double> data(dynamics);
  forwardKinematics(dynamics, data, q);
  return data.payloadPosition;
}

const Eigen::VectorXd& fixedEndpoint(const OptimalControlProblem& problem, MapVary vary) {
  return vary == MapVary::Goal ? problem.q0 : problem.qf;
}

std::vector<MapCell> mapCells(const OptimalControlProblem& problem, const MapGrid& grid,
                              const MapOptions& options) {
  if (const std::string why = gridProblem(grid); !why.empty()) throw std::invalid_argument(why);
  if (!problem.model) throw std::invalid_argument("the problem has no model");
  const RobotModel& model = *problem.model;
  const Eigen::VectorXd& fixed = fixedEndpoint(problem, options.vary);
  const bool ranges = problem.constraints.jointPosition;
  std::optional<PlanarArm> arm = planarArmOf(model);
  if (arm && !ranges) {  // the URDF's ranges count only when the project enforces them
    std::fill(arm->lower.begin(), arm->lower.end(), -std::numeric_limits<double>::infinity());
    std::fill(arm->upper.begin(), arm->upper.end(), std::numeric_limits<double>::infinity());
  }
  const bool twoLink = arm && arm->dof() == 2;
  if (options.branch != MapBranch::Nearest && !twoLink)
    throw std::invalid_argument(
        "the elbow-up / elbow-down branches are for two-link planar arms; use nearest");
  SpatialIkOptions ik = options.ik;
  ik.jointLimits = ranges;
  ik.cancel = options.cancel;
  const double planeOffset = arm ? arm->axis.dot(payloadPointAt(model, fixed)) : 0.0;  // m

  std::vector<MapCell> cells;
  cells.reserve(static_cast<std::size_t>(grid.cells()));
  for (int iz = 0; iz < grid.nz; ++iz) {
    for (int ix = 0; ix < grid.nx; ++ix) {
      if (options.cancel && options.cancel->load()) return cells;
      MapCell c;
      c.ix = ix;
      c.iz = iz;
      c.index = iz * grid.nx + ix;
      c.point = grid.point(ix, iz);
      if (arm) {
        const double off = std::abs(arm->axis.dot(c.point) - planeOffset);
        if (off > kOffPlane) {
          char buffer[160];
          std::snprintf(buffer, sizeof buffer, "the point is %.3g m off the planar arm's plane", off);
          c.why = buffer;
        } else {
          const Eigen::Vector2d target = arm->toPlane(c.point);
          const PlanarIkResult r = twoLink ? twoLinkCell(*arm, target, options.branch, fixed)
                                           : planarInverseKinematics(*arm, target, Elbow::Up, fixed);
          c.reachable = r.ok;
          c.q = r.q;
          c.why = r.why;
        }
      } else {
        const SpatialIkResult r = spatialInverseKinematics(model, c.point, fixed, ik);
        if (r.why == "cancelled") return cells;
        c.reachable = r.ok;
        c.q = r.q;
        c.why = r.why;
      }
      if (c.reachable) {
        c.residual = (payloadPointAt(model, c.q) - c.point).norm();
      } else {
        c.q.resize(0);
      }
      cells.push_back(std::move(c));
    }
  }
  return cells;
}

OptimalControlProblem cellProblem(const OptimalControlProblem& base, const MapCell& cell, MapVary vary) {
  if (!cell.reachable || cell.q.size() != base.dof())
    throw std::invalid_argument("cell " + std::to_string(cell.index) + " has no configuration");
  OptimalControlProblem p = base;
  (vary == MapVary::Goal ? p.qf : p.q0) = cell.q;
  return p;
}

std::vector<MapCellOutcome> runPayloadMap(const OptimalControlProblem& base,
                                          const std::vector<MapCell>& cells, MapVary vary,
                                          const PayloadSearchOptions& search, const MapRunOptions& options) {
  std::vector<MapCellOutcome> out(cells.size());
  auto skipped = [&](std::size_t i) { return i < options.skip.size() && options.skip[i] != 0; };
  std::vector<int> jobs;
  for (std::size_t i = 0; i < cells.size(); ++i) {
    if (skipped(i)) continue;
    if (!cells[i].reachable) {
      out[i].computed = true;
      if (options.done) options.done(cells[i], out[i]);
    } else {
      jobs.push_back(static_cast<int>(i));
    }
  }
  if (jobs.empty()) return out;
  const int threads = std::clamp(options.threads, 1, static_cast<int>(jobs.size()));
  const std::atomic<bool>* cancel = options.cancel;

  auto solveCell = [&](std::size_t i) {
    const auto start = std::chrono::steady_clock::now();
    PayloadSearchOptions o = search;  // the cell's own cold search: nothing shared with a neighbour
    o.solve.cancel = cancel;
    o.solve.progress = nullptr;
    if (threads > 1) o.solve.threads = 1;  // the cells run in parallel already; numbers do not depend on it
    o.onAccepted = nullptr;
    o.onTried = nullptr;
    const OptimalControlProblem problem = cellProblem(base, cells[i], vary);
    const PayloadSearchResult r = findMaxPayload(problem, o);
    if (r.status == "cancelled") return;
    if (options.afterSearch && !options.afterSearch(cells[i], problem, r)) return;
    MapCellOutcome& c = out[i];
    c.computed = true;
    c.found = r.found;
    c.mpMax = r.mpMax;
    c.status = r.status;
    c.searchEnd = r.searchEnd;
    c.solves = r.solves;
    c.time_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    if (options.done) options.done(cells[i], c);
  };
  parallelFor(static_cast<int>(jobs.size()), threads,
              [&](int k) { solveCell(static_cast<std::size_t>(jobs[static_cast<std::size_t>(k)])); }, cancel);
  return out;
}

std::string shortestText(double x) {
  if (std::isnan(x)) return "nan";
  if (std::isinf(x)) return x > 0 ? "inf" : "-inf";
  if (x == 0.0) x = 0.0;  // −0 prints as 0
  char buffer[64];
  const auto r = std::to_chars(buffer, buffer + sizeof buffer, x);
  return std::string(buffer, r.ptr);
}

std::vector<std::string> mapCsvColumns(bool limit) {
  std::vector<std::string> c = {"cell",          "ix",     "iz",    "x", "y", "z", "status", "mp_max",
                                "search_status", "solves", "time_s"};
  if (limit) {
    c.push_back("mp_limit");
    c.push_back("limit_status");
  }
  return c;
}

std::vector<std::string> mapCsvFields(const MapCell& cell, const MapCellOutcome& outcome,
                                      const std::vector<std::string>& extra) {
  char time[32];
  std::snprintf(time, sizeof time, "%.4f", outcome.time_s);  // s, wall: not part of the result
  std::vector<std::string> f = {std::to_string(cell.index),
                                std::to_string(cell.ix),
                                std::to_string(cell.iz),
                                shortestText(cell.point.x()),
                                shortestText(cell.point.y()),
                                shortestText(cell.point.z()),
                                cell.reachable ? "reachable" : "unreachable",
                                outcome.found ? shortestText(outcome.mpMax) : "",
                                outcome.status,
                                std::to_string(outcome.solves),
                                cell.reachable ? std::string(time) : "0"};
  f.insert(f.end(), extra.begin(), extra.end());
  return f;
}

std::string joinCsv(const std::vector<std::string>& fields) {
  std::string s;
  for (std::size_t i = 0; i < fields.size(); ++i) {
    if (i) s += ',';
    s += fields[i];
  }
  return s;
}

std::map<int, std::vector<std::string>> readMapCsv(const std::string& text, const std::vector<MapCell>& cells,
                                                   bool limit, bool* truncated) {
  if (truncated) *truncated = false;
  const std::vector<std::string> columns = mapCsvColumns(limit);
  std::map<int, std::vector<std::string>> out;
  std::size_t begin = 0;
  int lineNumber = 0;
  // One pass over the lines: the loop ends at the end of the text.
  while (begin < text.size()) {
    const std::size_t end = text.find('\n', begin);
    ++lineNumber;
    const bool complete = end != std::string::npos;
    std::string line = text.substr(begin, complete ? end - begin : std::string::npos);
    begin = complete ? end + 1 : text.size();
    if (!line.empty() && line.back() == '\r') line.pop_back();
    if (lineNumber == 1) {
      if (line != joinCsv(columns))
        throw std::runtime_error("line 1: the header is not the map's (" + joinCsv(columns) +
                                 (limit ? "" : "; a file written with --limit needs --limit") + ")");
      continue;
    }
    if (!complete) {  // cut off while it was being written
      if (truncated && !line.empty()) *truncated = true;
      break;
    }
    if (line.empty() || line[0] == '#') continue;  // a comment (a shard's trailer, stdout's summary)
    std::vector<std::string> f;
    std::size_t from = 0;
    for (std::size_t k = 0; k <= line.size(); ++k) {
      if (k == line.size() || line[k] == ',') {
        f.push_back(line.substr(from, k - from));
        from = k + 1;
      }
    }
    const std::string where = "line " + std::to_string(lineNumber) + ": ";
    if (f.size() != columns.size())
      throw std::runtime_error(where + std::to_string(f.size()) + " fields, the map has " +
                               std::to_string(columns.size()));
    int index = -1;
    const auto parsed = std::from_chars(f[0].data(), f[0].data() + f[0].size(), index);
    if (parsed.ec != std::errc() || parsed.ptr != f[0].data() + f[0].size() || index < 0 ||
        index >= static_cast<int>(cells.size()))
      throw std::runtime_error(where + "cell '" + f[0] + "' is not a cell of this " +
                               std::to_string(cells.size()) + "-cell grid");
    const std::vector<std::string> expected = mapCsvFields(cells[static_cast<std::size_t>(index)], {});
    for (std::size_t k = 1; k <= 6; ++k)
      if (f[k] != expected[k])
        throw std::runtime_error(where + "cell " + f[0] + " has " + columns[k] + " = " + f[k] +
                                 ", this grid " + expected[k] + " (another grid, project or branch)");
    if (f[8] == "cancelled") continue;  // not a result: solve it again
    out.emplace(index, std::move(f));
  }
  return out;
}

}  // namespace payload
