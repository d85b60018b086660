#include "core/ocp/MaxPayloadSearch.hpp"

#include "core/ocp/LightJoints.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>

namespace payload {

namespace {

double elapsed(std::chrono::steady_clock::time_point start) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

// The warm start for payload mpNext: the last accepted solution, moved along the secant
// through the last two (interpolated onto the last one's mesh), y(mpNext) ≈ y_k +
// (y_k − y_{k−1})·(mpNext − mp_k)/(mp_k − mp_{k−1}). The costates are compared in the
// same scale (both runs share R, hence ρ).
OcpResult predict(const std::vector<std::shared_ptr<const OcpResult>>& runs, double mpNext) {
  const OcpResult& last = *runs.back();
  OcpResult guess = last;
  if (runs.size() < 2) return guess;
  const OcpResult& before = *runs[runs.size() - 2];
  const double span = last.problem.mp - before.problem.mp;
  if (!(span > 0.0) || before.costateScale != last.costateScale) return guess;
  const double ratio = (mpNext - last.problem.mp) / span;
  for (int k = 0; k < last.bvp.nodes(); ++k) {
    guess.bvp.y.col(k) += ratio * (last.bvp.y.col(k) - before.bvp.sample(last.bvp.t(k)));
  }
  return guess;
}

// The search's end from the branch's own evidence: "fold" or "unresolved" (MaxPayloadSearch.hpp).
void classifyEnd(PayloadSearchResult& out, double accuracy) {
  const std::vector<double>& s = out.sensitivity;
  const auto& runs = out.runs;
  char text[400];
  out.searchEnd = "unresolved";
  double smallest = INFINITY;
  for (double v : s)
    if (std::isfinite(v) && v > 0.0) smallest = std::min(smallest, v);
  const size_t k = s.size();
  if (k >= 2 && std::isfinite(s[k - 1]) && std::isfinite(s[k - 2]) && s[k - 1] > s[k - 2] && s[k - 2] > 0.0) {
    // σ at the secants' midpoints m; σ² (mp* − m) constant ⇒ mp* = (σb² mb − σa² ma)/(σb² − σa²).
    const double mb = 0.5 * (runs[k]->problem.mp + runs[k - 1]->problem.mp);
    const double ma = 0.5 * (runs[k - 1]->problem.mp + runs[k - 2]->problem.mp);
    const double a2 = s[k - 2] * s[k - 2], b2 = s[k - 1] * s[k - 1];
    out.foldEstimate = (b2 * mb - a2 * ma) / (b2 - a2);
  }
  const double growth = std::isfinite(smallest) && k > 0 ? s[k - 1] / smallest : NAN;
  const double bracket = std::isfinite(out.failedAbove) ? out.failedAbove : out.mpMax + accuracy;
  const bool grew = std::isfinite(growth) && growth >= kFoldGrowth;
  // The fold predicted at or below the failed payload (below mp_max too: σ grew faster than
  // the turning-point law, the end is at least as close).
  const bool inBracket = std::isfinite(out.foldEstimate) && out.foldEstimate <= bracket + accuracy;
  if (grew && inBracket) {
    out.searchEnd = "fold";
    std::snprintf(text, sizeof text,
                  "the branch of extremals ends: the sensitivity to mp grew %.3g-fold to %.3g /kg at mp_max, "
                  "and its growth puts the end of the branch at %.4g kg, not beyond the failed %.4g kg "
                  "(mp_max = %.4g kg)",
                  growth, s[k - 1], out.foldEstimate, bracket, out.mpMax);
    out.searchEndEvidence = text;
  } else {
    std::string why;
    if (k == 0) {
      why = "no second payload was accepted, so no sensitivity to mp was formed";
    } else {
      char part[300];
      std::snprintf(part, sizeof part, "the sensitivity to mp grew %.3g-fold (a fold needs %.3g)", growth,
                    kFoldGrowth);
      why = part;
      if (std::isfinite(out.foldEstimate)) {
        std::snprintf(part, sizeof part,
                      " and points to an end of the branch at %.4g kg, %s the failed %.4g kg",
                      out.foldEstimate, inBracket ? "not beyond" : "beyond", bracket);
        why += part;
      } else if (k >= 2) {
        why += ", but not over the last step, so it predicts no end of the branch";
      }
    }
    std::snprintf(text, sizeof text,
                  "mp_max = %.4g kg is a lower bound: neither a fold nor the direct limit was shown (",
                  out.mpMax);
    out.searchEndEvidence = text + why + ")";
  }
  if (std::isfinite(out.directInfeasibleAt)) {
    std::snprintf(text, sizeof text,
                  "; the direct-seeded start found no feasible motion at %.4g kg (direct transcription)",
                  out.directInfeasibleAt);
    out.searchEndEvidence += text;
  }
}

}  // namespace

double payloadSensitivity(const OcpResult& before, const OcpResult& after) {
  const double span = after.problem.mp - before.problem.mp;  // kg
  if (!(span != 0.0) || after.bvp.nodes() < 2 || before.bvp.nodes() < 2 || before.dof() != after.dof())
    return NAN;
  const Eigen::MatrixXd& y = after.bvp.y;
  const int n = after.dof();
  // Each component by its largest magnitude, but at least 1e-3 of the largest in its block
  // (q, q̇, ν1, ν2): a joint that stays at rest must not turn round-off into sensitivity.
  Eigen::VectorXd scale = y.cwiseAbs().rowwise().maxCoeff();
  for (int b = 0; b < 4; ++b) {
    const double floor = 1e-3 * scale.segment(b * n, n).maxCoeff();
    for (int i = 0; i < n; ++i) scale(b * n + i) = std::max(scale(b * n + i), floor);
  }
  const double ratio = before.costateScale / after.costateScale;  // ν in the same scale
  double worst = 0.0;
  for (int k = 0; k < after.bvp.nodes(); ++k) {
    Eigen::VectorXd b = before.bvp.sample(after.bvp.t(k));
    b.tail(2 * n) *= ratio;
    for (int r = 0; r < y.rows(); ++r) {
      if (!(scale(r) > 0.0)) continue;
      worst = std::max(worst, std::abs(y(r, k) - b(r)) / scale(r));
    }
  }
  return worst / std::abs(span);
}

PayloadSearchResult findMaxPayload(const OptimalControlProblem& problem,
                                   const PayloadSearchOptions& options) {
  const auto start = std::chrono::steady_clock::now();
  PayloadSearchResult out;
  const std::atomic<bool>* cancel = options.solve.cancel;
  auto stopped = [&] { return cancel && cancel->load(); };

  auto acceptable = [&](const OcpResult& r) { return r.converged() && r.terminalError <= options.epsilon; };
  bool failFast = options.failFast;  // off in the thorough pass (below)
  auto attempt = [&](double mp, const OcpResult* warm) {
    OptimalControlProblem p = problem;
    p.mp = mp;
    OcpSolveOptions solve = options.solve;
    solve.timeCap = std::min(solve.timeCap, std::max(1e-3, options.timeCap - elapsed(start)));
    // Near the limit a failed warm start means the step was too long: halve it rather than
    // spend the time on a cold start and a continuation; with failFast, not on a second,
    // finer mesh either (there failed attempts refine to hundreds of nodes, most of the
    // search's time; the price: an occasional feasible payload refused, docs/performance.md).
    // A fail-fast attempt also keeps merging quiet intervals on every mesh, as the paper's
    // search always did: a solve that needs the split-only meshes to converge is left to the
    // seeded retry and to the thorough pass, so the fail-fast walk's payloads stay as they were.
    if (warm) {
      solve.coldAfterWarm = false;
      if (failFast) {
        solve.maxFailedMeshes = 1;
        solve.mergeEveryMesh = true;
      }
    }
    OcpResult r = solveOcp(p, solve, warm);
    ++out.solves;
    out.newtonIterations += r.newtonIterations;
    if (r.directSeed == "infeasible" && !(r.problem.mp >= out.directInfeasibleAt))
      out.directInfeasibleAt = r.problem.mp;
    if (options.onTried) options.onTried(r, acceptable(r));
    return r;
  };
  // The direct-seeded attempt at mp, its direct solve warm from `near` (a solution at a nearby
  // payload, or null); the full solve options (a second mesh allowed). `retry`: of a failed
  // warm attempt (counted as such).
  auto seededAttempt = [&](double mp, const OcpResult* near, bool retry) {
    OptimalControlProblem p = problem;
    p.mp = mp;
    OcpSolveOptions solve = options.solve;
    solve.timeCap = std::min(solve.timeCap, std::max(1e-3, options.timeCap - elapsed(start)));
    OcpResult r = solveSeeded(p, solve, near);
    if (r.bvp.nodes() > 0) ++out.solves;  // a BVP solve happened
    if (retry) ++out.seededRetries;
    out.newtonIterations += r.newtonIterations;
    if (r.directSeed == "infeasible" && !(mp >= out.directInfeasibleAt)) out.directInfeasibleAt = mp;
    if (retry && acceptable(r)) ++out.seededAccepted;
    if (options.onTried) options.onTried(r, acceptable(r));
    return r;
  };

  // The first payload: cold (with the loosened-limits continuation when needed).
  double mp = options.mpMin;
  OcpResult first = attempt(mp, nullptr);
  if (!acceptable(first)) {
    // Why the first payload failed decides the status: a stop (cancel, time cap) or a
    // non-finite problem is not a statement about feasibility.
    out.failedSolves = 1;
    const bvp::BvpStatus why = first.bvp.status;
    if (stopped() || why == bvp::BvpStatus::Cancelled) {
      out.status = "cancelled";
      out.message = "cancelled";
    } else if (why == bvp::BvpStatus::TimeCap || elapsed(start) >= options.timeCap) {
      out.status = "time_cap";
      out.message = "time_cap: stopped before the first payload (mp_min = " + std::to_string(mp) +
                    " kg) solved (" + first.bvp.message + ")";
    } else if (why == bvp::BvpStatus::NonFinite) {
      out.status = "non_finite";
      out.message = "non_finite: " + first.bvp.message;
    } else if (first.directSeed == "infeasible") {
      out.status = "infeasible";
      out.message = "no feasible payload: the direct transcription finds no feasible motion at mp_min = " +
                    std::to_string(mp) + " kg (" + first.directSeedMessage + ")";
    } else {
      // The indirect method found no solution; that is not a statement about the arm.
      out.status = "solver_failed";
      out.message = "solver_failed: the indirect method found no solution at mp_min = " + std::to_string(mp) +
                    " kg (" + first.bvp.message + "); ";
      if (first.directSeed == "seeded")
        out.message += "the direct transcription found a feasible motion there (" + first.directSeedMessage +
                       "), so this is a failure of the solver, not infeasibility";
      else if (first.directSeed == "failed")
        out.message += "the direct transcription stopped without a result either (" +
                       first.directSeedMessage + "): feasibility is not known";
      else
        out.message += "no direct method was run: feasibility is not known";
      if (const std::string light = lightJointNote(problem); !light.empty()) out.message += "; " + light;
    }
    out.time_s = elapsed(start);
    return out;
  }
  auto keep = [&](OcpResult&& r) {
    auto shared = std::make_shared<const OcpResult>(std::move(r));
    // A refused stride, or the walk's end before a jump, passed since: not a failure above.
    if (out.failedAbove <= shared->problem.mp) out.failedAbove = NAN;
    out.accepted.push_back(shared->problem.mp);
    out.runs.push_back(shared);
    if (options.onAccepted) options.onAccepted(shared);
  };
  keep(std::move(first));

  double step = options.step;
  out.status = "found";
  // The direct limit's guess (exact costates; MaxPayloadSearch.hpp).
  const bool guided = options.limitGuess && options.solve.seed && problem.costates == CostateFormulation::Exact;
  if (guided) out.limitGuess = options.limitGuess(problem, *out.runs.back(), cancel);
  // Strides halfway to the guess while they are longer than the paper's step (the approach);
  // the first refused stride ends the approach without halving anything.
  bool approach = guided && std::isfinite(out.limitGuess);
  // Payloads (kg) whose seeded retry failed, with what the seed said.
  struct SeededFailure {
    double mp;
    std::string directSeed, message;
  };
  std::vector<SeededFailure> seededFailures;
  // The payload loop of the paper's Fig. 1: step up from mp while the attempts succeed,
  // halve the step on a failure, stop when it falls below e.
  auto walk = [&] {
    while (step >= options.accuracy) {
      if (stopped()) {
        out.status = "cancelled";
        break;
      }
      if (elapsed(start) >= options.timeCap) {
        out.status = "time_cap";
        break;
      }
      if (out.solves >= options.maxSolves) {
        out.status = "iteration_cap";
        break;
      }
      const double stride = approach ? 0.5 * (out.limitGuess - mp) : 0.0;
      if (approach && !(stride > step)) approach = false;
      const double next = approach ? stride : step;
      const OcpResult predicted = predict(out.runs, mp + next);
      OcpResult r = attempt(mp + next, &predicted);
      // A failed attempt counts only after the direct-seeded attempt at the same payload also
      // failed: on an arm whose payload problem has several local maxima (one per homotopy class
      // of motions) the seed can carry the search onto a branch that goes further.
      // The seeded attempt is made once per payload: a second failed warm attempt there (after
      // the search stepped back and came up again) stands on the first seeded attempt's
      // failure. Only the neighbour the fixed-payload problem would start from differs; on the
      // paper's case both seeds at 5.5625 kg fail alike (272 nodes, 7 Newton steps).
      const auto triedBefore = std::find_if(seededFailures.begin(), seededFailures.end(),
                                            [&](const SeededFailure& f) { return f.mp == mp + next; });
      if (!acceptable(r) && triedBefore != seededFailures.end()) {
        r.directSeed = triedBefore->directSeed;
        r.directSeedMessage = triedBefore->message + " (the seeded attempt at this payload, made before)";
      } else if (!acceptable(r) && options.solve.seed && r.bvp.status != bvp::BvpStatus::Cancelled && !stopped() &&
                 elapsed(start) < options.timeCap && out.solves < options.maxSolves) {
        OcpResult seeded = seededAttempt(mp + next, out.runs.back().get(), true);
        if (seeded.bvp.nodes() > 0 || seeded.bvp.status == bvp::BvpStatus::Cancelled) {
          r = std::move(seeded);
        } else {  // no seed: the warm attempt's failure stands, with the seed's outcome
          r.directSeed = seeded.directSeed;
          r.directSeedMessage = seeded.directSeedMessage;
        }
        const bool stop = r.bvp.status == bvp::BvpStatus::Cancelled || r.bvp.status == bvp::BvpStatus::TimeCap ||
                          stopped();
        if (!acceptable(r) && !stop) seededFailures.push_back({mp + next, r.directSeed, r.directSeedMessage});
      }
      if (acceptable(r)) {
        mp += next;
        out.sensitivity.push_back(payloadSensitivity(*out.runs.back(), r));
        keep(std::move(r));
      } else {
        if (r.bvp.status == bvp::BvpStatus::Cancelled || stopped()) {
          out.status = "cancelled";
          break;
        }
        ++out.failedSolves;
        out.failedAbove = mp + next;
        if (approach) {
          approach = false;  // a stride refused: on with the paper's steps
        } else {
          step *= 0.5;  // the "jump interval" loop k
        }
      }
    }
  };
  // Ended short of the guess (by more than max(e, 1 %)): the branch followed from mp_min ends
  // there, or its extremals stop converging. One jump to just below the guess, seeded without
  // a neighbour (the fixed-payload NLP from the inverse-dynamics path, and from the limit's
  // motion when that is another class than the neighbour's; not from the last solution: that
  // far below, its motion leads the direct solve to a start collocation does not converge
  // from, on a six-joint arm at 90 % of its limit); accepted, the walk goes on from there.
  auto jump = [&] {
    for (double margin : kGuessMargins) {
      const double target = out.limitGuess - std::max(options.step, margin * out.limitGuess);
      if (!(target > mp + options.accuracy) || stopped() || elapsed(start) >= options.timeCap ||
          out.solves >= options.maxSolves)
        return false;
      out.guessTried = target;
      OcpResult r = seededAttempt(target, nullptr, false);
      if (acceptable(r)) {
        out.guessAccepted = true;
        mp = target;
        out.sensitivity.push_back(NAN);  // not a step along the branch: no σ
        keep(std::move(r));
        return true;
      }
      if (r.bvp.status == bvp::BvpStatus::Cancelled || stopped()) {
        out.status = "cancelled";
        return false;
      }
      ++out.failedSolves;
    }
    return false;
  };
  walk();
  if (guided && out.status == "found" &&
      mp < out.limitGuess - std::max(options.accuracy, 0.01 * out.limitGuess) && jump()) {
    step = options.step;
    walk();
  }
  out.found = true;
  out.mpMax = mp;
  classifyEnd(out, options.accuracy);
  // Ended at the guess (within max(e, 0.5 %) of it): above it no seed is attempted, so a
  // second walk would only repeat the warm attempts with a second mesh; the direct limit on a
  // finer mesh can tell (`--certify`, certifySearchEnd).
  const double guessTolerance = std::max(options.accuracy, 5e-3 * out.limitGuess);
  const bool atGuess = guided && out.mpMax >= out.limitGuess - guessTolerance;
  // A fail-fast search that shows no end is walked once more from its mp_max with every
  // attempt given a second, refined mesh: a payload refused on one mesh only is not an end
  // of the branch (solver.searchFailFast, docs/solvers.md).
  if (out.searchEnd == "unresolved" && failFast && out.status == "found" && !atGuess) {
    failFast = false;
    step = options.step;
    walk();
    out.mpMax = mp;
    out.thoroughPass = true;
    classifyEnd(out, options.accuracy);
  }
  if (atGuess && out.searchEnd == "unresolved") {
    char note[240];
    std::snprintf(note, sizeof note,
                  "; the direct limit on the seed's coarse mesh is %.5g kg (mp_max %+.3g kg from it): the "
                  "direct limit on a finer mesh can certify the end",
                  out.limitGuess, out.mpMax - out.limitGuess);
    out.searchEndEvidence += note;
  }
  out.saturationFraction = saturationFractions(*out.runs.back());
  char text[200];
  std::snprintf(text, sizeof text, "maximum payload %.4g kg (accuracy %.3g kg) after %d solves", mp,
                options.accuracy, out.solves);
  out.message = out.status == "found" ? text : out.status + ": stopped early; " + text;
  out.time_s = elapsed(start);
  return out;
}

}  // namespace payload
