#include "app/cli/SolveCommands.hpp"

#include "app/cli/CliProject.hpp"
#include "app/cli/FlagTable.hpp"
#include "app/cli/LimitViolationsJson.hpp"
#include "app/cli/VerbRunner.hpp"

#include "core/bvp/BvpSolution.hpp"
#include "core/direct/DirectLimit.hpp"
#include "core/direct/DirectSeed.hpp"
#include "core/direct/SearchEnd.hpp"
#include "core/dynamics/DynamicsWorkspace.hpp"
#include "core/io/AtomicFile.hpp"
#include "core/io/Project.hpp"
#include "core/ocp/OpenLoopTolerance.hpp"
#include "core/io/ProjectOptions.hpp"
#include "core/io/TrajectoryCsv.hpp"
#include "core/model/UrdfLoader.hpp"
#include "core/ocp/MaxPayloadSearch.hpp"
#include "core/ocp/OcpSolver.hpp"
#include "core/sim/OpenLoopReplay.hpp"

#include <nlohmann/json.hpp>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <memory>
#include <stdexcept>
#include <string>

namespace payload::cli {

namespace {

using nlohmann::json;

struct SolveArguments {
  std::string project;
  std::vector<std::string> overrides;
  std::string csv;
  int samples = 201;
  bool json = false;
  bool certify = false;     // maxpayload: run the direct limit and certify the search's end
  bool directSeed = true;   // the direct-seeded start as the last resort of every solve
  bool firstGuess = true;   // maxpayload: strides toward the coarse direct limit, and the jump below it
};

// The flags of solve, and with `maxpayload` those of maxpayload too.
void declareFlags(FlagTable& table, SolveArguments& a, bool maxpayload) {
  table.word(a.project, "project file");
  table.value("--set", "KEY=VALUE",
              "override a project key by its dotted path, VALUE in JSON\n"
              "(e.g. --set weights.W2=0.05 --set task.q0=[30,-90] --set solver.costates=exact)",
              [&a](const std::string& v) { a.overrides.push_back(v); });
  table.text("--csv", "FILE", "write the trajectory (uniform grid of --samples points, default 201)", a.csv);
  table.value("--samples", "N", "the points of --csv's uniform grid (default 201)",
              [&a](const std::string& v) { a.samples = wholeNumber("--samples", v, 2, 1000000); });
  table.flag("--json", "print one JSON object on stdout; progress goes to stderr", a.json);
  table.flag("--no-direct-seed",
             "no direct-seeded start (direct transcription of the same problem) when the\n"
             "indirect method's own starts fail",
             a.directSeed, false);
  if (!maxpayload) return;
  table.flag("--certify", "also run the direct limit (payload-cli limit) and certify how the search ended",
             a.certify);
  table.flag("--no-first-guess",
             "exact costates: the paper's steps from mp_min, without the strides toward the\n"
             "direct limit on the seed's mesh or the jump below it (no effect with\n"
             "--no-direct-seed)",
             a.firstGuess, false);
}

int runSolveVerb(const Arguments& args, const char* verb, int (*body)(const SolveArguments&)) {
  const bool maxpayload = std::string(verb) == "maxpayload";
  const std::string usage =
      std::string("Usage: payload-cli ") + verb +
      " PROJECT [--set KEY=VALUE]... [--csv FILE] [--samples N] [--json]" +
      (maxpayload ? " [--certify] [--no-direct-seed] [--no-first-guess]" : " [--no-direct-seed]") + "\n";
  SolveArguments a;
  FlagTable table(verb, usage, 19);
  declareFlags(table, a, maxpayload);
  return runVerb(table, args, [&] {
    if (a.project.empty())
      throw UsageError(std::string("usage: payload-cli ") + verb + " PROJECT [options] (see --help)");
    return body(a);
  });
}

using Loaded = LoadedProject;

Loaded load(const SolveArguments& a) { return loadProjectForCli(a.project, a.overrides); }

json statsJson(const OcpResult& r) {
  return {{"newton_iterations", r.newtonIterations},
          {"jacobian_evaluations", r.jacobianEvaluations},
          {"mesh_points", r.bvp.nodes()},
          {"max_residual", r.bvp.stats.maxResidual},
          {"terminal_error", r.terminalError},
          {"bvp_solves", r.solves},
          {"start", r.start},
          {"continuation_steps", r.continuationSteps}};
}

std::string methodName(SolverMethod method) { return std::string(toString(method)); }

// The open-loop replay of a solution's torque profile (core/sim): Eq. 26 at the replayed
// X(tf) and the largest deviation from the BVP trajectory (rad or rad/s), null when the
// replay failed.
json replayJson(const sim::ReplayResult& r) {
  auto number = [&](double v) { return r.ok ? json(v) : json(nullptr); };
  return {{"replay_terminal_error", number(r.terminalError)},
          {"replay_max_deviation", number(r.maxDeviation())},
          {"replay",
           {{"ok", r.ok},
            {"message", r.message},
            {"terminal_error", number(r.terminalError)},
            {"terminal_max_abs", number(r.terminalMaxAbs)},
            {"max_deviation_q_rad", number(r.maxDeviationQ)},
            {"max_deviation_qd_rad_s", number(r.maxDeviationQd)},
            {"switches", r.switches},
            {"follows_open_loop", r.followsOpenLoop()},
            {"open_loop_tolerance", kOpenLoopTolerance},
            {"open_loop_amplification", std::isfinite(r.amplification) ? json(r.amplification) : json(nullptr)}}}};
}

// The replay of solve and maxpayload: with the amplification when it departs.
sim::ReplayOptions cliReplayOptions() {
  sim::ReplayOptions options;
  options.amplificationSegments = sim::kAmplificationSegments;
  return options;
}

void printReplay(const sim::ReplayResult& r) {
  if (!r.ok) {
    std::printf("replay: %s\n", r.message.c_str());
    return;
  }
  std::printf(
      "replay terminal error (Eq. 26): %.3g (largest |X(tf) - Xf| %.3g)\n"
      "replay max deviation: %.3g rad, %.3g rad/s (%s)\n",
      r.terminalError, r.terminalMaxAbs, r.maxDeviationQ, r.maxDeviationQd, openLoopVerdict(r.followsOpenLoop()));
  if (std::isfinite(r.amplification))
    std::printf("open-loop amplification: %.3g (a state error at t = 0 grows up to this factor by tf)\n",
                r.amplification);
}

void writeCsv(const SolveArguments& a, const OcpResult& r) {
  if (a.csv.empty()) return;
  writeFileAtomically(a.csv, trajectoryCsv(r, a.samples));
  std::fprintf(stderr, "wrote %s (%d samples)\n", a.csv.c_str(), a.samples);
}

void printJson(const json& j) { std::printf("%s\n", j.dump().c_str()); }

// How the search ended, with its evidence (MaxPayloadSearch.hpp); with --certify the direct
// limit it was compared against.
json searchEndJson(const PayloadSearchResult& r, const direct::LimitResult* limit) {
  auto number = [](double v) { return std::isfinite(v) ? json(v) : json(nullptr); };
  json j = {{"search_end", r.searchEnd.empty() ? json(nullptr) : json(r.searchEnd)},
            {"search_end_evidence", r.searchEndEvidence},
            {"sensitivity", r.sensitivity},
            {"fold_estimate", number(r.foldEstimate)},
            {"failed_above", number(r.failedAbove)},
            {"direct_infeasible_at", number(r.directInfeasibleAt)},
            {"seeded_retries", r.seededRetries},
            {"seeded_accepted", r.seededAccepted},
            {"thorough_pass", r.thoroughPass},
            {"limit_guess", number(r.limitGuess)},
            {"guess_tried", number(r.guessTried)},
            {"guess_accepted", r.guessAccepted}};
  if (limit) {
    j["mp_limit"] = limit->intervals > 0 ? json(limit->mpLimit) : json(nullptr);
    j["limit_status"] = limit->status;
    j["limit_intervals"] = limit->intervals;
    j["limit_time_s"] = limit->time_s;
  }
  return j;
}

int solveBody(const SolveArguments& a) {
  const Loaded l = load(a);
  OcpSolveOptions options = solveOptionsFrom(l.project.solver);
  if (a.directSeed) {
    direct::FixedPayloadOptions fixed;
    fixed.frontier = false;  // one payload: the fixed-payload problem at once
    direct::useDirectSeed(options, fixed);
  }
  int lastStep = -1;
  std::string lastStage;
  options.progress = [&](const OcpProgress& p) {
    if (p.stage != lastStage || p.continuationStep != lastStep) {
      std::fprintf(stderr, "%s%s", lastStage.empty() ? "" : "\n", p.stage.c_str());
      if (p.stage == "continuation")
        std::fprintf(stderr, " step %d (θ = %.3f)", p.continuationStep, p.parameter);
      std::fprintf(stderr, ":");
      lastStage = p.stage;
      lastStep = p.continuationStep;
    }
    std::fprintf(stderr, " %d", p.nodes);
  };
  const OcpResult r = solveOcp(l.problem, options);
  std::fprintf(stderr, "%s%s: %s\n", lastStage.empty() ? "" : "\n", bvp::statusName(r.bvp.status),
               r.bvp.message.c_str());
  const bool ok = r.converged() && r.terminalError <= l.project.solver.search.epsilon;
  if (r.converged()) writeCsv(a, r);
  const sim::ReplayResult replay = r.converged() ? sim::replayOpenLoop(r, cliReplayOptions()) : sim::ReplayResult{};
  if (a.json) {
    json j = {{"status", ok ? "converged" : bvp::statusName(r.bvp.status)},
              {"message", r.bvp.message},
              {"mp", l.problem.mp},
              {"costates", std::string(toString(l.project.solver.costates))},
              {"time_s", r.time_s}};
    j.update(statsJson(r));
    j["method"] = methodName(l.project.solver.solve.method);
    j["dynamics_kernel"] = dynamicsKernelName(*l.problem.model);
    if (r.converged()) {
      const Eigen::VectorXd fraction = saturationFractions(r);
      j["saturation_fraction"] = std::vector<double>(fraction.data(), fraction.data() + fraction.size());
      j.update(replayJson(replay));
      addLimitViolations(j, limitViolations(r), l.problem.constraints);
    }
    printJson(j);
  } else {
    std::printf(
        "status: %s\nmp: %g kg\nNewton iterations: %d\nmesh points: %d\nterminal error (Eq. 26): %.3g\ntime: "
        "%.4f s\n",
        ok ? "converged" : bvp::statusName(r.bvp.status), l.problem.mp, r.newtonIterations, r.bvp.nodes(),
        r.terminalError, r.time_s);
    if (r.converged()) printReplay(replay);
    if (r.converged()) printLimitViolations(limitViolations(r));
  }
  return ok ? 0 : 1;
}

int maxPayloadBody(const SolveArguments& a) {
  const Loaded l = load(a);
  const SolverSettings& s = l.project.solver;
  PayloadSearchOptions options = payloadSearchOptionsFrom(s);
  if (a.directSeed && a.firstGuess)
    direct::useDirectSeed(options);
  else if (a.directSeed) {  // the same seeds without the guess (the frontier settled as with it)
    direct::FixedPayloadOptions fixed;
    fixed.frontierSettle_kg = direct::kFrontierSettle * options.accuracy;  // kg
    direct::useDirectSeed(options.solve, fixed);
  }
  options.onTried = [](const OcpResult& r, bool accepted) {
    if (r.start == "direct" && r.bvp.nodes() == 0) {
      std::fprintf(stderr, "mp = %.5g kg: no direct-seeded start (%s: %s)\n", r.problem.mp, r.directSeed.c_str(),
                   r.directSeedMessage.c_str());
      return;
    }
    std::fprintf(stderr, "mp = %.5g kg: %s (%s start, %d nodes, %d Newton, %.1f ms)\n", r.problem.mp,
                 accepted ? "accepted" : bvp::statusDescription(r.bvp.status), r.start.c_str(), r.bvp.nodes(),
                 r.newtonIterations, 1e3 * r.time_s);
    if (!r.directSeedMessage.empty())
      std::fprintf(stderr, "  direct-seeded start (%s): %s\n", r.directSeed.c_str(), r.directSeedMessage.c_str());
  };
  PayloadSearchResult result = findMaxPayload(l.problem, options);
  std::fprintf(stderr, "%s\n", result.message.c_str());
  direct::LimitResult limit;
  if (a.certify && result.found) {
    // The direct limit (as payload-cli limit) from 40 intervals, doubled until it moves by
    // less than 0.1 % of mp_max (a fifth of the certificate's 0.5 %), at most 160 intervals
    // and 120 s (the finest mesh solved counts).
    direct::LimitOptions lo;
    lo.intervals = 40;
    lo.maxIntervals = 160;
    lo.refineTol = std::max(1e-3, 1e-3 * result.mpMax);
    lo.timeCap = std::min(120.0, s.search.timeCap);
    const direct::WarmStart warm = direct::warmStartFrom(*result.final());
    limit = direct::findPayloadLimit(l.problem, lo, &warm);
    direct::certifySearchEnd(result, limit, s.search.accuracy);
  }
  if (!result.searchEnd.empty())
    std::fprintf(stderr, "search end: %s: %s\n", result.searchEnd.c_str(), result.searchEndEvidence.c_str());
  const auto final = result.final();
  if (final) writeCsv(a, *final);
  const sim::ReplayResult replay = final ? sim::replayOpenLoop(*final, cliReplayOptions()) : sim::ReplayResult{};
  if (a.json) {
    json j = {{"status", result.status},
              {"message", result.message},
              {"mp_max", result.found ? json(result.mpMax) : json(nullptr)},
              {"accepted", result.accepted},
              {"costates", std::string(toString(s.costates))},
              {"solves", result.solves},
              {"failed_solves", result.failedSolves},
              {"newton_iterations", result.newtonIterations},
              {"time_s", result.time_s}};
    j["method"] = methodName(s.solve.method);
    j["dynamics_kernel"] = dynamicsKernelName(*l.problem.model);
    j.update(searchEndJson(result, a.certify && result.found ? &limit : nullptr));
    if (final) {
      j.update(replayJson(replay));
      j["mesh_points"] = final->bvp.nodes();
      j["terminal_error"] = final->terminalError;
      j["saturation_fraction"] =
          std::vector<double>(result.saturationFraction.data(),
                              result.saturationFraction.data() + result.saturationFraction.size());
      addLimitViolations(j, limitViolations(*final), l.problem.constraints);
    }
    printJson(j);
  } else {
    std::printf("status: %s\n", result.status.c_str());
    if (result.found) std::printf("mp_max: %.5g kg\n", result.mpMax);
    std::printf("solves: %d (%d failed)\ntime: %.3f s\n", result.solves, result.failedSolves, result.time_s);
    if (!result.searchEnd.empty()) std::printf("search end: %s\n", result.searchEnd.c_str());
    if (a.certify && result.found && limit.intervals > 0) std::printf("mp_limit: %.5g kg\n", limit.mpLimit);
    for (int i = 0; i < result.saturationFraction.size(); ++i) {
      std::printf("motor %d on a limit: %.1f %% of the motion\n", i + 1,
                  100.0 * result.saturationFraction(i));
    }
    if (final) printReplay(replay);
    if (final) printLimitViolations(limitViolations(*final));
  }
  return result.found && result.status == "found" ? 0 : 1;
}

}  // namespace

int runSolveCommand(const Arguments& args) { return runSolveVerb(args, "solve", solveBody); }
int runMaxPayloadCommand(const Arguments& args) { return runSolveVerb(args, "maxpayload", maxPayloadBody); }

}  // namespace payload::cli
