#include "core/direct/PathLimitCache.hpp"

#include <deque>
#include <memory>
#include <mutex>

namespace payload::direct {

std::vector<double> feasibilityKey(const OptimalControlProblem& p) {
  std::vector<double> key;
  for (const Eigen::VectorXd* v : {&p.q0, &p.qf, &p.qd0, &p.qdf, &p.stallTorque, &p.noLoadSpeed}) {
    key.push_back(static_cast<double>(v->size()));
    key.insert(key.end(), v->data(), v->data() + v->size());
  }
  for (double v : {p.tf, p.torqueScale, p.speedScale, p.gravityScale}) key.push_back(v);
  // The URDF limits enforced (bounds of the transcription).
  for (bool b : {p.constraints.jointPosition, p.constraints.jointVelocity, p.constraints.torque})
    key.push_back(b ? 1.0 : 0.0);
  return key;
}

namespace {

// The options findPayloadLimit's numbers depend on, as numbers (not the time cap: a result
// cut short by it is not kept; not the cancel flag, progress or timing printout).
std::vector<double> optionsKey(const LimitOptions& o) {
  return {static_cast<double>(o.intervals),
          static_cast<double>(o.maxIntervals),
          static_cast<double>(o.maxRefinements),
          o.refineTol,
          o.refineRelTol,
          static_cast<double>(o.replayRefinements),
          o.replayTol,
          o.warmMultipliers ? 1.0 : 0.0,
          o.torqueRegularisation,
          static_cast<double>(o.maxIterations),
          o.tol,
          o.settleFraction,
          o.settleSpread_kg,
          o.firstMeshSettle,
          static_cast<double>(o.settleWindow),
          o.settleDefect,
          o.settleMu,
          o.exactHessian ? 1.0 : 0.0};
}

struct Entry {
  std::weak_ptr<const RobotModel> model;  // keeps its control block: never confused with a later model
  std::vector<double> key;
  LimitResult result;
};

// A few tasks at a time: the GUI alternates between two or three at most.
constexpr std::size_t kEntries = 8;

struct Cache {
  std::mutex mutex;
  std::deque<Entry> entries;  // newest first
  PathLimitCacheStats stats;
};

Cache& cache() {
  static Cache c;
  return c;
}

bool sameModel(const std::weak_ptr<const RobotModel>& a, const std::shared_ptr<const RobotModel>& b) {
  return !a.owner_before(b) && !b.owner_before(a);
}

}  // namespace

LimitResult pathLimit(const OptimalControlProblem& problem, const LimitOptions& options) {
  std::vector<double> key = feasibilityKey(problem);
  const std::vector<double> more = optionsKey(options);
  key.insert(key.end(), more.begin(), more.end());
  Cache& c = cache();
  {
    const std::lock_guard lock(c.mutex);
    for (const Entry& e : c.entries) {
      if (e.key == key && sameModel(e.model, problem.model)) {
        ++c.stats.hits;
        return e.result;
      }
    }
    ++c.stats.misses;
  }
  // Solved outside the lock: two threads missing at once both solve (the same numbers).
  LimitResult result = findPayloadLimit(problem, options);
  bool cutShort = result.status == "cancelled" || result.status == "time_cap" ||
                  (options.cancel && options.cancel->load());
  for (const MeshSolve& m : result.meshes) cutShort = cutShort || m.status == "cancelled" || m.status == "time_cap";
  if (!cutShort && problem.model) {
    const std::lock_guard lock(c.mutex);
    c.entries.push_front(Entry{problem.model, std::move(key), result});
    if (c.entries.size() > kEntries) c.entries.pop_back();
  }
  return result;
}

PathLimitCacheStats pathLimitCacheStats() {
  Cache& c = cache();
  const std::lock_guard lock(c.mutex);
  return c.stats;
}

void clearPathLimitCache() {
  Cache& c = cache();
  const std::lock_guard lock(c.mutex);
  c.entries.clear();
  c.stats = {};
}

}  // namespace payload::direct
