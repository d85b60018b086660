#include "app/cli/MapCommand.hpp"

#include "app/cli/CliProject.hpp"
#include "app/cli/FlagTable.hpp"
#include "app/cli/Shard.hpp"
#include "app/cli/VerbRunner.hpp"
#include "core/base/InputLimits.hpp"
#include "core/direct/DirectLimit.hpp"
#include "core/io/AtomicFile.hpp"
#include "core/io/ProjectOptions.hpp"
#include "core/model/PlanarInverseKinematics.hpp"
#include "core/ocp/OcpResult.hpp"
#include "core/ocp/PayloadMap.hpp"

#include <nlohmann/json.hpp>

#include <atomic>
#include <chrono>
#include <cmath>
#include <csignal>
#include <cstdio>
#include <fstream>
#include <initializer_list>
#include <mutex>
#include <numbers>
#include <optional>
#include <sstream>
#include <stdexcept>
#include <thread>
#include <utility>

namespace payload::cli {

namespace {

using nlohmann::json;

constexpr int kMaxCellsPerAxis = 1000;

// The value of `flag` named `v` among `names`; else a UsageError listing them
// ("--vary: 'x' is not goal or start").
template <class E>
E choice(const char* flag, const std::string& v, std::initializer_list<std::pair<const char*, E>> names) {
  std::string listed;
  std::size_t k = 0;
  for (const auto& [name, value] : names) {
    if (v == name) return value;
    listed += (k == 0 ? "" : k + 1 == names.size() ? " or " : ", ") + std::string(name);
    ++k;
  }
  throw UsageError(std::string(flag) + ": '" + v + "' is not " + listed);
}

struct MapArguments {
  std::string project;
  std::vector<std::string> overrides;
  int nx = 0, nz = 0;  // 0: no --grid
  std::optional<std::pair<double, double>> x, z;  // m, planar arms
  std::optional<Eigen::Vector3d> origin;          // m, world
  std::optional<Eigen::Matrix<double, 6, 1>> axes;
  std::optional<std::pair<double, double>> extentU, extentV;  // m
  MapVary vary = MapVary::Goal;
  MapBranch branch = MapBranch::Nearest;
  std::string branchText = "nearest";
  bool limit = false;
  int intervals = 20;
  int threads = 0;  // 0: hardware concurrency
  std::string csv;
  std::string resume;
  bool json = false;
  Shard shard;           // --shard K/N: only the cells i with i mod N = K
  bool noTimes = false;  // --no-times: no wall times in the output (time_s empty / null)
};

// A finite number, the whole of `text`; UsageError naming the flag otherwise.
double finiteNumber(const std::string& flag, const std::string& text) {
  char* end = nullptr;
  const double v = std::strtod(text.c_str(), &end);
  if (text.empty() || end != text.c_str() + text.size() || !std::isfinite(v))
    throw UsageError(flag + ": '" + text + "' is not a finite number");
  return v;
}

std::vector<double> numberList(const std::string& flag, const std::string& text, char separator,
                               size_t count) {
  std::vector<double> out;
  std::string item;
  std::stringstream in(text);
  while (std::getline(in, item, separator) && out.size() <= count) out.push_back(finiteNumber(flag, item));
  if (out.size() != count || (!text.empty() && text.back() == separator))
    throw UsageError(flag + " needs " + std::to_string(count) + " numbers separated by '" + separator +
                     "', got '" + text + "'");
  return out;
}

std::pair<double, double> range(const std::string& flag, const std::string& text) {
  const std::vector<double> v = numberList(flag, text, ':', 2);
  if (!(v[0] <= v[1])) throw UsageError(flag + " needs A:B with A <= B, got '" + text + "'");
  return {v[0], v[1]};
}

constexpr const char* kUsage =
    "Usage: payload-cli map PROJECT [--set KEY=VALUE]... --grid NXxNZ\n"
    "                       [--x A:B] [--z A:B]                                  (planar arms)\n"
    "                       --origin x,y,z --axes ux,uy,uz,vx,vy,vz --extent a:b,c:d  (spatial arms)\n"
    "                       [--vary goal|start] [--branch elbow-up|elbow-down|nearest]\n"
    "                       [--limit] [--intervals N] [--threads N] [--csv FILE] [--json] [--resume FILE]\n"
    "                       [--shard K/N] [--no-times]\n"
    "  mp_max (the paper's search) over a plane grid of payload-point positions of the goal (or the\n"
    "  start), the other endpoint fixed; the configuration of a cell by inverse kinematics, cells out\n"
    "  of reach marked unreachable. Every cell is solved from its own cold start: the numbers do not\n"
    "  depend on --threads (default all cores) or on the order the cells run in.\n";

void declareFlags(FlagTable& table, MapArguments& a) {
  table.word(a.project, "project file");
  table.value("--set", "KEY=VALUE", "override a project key (as for solve)",
              [&a](const std::string& v) { a.overrides.push_back(v); });
  table.value("--grid", "NXxNZ", "NX by NZ cells (1 to 1000 each), the ends of the ranges included",
              [&a](const std::string& g) {
                const size_t cut = g.find('x');
                if (cut == std::string::npos)
                  throw UsageError("--grid needs NXxNZ (e.g. 40x40), got '" + g + "'");
                a.nx = wholeNumber("--grid", g.substr(0, cut), 1, kMaxCellsPerAxis);
                a.nz = wholeNumber("--grid", g.substr(cut + 1), 1, kMaxCellsPerAxis);
              });
  table.value("--x", "A:B",
              "planar arms: m along the first in-plane axis (default: the reach\n"
              "around the shoulder)",
              [&a](const std::string& v) { a.x = range("--x", v); });
  table.value("--z", "A:B",
              "planar arms: m along the second in-plane axis (default: the reach\n"
              "around the shoulder)",
              [&a](const std::string& v) { a.z = range("--z", v); });
  table.value("--origin", "x,y,z", "spatial arms: the plane section's origin (m, world)",
              [&a](const std::string& text) {
                const auto v = numberList("--origin", text, ',', 3);
                a.origin = Eigen::Vector3d(v[0], v[1], v[2]);
              });
  table.value("--axes", "ux,uy,uz,vx,vy,vz", "spatial arms: its two directions u and v (not parallel)",
              [&a](const std::string& text) {
                const auto v = numberList("--axes", text, ',', 6);
                a.axes = Eigen::Matrix<double, 6, 1>(v.data());
              });
  table.value("--extent", "a:b,c:d", "spatial arms: the grid's ranges along u and along v (m)",
              [&a](const std::string& e) {
                const size_t comma = e.find(',');
                if (comma == std::string::npos) throw UsageError("--extent needs a:b,c:d, got '" + e + "'");
                a.extentU = range("--extent", e.substr(0, comma));
                a.extentV = range("--extent", e.substr(comma + 1));
              });
  table.value("--vary", "goal|start", "the endpoint the grid moves (default goal), the other fixed",
              [&a](const std::string& v) {
                a.vary = choice<MapVary>("--vary", v, {{"goal", MapVary::Goal}, {"start", MapVary::Start}});
              });
  table.value("--branch", "elbow-up|elbow-down|nearest",
              "the inverse kinematics' solution: nearest (default) to the\n"
              "fixed endpoint's configuration; elbow-up, elbow-down: two-link planar arms only",
              [&a](const std::string& v) {
                a.branch = choice<MapBranch>("--branch", v,
                                  {{"elbow-up", MapBranch::ElbowUp},
                                   {"elbow-down", MapBranch::ElbowDown},
                                   {"nearest", MapBranch::Nearest}});
                a.branchText = v;
              });
  table.text("--csv", "FILE",
             "the map, written atomically at the end; FILE.partial gets each cell as it ends", a.csv);
  table.text("--resume", "FILE",
             "take the cells of an earlier run's CSV (FILE or FILE.partial), solve the rest", a.resume);
  table.flag("--json", "one JSON object on stdout instead of the CSV", a.json);
  table.flag("--limit", "also the direct limit mp_limit per cell (slow; see payload-cli limit)", a.limit);
  table.value("--intervals", "N", "the first mesh of --limit (default 20)",
              [&a](const std::string& v) { a.intervals = wholeNumber("--intervals", v, 2, 5000); });
  table.value("--threads", "N", "cells at once (default all cores)",
              [&a](const std::string& v) { a.threads = wholeNumber("--threads", v, 1, 1024); });
  table.value("--shard", "K/N", "only the cells i with i mod N = K, with what payload-cli merge needs",
              [&a](const std::string& v) { a.shard = parseShard(v); });
  table.flag("--no-times", "leave the wall times out (time_s empty or null), for byte-wise comparisons",
             a.noTimes);
  table.note("Ctrl-C stops after the cells in progress; the cells done are kept in --csv for --resume.");
}

// What the flags must give together: a project, a grid, one kind of plane.
void checkArguments(const MapArguments& a) {
  if (a.project.empty() || a.nx == 0)
    throw UsageError("usage: payload-cli map PROJECT --grid NXxNZ ... (see --help)");
  const bool section = a.origin || a.axes || a.extentU;
  if (section && !(a.origin && a.axes && a.extentU))
    throw UsageError("a plane section needs all of --origin, --axes and --extent");
  if (section && (a.x || a.z))
    throw UsageError("--x/--z (planar arms) and --origin/--axes/--extent (spatial arms) do not mix");
}

// Set by SIGINT; the solvers poll it (OcpSolveOptions::cancel, LimitOptions::cancel).
std::atomic<bool> gInterrupted{false};
static_assert(std::atomic<bool>::is_always_lock_free, "the SIGINT handler needs a lock-free flag");

extern "C" void onInterrupt(int) {
  gInterrupted.store(true);
  std::signal(SIGINT, SIG_DFL);  // a second Ctrl-C ends the process at once
}

// Installs the handler for the lifetime of the object, restoring the previous one after.
class InterruptGuard {
 public:
  InterruptGuard() {
    gInterrupted.store(false);
    previous_ = std::signal(SIGINT, onInterrupt);
  }
  ~InterruptGuard() { std::signal(SIGINT, previous_ == SIG_ERR ? SIG_DFL : previous_); }
  InterruptGuard(const InterruptGuard&) = delete;
  InterruptGuard& operator=(const InterruptGuard&) = delete;

 private:
  void (*previous_)(int) = SIG_DFL;
};

std::string readWhole(const std::string& path) {
  if (const std::string why = fileSizeProblem(path, kMaxProjectBytes, "the resume file"); !why.empty())
    throw std::runtime_error(why);
  std::ifstream in(path, std::ios::binary);
  if (!in) throw std::runtime_error(path + ": cannot be read");
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

json vectorJson(const Eigen::VectorXd& v) {
  json a = json::array();
  for (Eigen::Index i = 0; i < v.size(); ++i) a.push_back(v(i));
  return a;
}

// rad → deg for revolute joints, m kept for prismatic ones (the project file's units).
json configurationJson(const RobotModel& model, const Eigen::VectorXd& q) {
  json a = json::array();
  for (Eigen::Index i = 0; i < q.size(); ++i) {
    const bool prismatic = model.joints[static_cast<size_t>(i)].type == JointType::Prismatic;
    a.push_back(prismatic ? q(i) : q(i) * 180.0 / std::numbers::pi);
  }
  return a;
}

json numberOrNull(const std::string& text) {
  if (text.empty()) return nullptr;
  return std::strtod(text.c_str(), nullptr);
}

json cellJson(const std::vector<std::string>& f, const MapCell& cell, const RobotModel& model, bool limit) {
  json c = {{"cell", std::stoi(f[0])},
            {"ix", std::stoi(f[1])},
            {"iz", std::stoi(f[2])},
            {"x", numberOrNull(f[3])},
            {"y", numberOrNull(f[4])},
            {"z", numberOrNull(f[5])},
            {"status", f[6]},
            {"mp_max", numberOrNull(f[7])},
            {"search_status", f[8].empty() ? json(nullptr) : json(f[8])},
            {"solves", std::stoi(f[9])},
            {"time_s", numberOrNull(f[10])}};
  if (limit) {
    c["mp_limit"] = numberOrNull(f[11]);
    c["limit_status"] = f[12].empty() ? json(nullptr) : json(f[12]);
  }
  if (cell.reachable)
    c["q"] = configurationJson(model, cell.q);
  else
    c["reason"] = cell.why;
  return c;
}

// "" when `text` (a map CSV) has no "# study" line or the same study; else the first key of the
// study that differs ("study" itself when the line is not JSON).
std::string otherStudy(const std::string& text, const json& study) {
  std::istringstream in(text);
  std::string line;
  while (std::getline(in, line)) {
    if (line.rfind("# study ", 0) != 0) continue;
    json theirs = json::parse(line.substr(8), nullptr, false);
    if (theirs.is_discarded() || !theirs.is_object()) return "study";
    for (auto it = study.begin(); it != study.end(); ++it)
      if (!theirs.contains(it.key()) || theirs[it.key()] != it.value()) return it.key();
    return "";
  }
  return "";
}

int body(const MapArguments& a) {
  const auto start = std::chrono::steady_clock::now();
  InterruptGuard interruptGuard;
  const LoadedProject loaded = loadProjectForCli(a.project, a.overrides);
  const OptimalControlProblem& problem = loaded.problem;
  const RobotModel& model = *problem.model;
  const Eigen::VectorXd& fixed = fixedEndpoint(problem, a.vary);

  MapGrid grid;
  const std::optional<PlanarArm> arm = planarArmOf(model);
  const bool section = a.origin.has_value();
  if (arm && section)
    throw UsageError(
        "this arm is planar: its map is in its plane, by --x and --z (not --origin/--axes/--extent)");
  if (!arm && !section)
    throw UsageError("this arm is spatial: give the plane section by --origin, --axes and --extent");
  if (arm) {
    grid = planarGridFrame(*arm, payloadPointAt(model, fixed));
    // Default: the square around the shoulder that holds the whole reach (m, in-plane).
    const auto [x0, x1] =
        a.x.value_or(std::pair{arm->shoulder.x() - arm->maxReach, arm->shoulder.x() + arm->maxReach});
    const auto [z0, z1] =
        a.z.value_or(std::pair{arm->shoulder.y() - arm->maxReach, arm->shoulder.y() + arm->maxReach});
    grid.a0 = x0;
    grid.a1 = x1;
    grid.b0 = z0;
    grid.b1 = z1;
  } else {
    const Eigen::Matrix<double, 6, 1>& axes = *a.axes;
    const Eigen::Vector3d u = axes.head<3>(), v = axes.tail<3>();
    if (u.norm() == 0.0 || v.norm() == 0.0) throw UsageError("--axes: an axis has zero length");
    grid.origin = *a.origin;
    grid.u = u.normalized();
    grid.v = v.normalized();
    grid.a0 = a.extentU->first;
    grid.a1 = a.extentU->second;
    grid.b0 = a.extentV->first;
    grid.b1 = a.extentV->second;
  }
  grid.nx = a.nx;
  grid.nz = a.nz;
  if (grid.nx > 1 && !(grid.a0 < grid.a1))
    throw UsageError(std::string(arm ? "--x" : "--extent (first range)") + " needs A < B for " +
                     std::to_string(grid.nx) + " cells along it");
  if (grid.nz > 1 && !(grid.b0 < grid.b1))
    throw UsageError(std::string(arm ? "--z" : "--extent (second range)") + " needs A < B for " +
                     std::to_string(grid.nz) + " cells along it");
  if (const std::string why = gridProblem(grid); !why.empty()) throw UsageError(why);

  MapOptions mapOptions;
  mapOptions.vary = a.vary;
  mapOptions.branch = a.branch;
  mapOptions.cancel = &gInterrupted;
  std::vector<MapCell> cells;
  try {
    cells = mapCells(problem, grid, mapOptions);
  } catch (const std::invalid_argument& error) {
    throw UsageError(std::string("--branch ") + a.branchText + ": " + error.what());
  }
  if (gInterrupted.load()) {
    std::fprintf(stderr, "cancelled before the first solve\n");
    return 1;
  }
  const size_t total = cells.size();
  size_t unreachable = 0;
  for (const auto& c : cells) unreachable += c.reachable ? 0 : 1;
  std::fprintf(stderr, "%zu cells (%zu×%zu), %zu unreachable\n", total, static_cast<size_t>(grid.nx),
               static_cast<size_t>(grid.nz), unreachable);
  // This run's cells: all, or shard K/N's (index mod N = K).
  size_t owned = 0;
  for (size_t i = 0; i < total; ++i) owned += a.shard.owns(static_cast<long long>(i)) ? 1 : 0;
  if (a.shard.active) std::fprintf(stderr, "shard %s: %zu of the %zu cells\n", a.shard.text().c_str(), owned, total);
  // Per-run fields out: a cell's time_s (column 10) empty.
  auto withoutTimes = [&](std::vector<std::string>& f) {
    if (a.noTimes && f.size() > 10) f[10].clear();
  };

  json g = {{"kind", arm ? "planar" : "section"},
            {"nx", grid.nx},
            {"nz", grid.nz},
            {"origin", vectorJson(grid.origin)},
            {"u", vectorJson(grid.u)},
            {"v", vectorJson(grid.v)},
            {"extent", {{grid.a0, grid.a1}, {grid.b0, grid.b1}}},
            {"vary", a.vary == MapVary::Goal ? "goal" : "start"},
            {"branch", a.branchText},
            {"fixed_q", configurationJson(model, fixed)}};
  // What payload-cli merge checks the parts of one map against: everything a cell's number
  // depends on (the project, the grid and its inverse kinematics, the limit's mesh).
  const json study = {{"verb", "map"},           {"project", projectDigest(loaded)},
                      {"grid", g},               {"limit", a.limit},
                      {"intervals", a.intervals}, {"cells", total}};

  // Every known cell's CSV fields (resumed or computed now); empty: not known.
  std::vector<std::vector<std::string>> fields(total);
  MapRunOptions run;
  run.skip.assign(total, 0);
  if (!a.resume.empty()) {
    bool truncated = false;
    std::map<int, std::vector<std::string>> known;
    try {
      const std::string text = readWhole(a.resume);
      // A shard's file (or journal) names its study: resuming it into another (another
      // project or --set, the same grid) would keep numbers of that other study.
      const std::string other = otherStudy(text, study);
      if (!other.empty())
        throw UsageError(a.resume + ": the cells of another study (its \"" + other + "\" differs from this run's)");
      known = readMapCsv(text, cells, a.limit, &truncated);
    } catch (const std::runtime_error& error) {
      throw UsageError(a.resume + ": " + error.what());
    }
    for (auto it = known.begin(); it != known.end();) {  // another shard's cells are not this run's
      if (a.shard.owns(it->first))
        ++it;
      else
        it = known.erase(it);
    }
    for (auto& [index, f] : known) {
      withoutTimes(f);
      fields[static_cast<size_t>(index)] = std::move(f);
      run.skip[static_cast<size_t>(index)] = 1;
    }
    std::fprintf(stderr, "resumed %zu cells from %s%s\n", known.size(), a.resume.c_str(),
                 truncated ? " (its cut-off last line ignored)" : "");
  }

  for (size_t i = 0; i < total; ++i)
    if (!a.shard.owns(static_cast<long long>(i))) run.skip[i] = 1;

  // The journal: the header and every cell as it ends, flushed, so a run stopped any way
  // leaves the cells it finished for --resume.
  const std::string columns = joinCsv(mapCsvColumns(a.limit));
  std::FILE* journal = nullptr;
  const std::string journalPath = a.csv.empty() ? "" : a.csv + ".partial";
  if (!a.csv.empty()) {
    journal = std::fopen(journalPath.c_str(), "w");
    if (!journal) throw std::runtime_error(journalPath + ": cannot be written");
    std::fprintf(journal, "%s\n%s", columns.c_str(), a.shard.active ? shardTrailer(a.shard, study).c_str() : "");
    for (const auto& f : fields)
      if (!f.empty()) std::fprintf(journal, "%s\n", joinCsv(f).c_str());
    std::fflush(journal);
  }

  const int threads =
      a.threads > 0 ? a.threads : static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
  // Per cell the limit's two columns (not the whole LimitResult: its trajectory is not kept).
  struct LimitColumns {
    bool has = false;
    double mpLimit = 0.0;  // kg
    std::string status;
  };
  std::vector<LimitColumns> limits(total);
  std::mutex doneMutex;
  size_t finished = 0, known = 0;
  for (const auto& f : fields) known += f.empty() ? 0 : 1;
  run.threads = threads;
  run.cancel = &gInterrupted;
  if (a.limit) {
    run.afterSearch = [&](const MapCell& cell, const OptimalControlProblem& p, const PayloadSearchResult& r) {
      direct::LimitOptions lo;
      lo.intervals = a.intervals;
      lo.timeCap = loaded.project.solver.search.timeCap;
      lo.cancel = &gInterrupted;
      const auto final = r.final();
      direct::LimitResult limit;
      if (final) {
        const direct::WarmStart warm = direct::warmStartFrom(*final);
        limit = direct::findPayloadLimit(p, lo, &warm);
      } else {
        limit = direct::findPayloadLimit(p, lo);
      }
      // Written by this cell's worker only, read by `done` after it in the same worker.
      limits[static_cast<size_t>(cell.index)] = {limit.intervals > 0, limit.mpLimit, limit.status};
      return limit.status != "cancelled";
    };
  }
  run.done = [&](const MapCell& cell, const MapCellOutcome& o) {
    std::vector<std::string> extra;
    if (a.limit) {
      const LimitColumns& l = limits[static_cast<size_t>(cell.index)];
      extra = {cell.reachable && l.has ? shortestText(l.mpLimit) : "", cell.reachable ? l.status : ""};
    }
    std::vector<std::string> f = mapCsvFields(cell, o, extra);
    withoutTimes(f);
    std::lock_guard<std::mutex> lock(doneMutex);
    if (journal) {
      std::fprintf(journal, "%s\n", joinCsv(f).c_str());
      std::fflush(journal);
    }
    fields[static_cast<size_t>(cell.index)] = std::move(f);
    ++finished;
    if (cell.reachable)
      std::fprintf(stderr, "[%zu/%zu] cell %d (ix %d, iz %d): mp_max %s kg, %s, %.2f s\n", known + finished,
                   owned, cell.index, cell.ix, cell.iz, o.found ? shortestText(o.mpMax).c_str() : "-",
                   o.status.c_str(), o.time_s);
  };
  std::exception_ptr failure;
  try {
    runPayloadMap(problem, cells, a.vary, payloadSearchOptionsFrom(loaded.project.solver), run);
  } catch (...) {
    failure = std::current_exception();
  }
  if (journal) std::fclose(journal);
  if (failure) std::rethrow_exception(failure);
  const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();

  size_t done = 0;
  std::string csv = columns + "\n";
  json cellsJson = json::array();
  for (size_t i = 0; i < total; ++i) {
    if (fields[i].empty()) continue;
    ++done;
    csv += joinCsv(fields[i]) + "\n";
    if (a.json) cellsJson.push_back(cellJson(fields[i], cells[i], model, a.limit));
  }
  const bool complete = done == owned;
  if (!complete)
    std::fprintf(stderr, "cancelled: %zu of %zu cells done%s\n", done, owned,
                 a.csv.empty() ? "" : ("; continue with --resume " + a.csv).c_str());
  const std::string trailer = a.shard.active ? shardTrailer(a.shard, study) : "";
  if (!a.csv.empty()) {
    writeFileAtomically(a.csv, csv + trailer);
    std::remove(journalPath.c_str());
    std::fprintf(stderr, "wrote %s (%zu of %zu cells)\n", a.csv.c_str(), done, owned);
  }
  if (a.json) {
    json j = {{"grid", g}, {"complete", complete}, {"cells", cellsJson}};
    if (!a.noTimes) {
      j["threads"] = threads;
      j["time_s"] = wall;
    }
    if (a.shard.active) {
      j["shard"] = a.shard.json();
      j["study"] = study;
    }
    std::printf("%s\n", j.dump().c_str());
  } else {
    std::printf("%s%s", csv.c_str(), trailer.c_str());
    if (a.noTimes)
      std::printf("# %zu of %zu cells (%zu unreachable)\n", done, owned, unreachable);
    else
      std::printf("# %zu of %zu cells (%zu unreachable) on %d threads in %.3f s\n", done, owned, unreachable,
                  threads, wall);
  }
  return complete ? 0 : 1;
}

}  // namespace

int runMapCommand(const Arguments& args) {
  MapArguments a;
  FlagTable table("map", kUsage, 18);
  declareFlags(table, a);
  return runVerb(table, args, [&] {
    checkArguments(a);
    return body(a);
  });
}

}  // namespace payload::cli
