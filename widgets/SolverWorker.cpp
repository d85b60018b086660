#include "widgets/SolverWorker.hpp"

#include "core/direct/DirectSeed.hpp"
#include "core/direct/LimitTrajectory.hpp"
#include "core/direct/SearchEnd.hpp"
#include "core/dynamics/DynamicsData.hpp"
#include "core/dynamics/Kinematics.hpp"
#include "widgets/TsanHandoff.hpp"

#include <chrono>

namespace payload::widgets {

namespace {

using Clock = std::chrono::steady_clock;
constexpr auto kProgressInterval = std::chrono::milliseconds(40);  // throttle of progress signals

// Releases the worker on every exit of a slot: SolverController acquires it after
// QThread::wait() returned (see ~SolverController), which orders all the slot did before.
struct ReleaseOnExit {
  const void* p;
  ~ReleaseOnExit() { tsanRelease(p); }
};

// A progress callback that copies the iterate at most every kProgressInterval.
std::function<void(const OcpProgress&)> progressEmitter(SolverWorker* worker, quint64 id,
                                                        std::shared_ptr<const RobotModel> model) {
  auto last = std::make_shared<Clock::time_point>(Clock::now() - kProgressInterval);
  std::shared_ptr<const DynamicsModel> dynamics = DynamicsModel::build(*model);
  auto data = std::make_shared<DynamicsData<double>>(*dynamics);
  return [worker, id, model, dynamics, last, data](const OcpProgress& p) {
    const auto now = Clock::now();
    if (now - *last < kProgressInterval) return;
    *last = now;
    SolveProgress s;
    s.id = id;
    s.stage = QString::fromStdString(p.stage);
    s.continuationStep = p.continuationStep;
    s.parameter = p.parameter;
    s.newtonIteration = p.newtonIteration;
    s.residual = p.residual;
    s.nodes = p.nodes;
    if (p.t && p.y) {
      const int n = model->dof();
      s.t = *p.t;
      s.q = p.y->topRows(n);
      s.payload.resize(3, s.q.cols());
      for (Eigen::Index k = 0; k < s.q.cols(); ++k) {
        forwardKinematics<double>(*dynamics, *data, s.q.col(k));
        s.payload.col(k) = data->payloadPosition;
      }
    }
    const std::lock_guard posting(worker->postGate());  // see SolverController::event
    emit worker->progress(s);
  };
}

}  // namespace

QString searchEndWords(const std::string& searchEnd) {
  if (searchEnd == "fold") return QObject::tr("branch ends");
  if (searchEnd == "limit") return QObject::tr("= arm's limit");
  if (searchEnd == "unresolved") return QObject::tr("lower bound");
  return QString();
}

QString searchEndMeaning(const std::string& searchEnd) {
  if (searchEnd == "fold")
    return QObject::tr(
        "Branch ends: the family of extremals followed from mp_min turns back here (the "
        "solution's sensitivity to the payload grows without bound), so this method has "
        "no solution above it.");
  if (searchEnd == "limit")
    return QObject::tr(
        "= arm's limit: within max(e, 0.5 %) of the direct method's limit, the largest payload "
        "any motion obeying the dynamics and the motor bounds can carry: the arm's capacity "
        "for this task.");
  if (searchEnd == "unresolved")
    return QObject::tr(
        "Lower bound: the search stopped without showing a fold or meeting the direct limit; "
        "the arm may carry more.");
  return QString();
}

SolverWorker::SolverWorker(std::mutex& postGate, QObject* parent) : QObject(parent), postGate_(&postGate) {}

void SolverWorker::solve(SolveRequestPtr request) {
  tsanAcquire(request.get());  // queued from SolverController::dispatchPending (postEvent)
  const ReleaseOnExit released{this};
  if (!request || request->cancel->load()) return;  // superseded before it started
  OcpSolveOptions options = request->options;
  options.cancel = request->cancel.get();
  options.progress = progressEmitter(this, request->id, request->problem.model);
  // When the warm start, the cold starts and the continuation all fail: the direct-seeded
  // start. Unlike payload-cli solve it first solves the direct limit on the seed mesh (0.1 s
  // on the paper's arm), so that a payload dragged above it fails at once instead of after
  // IPOPT's search for a feasible point of the fixed-payload problem (seconds).
  if (!options.seed) direct::useDirectSeed(options);
  OcpResult result;
  const bool sameArm = request->warm && request->warm->problem.model == request->problem.model;
  if (sameArm) {
    result = solveFrom(*request->warm, request->problem, options);
    if (!result.converged() && !request->cancel->load()) {
      const double spent = result.time_s;
      result = solveOcp(request->problem, options);  // cold start and continuation
      result.time_s += spent;
    }
  } else {
    result = solveOcp(request->problem, options);
  }
  if (request->cancel->load()) return;  // a newer request supersedes this one
  auto shared = std::make_shared<const OcpResult>(std::move(result));
  TrajectoryPtr trajectory;
  if (shared->converged())
    trajectory = std::make_shared<const Trajectory>(sampleTrajectory(*shared, kPlotSamples));
  const std::lock_guard posting(*postGate_);  // see SolverController::event
  emit solved(request->id, shared, trajectory);
}

void SolverWorker::search(SearchRequestPtr request) {
  tsanAcquire(request.get());  // queued from SolverController::requestSearch (postEvent)
  const ReleaseOnExit released{this};
  if (!request) return;
  const quint64 id = request->id;
  const SearchKind kind = request->kind;
  if (request->cancel->load()) {
    auto cancelled = std::make_shared<PayloadSearchResult>();
    cancelled->status = "cancelled";
    const std::lock_guard posting(*postGate_);  // see SolverController::event
    emit searchFinished(id, kind, cancelled);
    return;
  }
  PayloadSearchOptions options = request->options;
  options.solve.cancel = request->cancel.get();
  if (!options.solve.seed) direct::useDirectSeed(options);  // as payload-cli maxpayload (with the direct limit's guess)
  if (kind == SearchKind::Explicit)
    options.solve.progress = progressEmitter(this, id, request->problem.model);
  options.onAccepted = [this, id, kind](const std::shared_ptr<const OcpResult>& r) {
    TrajectoryPtr trajectory;
    if (kind == SearchKind::Explicit)
      trajectory = std::make_shared<const Trajectory>(sampleTrajectory(*r, kPlotSamples));
    const std::lock_guard posting(*postGate_);  // see SolverController::event
    emit searchAccepted(id, kind, r, trajectory);
  };
  options.onTried = [this, id, kind](const OcpResult& r, bool accepted) {
    const std::lock_guard posting(*postGate_);  // see SolverController::event
    emit searchTried(id, kind, r.problem.mp, accepted);
  };
  auto result = std::make_shared<const PayloadSearchResult>(findMaxPayload(request->problem, options));
  const std::lock_guard posting(*postGate_);  // see SolverController::event
  emit searchFinished(id, kind, result);
}

}  // namespace payload::widgets

namespace payload::widgets {

void SolverWorker::truth(TruthRequestPtr request) {
  tsanAcquire(request.get());  // queued from SolverController::requestTruth (postEvent)
  const ReleaseOnExit released{this};
  if (!request || request->cancel->load()) return;
  auto truth = std::make_shared<PayloadTruth>();
  truth->accuracy = request->options.accuracy;
  const std::atomic<bool>* cancel = request->cancel.get();
  for (const CostateFormulation f : {CostateFormulation::Paper, CostateFormulation::Exact}) {
    if (request->known && f == request->problem.costates) {  // the live search of these settings
      (f == CostateFormulation::Paper ? truth->paper : truth->exact) = *request->known;
      continue;
    }
    OptimalControlProblem problem = request->problem;
    problem.costates = f;
    PayloadSearchOptions options = request->options;
    options.onAccepted = nullptr;
    options.onTried = nullptr;
    options.solve.progress = nullptr;
    options.solve.cancel = cancel;
    direct::useDirectSeed(options);  // as payload-cli maxpayload (with the direct limit's guess)
    (f == CostateFormulation::Paper ? truth->paper : truth->exact) = findMaxPayload(problem, options);
    if (cancel->load()) return;
  }
  // The limit from the better search's final solution (the exact one usually).
  const PayloadSearchResult& better =
      truth->exact.found && truth->exact.mpMax >= truth->paper.mpMax ? truth->exact : truth->paper;
  direct::LimitOptions limitOptions = request->limit;
  limitOptions.cancel = cancel;
  if (better.found && better.final()) {
    limitOptions.refineTol = std::max(1e-3, 1e-3 * better.mpMax);
    const direct::WarmStart warm = direct::warmStartFrom(*better.final());
    truth->limit = direct::findPayloadLimit(request->problem, limitOptions, &warm);
  } else {
    truth->limit = direct::findPayloadLimit(request->problem, limitOptions);
  }
  if (cancel->load()) return;
  truth->hasLimit = truth->limit.intervals > 0;
  if (truth->hasLimit) {
    direct::certifySearchEnd(truth->paper, truth->limit, truth->accuracy);
    direct::certifySearchEnd(truth->exact, truth->limit, truth->accuracy);
    truth->limitTrajectory = std::make_shared<const Trajectory>(
        direct::sampleLimitTrajectory(request->problem, truth->limit, kPlotSamples));
  }
  TruthPtr shared = truth;
  const std::lock_guard posting(*postGate_);  // see SolverController::event
  emit truthReady(request->id, shared);
}

}  // namespace payload::widgets
