#pragma once

// The maximum-payload algorithm of the seed paper (its Fig. 1, as its prose describes it):
// the payload rises from mp_min by a step; a payload is accepted when its TPBVP converges
// and its terminal error (Eq. 26) is at most ε; on a failure the step is halved and the
// search goes on from the last accepted payload, until the step is below the accuracy e.
// Every solve after the first is warm-started from the last accepted solution.

#include "core/ocp/OcpSolver.hpp"

#include <atomic>
#include <functional>
#include <memory>
#include <string>
#include <vector>

namespace payload {

struct PayloadSearchOptions {
  double mpMin = 0.0;      // kg
  double step = 0.5;       // kg, first step
  double accuracy = 0.01;  // e, kg
  double epsilon = 1e-3;   // ε of Eq. 26
  double timeCap = 600.0;  // s, whole search
  bool failFast = true;    // a warm attempt gets one mesh (solver.searchFailFast)
  int maxSolves = 500;
  OcpSolveOptions solve;  // per payload (its cancel flag and progress are used too)
  // Called with each accepted payload's solution as it is found.
  std::function<void(const std::shared_ptr<const OcpResult>&)> onAccepted;
  // Called after each attempt with its result and whether the payload was accepted.
  std::function<void(const OcpResult&, bool accepted)> onTried;
};

struct PayloadSearchResult {
  bool found = false;  // at least mp_min is feasible
  double mpMax = 0.0;  // kg, last accepted payload
  // "found", "infeasible", "cancelled", "time_cap", "iteration_cap", or "non_finite" (a
  // number of the problem is not finite; the message says which)
  std::string status;
  std::string message;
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

// The search a project's solver settings describe (mp_min, step, e, ε, time caps, solve options).
PayloadSearchOptions payloadSearchOptionsFrom(const SolverSettings& settings);

}  // namespace payload
