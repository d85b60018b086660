#pragma once

// A sweep of independent maximum-payload problems (one per swept value and costate
// formulation) on a pool of std::threads. Each point is solved exactly as it would be
// alone — its own problem, its own options, its own workspaces, no shared state — so the
// results do not depend on the thread count or the order in which the points finish.

#include "core/direct/DirectLimit.hpp"
#include "core/ocp/MaxPayloadSearch.hpp"
#include "core/ocp/ParallelFor.hpp"

#include <atomic>
#include <functional>
#include <memory>
#include <string>
#include <vector>

namespace payload {

namespace direct {

using payload::parallelFor;  // core/ocp/ParallelFor.hpp

struct SweepJob {
  std::string label;  // e.g. "weights.W2=0.05 costates=paper"
  OptimalControlProblem problem;
  PayloadSearchOptions search;
  // The search's failed attempts retried from the direct-seeded start (DirectSeed.hpp), as
  // payload-cli maxpayload does; each point has a seed provider of its own.
  bool directSeed = true;
  bool limit = false;  // also the direct limit, warm-started from the search's final solution
  LimitOptions limitOptions;
};

struct SweepOutcome {
  bool found = false;
  double mpMax = 0.0;  // kg
  std::string status;
  int solves = 0;
  double time_s = 0.0;  // s, this point's wall time
  bool hasLimit = false;
  LimitResult limit;
  std::shared_ptr<const OcpResult> final;  // the search's solution at mp_max (null if none)
};

// Every job, in order; threads as parallelFor. `done` (optional) is called after each point
// from the worker that finished it (serialise inside if it prints).
std::vector<SweepOutcome> runSweep(const std::vector<SweepJob>& jobs, int threads,
                                   const std::function<void(int, const SweepOutcome&)>& done = {},
                                   const std::atomic<bool>* cancel = nullptr);

}  // namespace direct
}  // namespace payload
