#pragma once

// The maximum-payload algorithm of the seed paper (its Fig. 1, as its prose describes it):
// the payload rises from mp_min by a step; a payload is accepted when its TPBVP converges
// and its terminal error (Eq. 26) is at most ε; on a failure the step is halved and the
// search goes on from the last accepted payload, until the step is below the accuracy e.
// Every solve after the first is warm-started from the last accepted solution, moved along
// the secant through the last two. When PayloadSearchOptions::solve.seed is set (the
// direct-seeded start, core/direct/DirectSeed.hpp), a failed warm attempt is retried from
// it at the same payload before it counts as a failure, and the first payload gets it as
// its last resort.
//
// The direct limit's guess (PayloadSearchOptions::limitGuess, exact costates with the seed):
// mp_guess, the direct method's limit on the seed's coarse mesh, is asked for after mp_min.
// While half the distance to it is longer than the paper's step, the walk strides that far
// (each stride warm-started and retried from the seed like any step; the first refused stride
// ends the approach, nothing is halved); then the paper's steps and halvings. A walk that ends
// more than max(e, 1 %) below mp_guess jumps once to mp_guess − max(step, 2 %·mp_guess) (then,
// if that fails, 10 % below: kGuessMargins), seeded without a neighbour, and walks on
// from there when accepted: every payload below an accepted one carries (a motion's torques
// are affine in mp and its bounds do not depend on mp). The paper's costates do not get it:
// the seed is an extremal of the exact formulation, and the paper formulation's branch ends
// below the limit, so its walk stays the paper's.
//
// How the search ended (searchEnd):
//  - "fold": the branch of extremals followed from mp_min ends at mp_max: the sensitivity
//    of the solution to the payload, σ = max |Δy_r| / (scale_r · Δmp) between accepted
//    payloads (1/kg, each component r of y = [q; q̇; ν] scaled by its largest magnitude on
//    the later solution, at least 1e-3 of its block's), grew by at least kFoldGrowth from
//    its smallest value on the branch, and the end its last two values predict
//    (σ ∝ (mp* − mp)^(−1/2), the law at a turning point) is not beyond the smallest failed
//    payload (plus e);
//  - "limit": mp_max is within max(e, 0.5 %) of the direct method's mp_limit
//    (certifySearchEnd in core/direct, `payload-cli maxpayload --certify`);
//  - "unresolved": neither was shown: mp_max is a lower bound.

#include "core/ocp/OcpSolver.hpp"

#include <atomic>
#include <cmath>
#include <functional>
#include <memory>
#include <string>
#include <vector>

namespace payload {

// The settings of core/ocp/SolveSettings.hpp and what only the caller supplies.
struct PayloadSearchOptions : PayloadSearchSettings {
  int maxSolves = 500;
  OcpSolveOptions solve;  // per payload (its cancel flag and progress are used too)
  // The guess: the direct limit (kg) of `problem` on a coarse mesh, `first` the solution at
  // mp_min; NaN when there is none or when `cancel` was set
  // (direct::useDirectSeed(PayloadSearchOptions&)).
  std::function<double(const OptimalControlProblem& problem, const OcpResult& first,
                       const std::atomic<bool>* cancel)>
      limitGuess;
  // Called with each accepted payload's solution as it is found.
  std::function<void(const std::shared_ptr<const OcpResult>&)> onAccepted;
  // Called after each attempt with its result and whether the payload was accepted.
  std::function<void(const OcpResult&, bool accepted)> onTried;
};

// σ must grow by this factor from its smallest value for a "fold": under the turning-point
// law σ ∝ (mp* − mp)^(−1/2) a factor 4 means the distance to the fold shrank sixteenfold
// since that payload, far beyond the variation of σ along a regular stretch of the branch
// (within a factor 2 on the paper's case away from its end).
constexpr double kFoldGrowth = 4.0;

// The jump to the guess lands these fractions below mp_guess (at least a step below), the
// second when the first fails: the seed mesh's limit differs from the refined one by a few
// tenths of a percent on the shipped arms (docs/performance.md), and the extremals just below
// the limit are the hardest to converge (the Panda's converge from the seed at 19 kg, 6 %
// below its limit, not at 19.74 kg, 2.2 % below).
constexpr double kGuessMargins[] = {0.02, 0.1};

struct PayloadSearchResult {
  bool found = false;  // at least mp_min is feasible
  double mpMax = 0.0;  // kg, last accepted payload
  // "found", "infeasible" (the direct method found no feasible motion at mp_min),
  // "solver_failed" (the indirect method found no solution at mp_min, and the direct
  // method either found a motion there or was not run), "cancelled", "time_cap",
  // "iteration_cap", or "non_finite" (a number of the problem is not finite; the message
  // says which)
  std::string status;
  std::string message;
  // "fold", "limit" or "unresolved" (see above); "" when nothing was found.
  std::string searchEnd;
  std::string searchEndEvidence;  // in words, with the figures
  std::vector<double> sensitivity;  // σ between accepted payloads k−1 and k (1/kg), k ≥ 1
  double foldEstimate = NAN;        // kg, mp* from the last two σ; NaN when not formed
  double failedAbove = NAN;         // kg, the smallest payload above mp_max that failed
  double directInfeasibleAt = NAN;  // kg, smallest payload where the direct seed found no motion
  int seededRetries = 0;            // failed warm attempts for which a direct seed was sought
  int seededAccepted = 0;           // of which accepted
  // The fail-fast search showed no end, so it was walked again from its mp_max with a second
  // mesh for every attempt (PayloadSearchOptions::failFast).
  bool thoroughPass = false;
  // The guess (above): the coarse direct limit asked for (NaN: none), the payload the jump
  // tried last (NaN when there was no jump), and whether a jump was accepted.
  double limitGuess = NAN;  // kg
  double guessTried = NAN;  // kg
  bool guessAccepted = false;
  std::vector<double> accepted;                        // kg, in order
  std::vector<std::shared_ptr<const OcpResult>> runs;  // the accepted solutions, same order
  Eigen::VectorXd saturationFraction;                  // of the final trajectory, per motor
  int solves = 0;
  int failedSolves = 0;
  int newtonIterations = 0;
  double time_s = 0.0;

  std::shared_ptr<const OcpResult> final() const { return runs.empty() ? nullptr : runs.back(); }
};

PayloadSearchResult findMaxPayload(const OptimalControlProblem& problem, const PayloadSearchOptions& options);

// σ between two solutions of the same arm (see above), 1/kg; NaN when it cannot be formed.
double payloadSensitivity(const OcpResult& before, const OcpResult& after);

}  // namespace payload
