#include "core/direct/ParameterSweep.hpp"

#include "core/direct/DirectSeed.hpp"
#include "core/ocp/OcpResult.hpp"

#include <algorithm>
#include <chrono>
#include <exception>
#include <mutex>
#include <thread>

namespace payload::direct {

std::vector<SweepOutcome> runSweep(const std::vector<SweepJob>& jobs, int threads,
                                   const std::function<void(int, const SweepOutcome&)>& done,
                                   const std::atomic<bool>* cancel) {
  std::vector<SweepOutcome> out(jobs.size());
  // Runs in parallel already: each run's solver evaluates on its own thread only (more would
  // oversubscribe the cores; the numbers do not depend on it).
  const int runsAtOnce = threads <= 0 ? static_cast<int>(std::max(1u, std::thread::hardware_concurrency()))
                                      : std::min<int>(threads, static_cast<int>(jobs.size()));
  parallelFor(
      static_cast<int>(jobs.size()), threads,
      [&](int i) {
        const auto start = std::chrono::steady_clock::now();
        const SweepJob& job = jobs[static_cast<size_t>(i)];
        PayloadSearchOptions search = job.search;
        search.solve.cancel = cancel;
        if (runsAtOnce > 1) search.solve.threads = 1;
        search.onAccepted = nullptr;
        search.onTried = nullptr;
        if (job.directSeed && !search.solve.seed) useDirectSeed(search);  // with the direct limit's guess, as maxpayload
        const PayloadSearchResult r = findMaxPayload(job.problem, search);
        SweepOutcome& o = out[static_cast<size_t>(i)];
        o.found = r.found;
        o.mpMax = r.mpMax;
        o.status = r.status;
        o.solves = r.solves;
        o.final = r.final();
        if (job.limit) {
          LimitOptions lo = job.limitOptions;
          lo.cancel = cancel;
          lo.progress = nullptr;
          const auto final = r.final();
          if (final) {
            const WarmStart warm = warmStartFrom(*final);
            o.limit = findPayloadLimit(job.problem, lo, &warm);
          } else {
            o.limit = findPayloadLimit(job.problem, lo);
          }
          o.hasLimit = true;
        }
        o.time_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
        if (done) done(i, o);
      },
      cancel);
  return out;
}

}  // namespace payload::direct
