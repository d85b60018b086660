#include "app/cli/LimitCommand.hpp"

#include "app/cli/CliProject.hpp"
#include "app/cli/FlagTable.hpp"
#include "app/cli/LimitViolationsJson.hpp"
#include "app/cli/VerbRunner.hpp"

#include "core/direct/DirectLimit.hpp"
#include "core/direct/LimitReplay.hpp"
#include "core/direct/LimitTrajectory.hpp"
#include "core/direct/ParameterSweep.hpp"
#include "core/io/AtomicFile.hpp"
#include "core/io/ProjectOptions.hpp"
#include "core/io/TrajectoryCsv.hpp"
#include "core/model/UrdfLoader.hpp"
#include "core/ocp/MaxPayloadSearch.hpp"
#include "core/ocp/OcpResult.hpp"
#include "core/ocp/OpenLoopTolerance.hpp"

#include <nlohmann/json.hpp>

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <memory>
#include <sstream>
#include <stdexcept>

namespace payload::cli {

namespace {

using nlohmann::json;

struct LimitArguments {
  std::string project;
  std::vector<std::string> overrides;
  std::string trajectoryCsv;  // the trajectory CSV of `solve --csv`, uniform grid
  std::string pointsCsv;      // --csv: t, q, qd, U at the collocation points
  int samples = 201;
  int intervals = 20;
  bool warm = true;
  bool json = false;
  bool ipoptTiming = false;
  bool warmMultipliers = true;
  int replayRefinements = 2;
  double regularisation = 0.1;  // of the tolerance (LimitOptions::torqueRegularisation)
};

constexpr const char* kUsage =
    "Usage: payload-cli limit PROJECT [--set KEY=VALUE]... [--intervals N] [--no-warm] [--csv FILE]\n"
    "                         [--trajectory-csv FILE] [--samples N] [--replay-refinements N]\n"
    "                         [--regularisation F] [--no-warm-multipliers] [--ipopt-timing] [--json]\n"
    "  the arm's true maximum payload for the task by direct transcription (Hermite-Simpson, IPOPT),\n"
    "  from N uniform intervals (default 20), the intervals whose error estimate exceeds their share\n"
    "  halved, until mp_limit moves by less than tol = max(e/2, 0.1 % of mp_limit) between meshes\n"
    "  and the error estimate is below tol, e = solver.payloadAccuracy (docs/solvers.md)\n";

void declareFlags(FlagTable& table, LimitArguments& a) {
  table.word(a.project, "project file");
  table.value("--set", "KEY=VALUE", "override a project key (as for solve)",
              [&a](const std::string& v) { a.overrides.push_back(v); });
  table.value("--intervals", "N", "the first mesh's uniform intervals (default 20)",
              [&a](const std::string& v) { a.intervals = wholeNumber("--intervals", v, 2, 5000); });
  table.flag("--no-warm", "start from an inverse-dynamics guess, not the indirect solution", a.warm, false);
  table.text("--csv", "FILE", "t, q, qd, U at the collocation points of the finest mesh", a.pointsCsv);
  table.text("--trajectory-csv", "FILE",
             "the trajectory at mp_limit in the CSV format of solve --csv (t, q,\n"
             "qd, u, Uplus, Uminus, lambda, x y z) on N uniform samples (--samples, default 201)\n"
             "and, of every mesh interval, its node, quarter points and midpoint",
             a.trajectoryCsv);
  table.value("--samples", "N", "the uniform samples of --trajectory-csv (default 201)",
              [&a](const std::string& v) { a.samples = wholeNumber("--samples", v, 2, 1000000); });
  table.value(
      "--replay-refinements", "N",
      "at most N meshes refined where the open-loop replay of the torques\n"
      "departs by more than 0.01 rad or rad/s (default 2; 0: none)",
      [&a](const std::string& v) { a.replayRefinements = wholeNumber("--replay-refinements", v, 0, 10); });
  table.value("--regularisation", "F",
              "the effort term subtracted from mp, as a fraction of tol (default 0.1; 0: none)",
              [&a](const std::string& v) {
                char* end = nullptr;
                a.regularisation = std::strtod(v.c_str(), &end);
                if (end == v.c_str() || *end != '\0' || !(a.regularisation >= 0.0) || a.regularisation > 1.0)
                  throw UsageError("--regularisation needs a number from 0 to 1 (got '" + v + "')");
              });
  table.flag("--no-warm-multipliers", "finer meshes start from the primal solution only, not its multipliers",
             a.warmMultipliers, false);
  table.flag("--ipopt-timing", "IPOPT's timing statistics of every mesh on stdout", a.ipoptTiming);
  table.flag("--json", "one JSON object on stdout", a.json);
}

// Per joint, by name: the largest of |q_i − q̃_i| (rad) and |q̇_i − q̇̃_i| (rad/s) of a replay.
json jointDeviationJson(const RobotModel& model, const direct::LimitReplayResult& replay) {
  if (!replay.ok) return nullptr;  // no replay to tf
  json j = json::object();
  for (long i = 0; i < replay.jointDeviation.size() && i < static_cast<long>(model.dof()); ++i)
    j[model.joints[static_cast<size_t>(i)].name] =
        std::isfinite(replay.jointDeviation(i)) ? json(replay.jointDeviation(i)) : json(nullptr);
  return j;
}

std::string limitCsv(const direct::LimitResult& r) {
  std::ostringstream s;
  s.precision(10);
  const int n = static_cast<int>(r.q.rows());
  s << "t [s]";
  for (int i = 1; i <= n; ++i) s << ",q" << i << " [rad]";
  for (int i = 1; i <= n; ++i) s << ",qd" << i << " [rad/s]";
  for (int i = 1; i <= n; ++i) s << ",u" << i << " [N*m]";
  s << "\n";
  for (int j = 0; j < r.t.size(); ++j) {
    s << r.t(j);
    for (int i = 0; i < n; ++i) s << "," << r.q(i, j);
    for (int i = 0; i < n; ++i) s << "," << r.qd(i, j);
    for (int i = 0; i < n; ++i) s << "," << r.U(i, j);
    s << "\n";
  }
  return s.str();
}

int body(const LimitArguments& a) {
  const LoadedProject l = loadProjectForCli(a.project, a.overrides);
  direct::LimitOptions options;
  options.intervals = a.intervals;
  options.refineTol = 0.5 * l.project.solver.search.accuracy;  // kg: half of e
  options.timeCap = l.project.solver.search.timeCap;
  options.replayRefinements = a.replayRefinements;
  options.torqueRegularisation = a.regularisation;
  options.timingStatistics = a.ipoptTiming;
  options.warmMultipliers = a.warmMultipliers;
  int lastMesh = 0;
  options.progress = [&](const direct::LimitProgress& p) {
    if (p.intervals != lastMesh) {
      std::fprintf(stderr, "%s%d intervals:", lastMesh ? "\n" : "", p.intervals);
      lastMesh = p.intervals;
    }
    if (p.iteration % 50 == 0) std::fprintf(stderr, " %.4g", p.mp);
  };
  direct::WarmStart warm;
  bool haveWarm = false;
  double mpMax = 0.0;
  if (a.warm) {
    const PayloadSearchResult search = findMaxPayload(l.problem, payloadSearchOptionsFrom(l.project.solver));
    if (search.final()) {
      warm = direct::warmStartFrom(*search.final());
      haveWarm = true;
      mpMax = search.mpMax;
      std::fprintf(stderr, "warm start: indirect mp_max %.5g kg (%s)\n", search.mpMax, search.status.c_str());
    }
  }
  const direct::LimitResult r = direct::findPayloadLimit(l.problem, options, haveWarm ? &warm : nullptr);
  std::fprintf(stderr, "%s%s\n", lastMesh ? "\n" : "", r.message.c_str());
  if (!a.pointsCsv.empty() && r.intervals > 0) {
    writeFileAtomically(a.pointsCsv, limitCsv(r));
    std::fprintf(stderr, "wrote %s (%d points)\n", a.pointsCsv.c_str(), r.meshPoints);
  }
  if (!a.trajectoryCsv.empty() && r.intervals > 0) {
    const Trajectory tr = direct::sampleLimitTrajectory(l.problem, r, direct::limitSampleTimes(r, a.samples));
    writeFileAtomically(a.trajectoryCsv, trajectoryCsv(tr, l.problem.model.get()));
    std::fprintf(stderr, "wrote %s (%d samples)\n", a.trajectoryCsv.c_str(), static_cast<int>(tr.t.size()));
  }
  // The motion's torques open loop through the dynamics (core/direct/LimitReplay).
  direct::LimitReplayOptions replayOptions;
  replayOptions.amplification = true;
  const direct::LimitReplayResult replay =
      r.intervals > 0 ? direct::replayLimit(l.problem, r, replayOptions) : direct::LimitReplayResult{};
  if (a.json) {
    json meshes = json::array();
    for (const auto& m : r.meshes)
      meshes.push_back(
          {{"intervals", m.intervals},
           {"mp", m.mp},
           {"iterations", m.iterations},
           {"time_s", m.time_s},
           {"largest_defect", m.largestDefect},
           {"status", m.status},
           {"error_estimate_kg", std::isfinite(m.errorEstimate) ? json(m.errorEstimate) : json(nullptr)},
           {"regularisation_kg", m.regularisation},
           {"smallest_interval_s", m.smallestInterval},
           {"largest_interval_s", m.largestInterval},
           {"replay_deviation", std::isfinite(m.replayDeviation) ? json(m.replayDeviation) : json(nullptr)},
           {"refined_on", m.refinedOn},
           {"restarted_from_warm", m.restartedFromWarm}});
    json j = {{"status", r.status},
              {"message", r.message},
              {"mp_limit", r.intervals > 0 ? json(r.mpLimit) : json(nullptr)},
              {"intervals", r.intervals},
              {"mesh_points", r.meshPoints},
              {"iterations", r.iterations},
              {"time_s", r.time_s},
              {"transcription", "hermite-simpson"},
              {"hessian", options.exactHessian ? "exact (mp row by central difference)" : "limited-memory"},
              {"warm_start", haveWarm ? "indirect" : "inverse-dynamics"},
              {"meshes", meshes}};
    if (haveWarm) j["indirect_mp_max"] = mpMax;
    j["error_estimate_kg"] = std::isfinite(r.errorEstimate) ? json(r.errorEstimate) : json(nullptr);
    j["replay_refinements"] = r.replayRefinements;
    auto finite = [](double v) { return std::isfinite(v) ? json(v) : json(nullptr); };
    j["replay"] = {
        {"ok", replay.ok},
        {"message", replay.message},
        {"max_deviation_q_rad", finite(replay.maxDeviationQ)},
        {"max_deviation_qd_rad_s", finite(replay.maxDeviationQd)},
        {"terminal_max_abs", finite(replay.terminalMaxAbs)},
        {"points", replay.checkedPoints},
        {"steps", replay.steps},
        {"torque", "piecewise quadratic through U_k, U_k+1/2, U_k+1 (Hermite-Simpson), not clipped"},
        {"follows_open_loop", replay.followsOpenLoop()},
        {"open_loop_tolerance", kOpenLoopTolerance},
        {"departure_time_s", finite(replay.departureTime)},
        {"open_loop_amplification", finite(replay.amplification)},
        {"joint_deviation", jointDeviationJson(*l.problem.model, replay)}};
    // At the collocation points, where the transcription enforces its bounds.
    if (r.intervals > 0)
      addLimitViolations(j, limitViolations(*l.problem.model, r.q, r.qd, r.U), l.problem.constraints);
    std::printf("%s\n", j.dump().c_str());
  } else {
    std::printf("status: %s\n", r.status.c_str());
    if (r.intervals > 0) std::printf("mp_limit: %.5g kg\n", r.mpLimit);
    std::printf("mesh: %d intervals (%d points)\niterations: %d\ntime: %.3f s\n", r.intervals, r.meshPoints,
                r.iterations, r.time_s);
    for (const auto& m : r.meshes)
      std::printf("  N = %4d: mp = %.6f kg, %d iterations, %.2f s, %s, error estimate %.3g kg%s%s\n",
                  m.intervals, m.mp, m.iterations, m.time_s, m.status.c_str(), m.errorEstimate,
                  m.refinedOn.empty() ? "" : ", refined on ", m.refinedOn.c_str());
    if (r.intervals > 0) {
      if (replay.ok)
        std::printf("open-loop replay: max deviation %.3g rad, %.3g rad/s; at tf %.3g (%s)\n",
                    replay.maxDeviationQ, replay.maxDeviationQd, replay.terminalMaxAbs,
                    openLoopVerdict(replay.followsOpenLoop()));
      else
        std::printf("open-loop replay: %s\n", replay.message.c_str());
      if (std::isfinite(replay.amplification))
        std::printf("open-loop amplification: %.3g (a state error at t = 0 grows up to this factor by tf)\n",
                    replay.amplification);
    }
    if (r.intervals > 0) printLimitViolations(limitViolations(*l.problem.model, r.q, r.qd, r.U));
  }
  return r.ok ? 0 : 1;
}

}  // namespace

int runLimitCommand(const Arguments& args) {
  LimitArguments a;
  FlagTable table("limit", kUsage, 19);
  declareFlags(table, a);
  return runVerb(table, args, [&] {
    if (a.project.empty()) throw UsageError("usage: payload-cli limit PROJECT [options] (see --help)");
    return body(a);
  });
}

}  // namespace payload::cli
