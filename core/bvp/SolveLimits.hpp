#pragma once

// The caps every BVP solver honours between Newton steps: the cancellation flag, the
// wall-time cap and the Newton-iteration cap.

#include "core/bvp/BvpSolution.hpp"

#include <atomic>
#include <chrono>

namespace payload::bvp {

// Cancelled, TimeCap or IterationCap when the solve must stop now; Converged when it may go on.
inline BvpStatus checkLimits(const std::atomic<bool>* cancel, std::chrono::steady_clock::time_point start,
                             double maxTime_s, int newtonIterations, int maxNewtonIterations) {
  if (cancel && cancel->load(std::memory_order_relaxed)) return BvpStatus::Cancelled;
  if (std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count() > maxTime_s) {
    return BvpStatus::TimeCap;
  }
  if (newtonIterations >= maxNewtonIterations) return BvpStatus::IterationCap;
  return BvpStatus::Converged;
}

}  // namespace payload::bvp
