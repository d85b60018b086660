#pragma once

// One IPOPT solve of a transcription, with the settings core/direct uses everywhere.
// Private to core/direct (it includes IPOPT's headers).

#include "core/direct/HermiteSimpsonNlp.hpp"

#include <IpIpoptApplication.hpp>

namespace payload::direct {

struct IpoptSettings {
  double tol = 1e-8;            // IPOPT tol
  int maxIterations = 3000;     // max_iter
  double maxCpuTime_s = 600.0;  // max_cpu_time, s
  bool exactHessian = true;     // else limited-memory quasi-Newton
  // With start multipliers on the NLP (HermiteSimpsonNlp::setStartMultipliers): IPOPT's
  // warm_start_init_point, the start pushed only this far inside its bounds, and the barrier
  // parameter started at warmMu and decreased monotonically from there (a start near the
  // solution needs no large μ; the adaptive rule of a cold start raises μ again and gives
  // the start away: docs/performance.md, "The barrier on a warm-started mesh").
  double warmMu = 1e-6;
  double warmPush = 1e-6;
  // Print IPOPT's timing statistics (print_timing_statistics) to stdout.
  bool timingStatistics = false;
};

// Solves `nlp` (its finalize_solution holds the result). IPOPT 3.11 with sequential MUMPS
// is not documented as thread safe: one solve at a time in the process (a mutex).
Ipopt::ApplicationReturnStatus solveWithIpopt(const Ipopt::SmartPtr<HermiteSimpsonNlp>& nlp,
                                              const IpoptSettings& settings);

// A short stable name of IPOPT's return: "solved", "acceptable", "infeasible", ...
const char* ipoptStatusName(Ipopt::ApplicationReturnStatus status);

}  // namespace payload::direct
