#include "core/ocp/MaxPayloadSearch.hpp"

#include "core/io/Project.hpp"

#include <chrono>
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

}  // namespace

PayloadSearchOptions payloadSearchOptionsFrom(const SolverSettings& s) {
  PayloadSearchOptions options;
  options.mpMin = s.mpMin;
  options.step = s.step;
  options.accuracy = s.payloadAccuracy;
  options.epsilon = s.epsilon;
  options.timeCap = s.searchTimeCap;
  options.failFast = s.searchFailFast;
  options.solve = solveOptionsFrom(s);
  return options;
}

PayloadSearchResult findMaxPayload(const OptimalControlProblem& problem,
                                   const PayloadSearchOptions& options) {
  const auto start = std::chrono::steady_clock::now();
  PayloadSearchResult out;
  const std::atomic<bool>* cancel = options.solve.cancel;
  auto stopped = [&] { return cancel && cancel->load(); };

  auto acceptable = [&](const OcpResult& r) { return r.converged() && r.terminalError <= options.epsilon; };
  auto attempt = [&](double mp, const OcpResult* warm) {
    OptimalControlProblem p = problem;
    p.mp = mp;
    OcpSolveOptions solve = options.solve;
    solve.timeCap = std::min(solve.timeCap, std::max(1e-3, options.timeCap - elapsed(start)));
    // Near the limit a failed warm start means the step was too long: halve it rather than
    // spend the time on a cold start and a continuation; with failFast, not on a second,
    // finer mesh either (there failed attempts refine to hundreds of nodes, most of the
    // search's time; the price: an occasional feasible payload refused, docs/performance.md).
    if (warm) {
      solve.coldAfterWarm = false;
      if (options.failFast) solve.maxFailedMeshes = 1;
    }
    OcpResult r = solveOcp(p, solve, warm);
    ++out.solves;
    out.newtonIterations += r.newtonIterations;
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
    } else {
      out.status = "infeasible";
      out.message = "no feasible payload: the problem has no solution at mp_min = " + std::to_string(mp) +
                    " kg (" + first.bvp.message + ")";
    }
    out.time_s = elapsed(start);
    return out;
  }
  auto keep = [&](OcpResult&& r) {
    auto shared = std::make_shared<const OcpResult>(std::move(r));
    out.accepted.push_back(shared->problem.mp);
    out.runs.push_back(shared);
    if (options.onAccepted) options.onAccepted(shared);
  };
  keep(std::move(first));

  double step = options.step;
  out.status = "found";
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
    const OcpResult predicted = predict(out.runs, mp + step);
    OcpResult r = attempt(mp + step, &predicted);
    if (acceptable(r)) {
      mp += step;
      keep(std::move(r));
    } else {
      if (r.bvp.status == bvp::BvpStatus::Cancelled || stopped()) {
        out.status = "cancelled";
        break;
      }
      ++out.failedSolves;
      step *= 0.5;  // the "jump interval" loop k
    }
  }
  out.found = true;
  out.mpMax = mp;
  out.saturationFraction = saturationFractions(*out.runs.back());
  char text[200];
  std::snprintf(text, sizeof text, "maximum payload %.4g kg (accuracy %.3g kg) after %d solves", mp,
                options.accuracy, out.solves);
  out.message = out.status == "found" ? text : out.status + ": stopped early; " + text;
  out.time_s = elapsed(start);
  return out;
}

}  // namespace payload
