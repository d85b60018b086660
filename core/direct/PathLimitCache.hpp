#pragma once

// The direct limit on the seed mesh from the inverse-dynamics path, kept for the process.
//
// findPayloadLimit from the path (no warm start) ignores the payload, the weights W1, W2, R
// and the costate formulation (DirectLimit.hpp): its result is a function of the arm, the
// task (X(0), X(tf), tf), the motors and their continuation scales, the URDF limits enforced
// and the options of the mesh. So a later search on the same arm and task reuses it
// bit for bit instead of solving it again: the GUI's live search after a weight slider
// moves, the truth box's second formulation, a sweep over the weights. Results cut short
// (cancelled, time cap) are not kept. Private to core/direct.

#include "core/direct/DirectLimit.hpp"

#include <vector>

namespace payload::direct {

// The numbers of `problem` that decide which payloads can be carried at all: the task, the
// motors, their scales and the URDF limits enforced (not the weights or the formulation,
// which only pick among feasible motions). With the model's identity they key the cache.
std::vector<double> feasibilityKey(const OptimalControlProblem& problem);

// findPayloadLimit(problem, options) (from the inverse-dynamics path), from the cache when an
// earlier call had the same model, key and options. Uses options.intervals, maxRefinements,
// maxIterations and the settle* fields; the cache's entries hold only results that were not
// cut short.
LimitResult pathLimit(const OptimalControlProblem& problem, const LimitOptions& options);

struct PathLimitCacheStats {
  int hits = 0;
  int misses = 0;
};
PathLimitCacheStats pathLimitCacheStats();
void clearPathLimitCache();  // and its counts

}  // namespace payload::direct
