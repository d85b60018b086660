#include "widgets/SolverController.hpp"

#include "widgets/TsanHandoff.hpp"

namespace payload::widgets {

SolverController::SolverController(QObject* parent)
    : QObject(parent), solveWorker_(new SolverWorker), searchWorker_(new SolverWorker) {
  qRegisterMetaType<ResultPtr>();
  qRegisterMetaType<SearchResultPtr>();
  qRegisterMetaType<TrajectoryPtr>();
  qRegisterMetaType<SolveProgress>();
  qRegisterMetaType<SearchKind>();
  qRegisterMetaType<SolveRequestPtr>();
  qRegisterMetaType<SearchRequestPtr>();

  solveWorker_->moveToThread(&solveThread_);
  searchWorker_->moveToThread(&searchThread_);
  // The workers are deleted by ~SolverController after QThread::wait(), not by deleteLater in
  // their threads: a worker's ~QObject there reads this controller (its connections) while
  // the UI thread may already be in ~SolverController.
  connect(this, &SolverController::startSolve, solveWorker_, &SolverWorker::solve, Qt::QueuedConnection);
  connect(this, &SolverController::startSearch, searchWorker_, &SolverWorker::search, Qt::QueuedConnection);

  // Each slot below first acquires the worker that released itself right before the emit:
  // these are queued connections, ordered by QCoreApplication::postEvent (TsanHandoff.hpp).
  connect(solveWorker_, &SolverWorker::solved, this, [this](quint64 id, ResultPtr r, TrajectoryPtr t) {
    tsanAcquire(solveWorker_);
    if (id <= shownSolveId_) return;  // older than what is on screen
    shownSolveId_ = id;
    emit solved(id, r, t);
  });
  connect(solveWorker_, &SolverWorker::progress, this, [this](const SolveProgress& p) {
    tsanAcquire(solveWorker_);
    if (p.id > shownSolveId_) emit progress(p);
  });
  connect(searchWorker_, &SolverWorker::progress, this, [this](const SolveProgress& p) {
    tsanAcquire(searchWorker_);
    if (p.id == searchId_) emit progress(p);
  });
  connect(searchWorker_, &SolverWorker::searchAccepted, this,
          [this](quint64 id, SearchKind k, ResultPtr r, TrajectoryPtr t) {
            tsanAcquire(searchWorker_);
            if (id == searchId_) emit searchAccepted(id, k, r, t);
          });
  connect(searchWorker_, &SolverWorker::searchTried, this,
          [this](quint64 id, SearchKind k, double mp, bool ok) {
            tsanAcquire(searchWorker_);
            if (id == searchId_) emit searchTried(id, k, mp, ok);
          });
  connect(searchWorker_, &SolverWorker::searchFinished, this,
          [this](quint64 id, SearchKind k, SearchResultPtr r) {
            tsanAcquire(searchWorker_);
            if (id == searchId_) searchRunning_ = false;
            emit searchFinished(id, k, r);  // also a superseded one: a caller timing cancel needs it
          });

  debounce_.setSingleShot(true);
  debounce_.setInterval(60);  // ms: coalesces slider drags
  connect(&debounce_, &QTimer::timeout, this, &SolverController::dispatchPending);

  solveThread_.setObjectName(QStringLiteral("payload-solve"));
  searchThread_.setObjectName(QStringLiteral("payload-search"));
  solveThread_.start();
  searchThread_.start();
}

SolverController::~SolverController() {
  cancelSolve();
  cancelSearch();
  solveThread_.quit();
  searchThread_.quit();
  solveThread_.wait();
  searchThread_.wait();
  // QThread::wait() orders everything the workers did (they release themselves on leaving
  // every slot); their threads have finished, so deleting them here is safe.
  tsanAcquire(solveWorker_);
  tsanAcquire(searchWorker_);
  delete solveWorker_;
  delete searchWorker_;
}

quint64 SolverController::requestSolve(const OptimalControlProblem& problem, ResultPtr warm,
                                       const OcpSolveOptions& options, bool debounce) {
  auto request = std::make_shared<SolveRequest>();
  request->id = ++solveId_;
  request->problem = problem;
  request->warm = std::move(warm);
  request->options = options;
  request->options.cancel = nullptr;
  request->options.progress = nullptr;
  if (pending_) pending_->cancel->store(true);
  pending_ = request;
  if (!debounce) {
    debounce_.stop();
    dispatchPending();
  } else if (!debounce_.isActive()) {
    debounce_.start();  // not restarted by later requests: a drag still yields solutions
  }
  return request->id;
}

void SolverController::dispatchPending() {
  if (!pending_) return;
  if (runningSolveCancel_) runningSolveCancel_->store(true);
  runningSolveCancel_ = pending_->cancel;
  tsanRelease(pending_.get());  // queued to SolverWorker::solve (postEvent)
  emit startSolve(pending_);
  pending_.reset();
}

void SolverController::cancelSolve() {
  debounce_.stop();
  if (pending_) pending_->cancel->store(true);
  pending_.reset();
  if (runningSolveCancel_) runningSolveCancel_->store(true);
  shownSolveId_ = ++solveId_;  // nothing in flight is shown any more
}

quint64 SolverController::requestSearch(SearchKind kind, const OptimalControlProblem& problem,
                                        const PayloadSearchOptions& options) {
  if (runningSearchCancel_) runningSearchCancel_->store(true);
  auto request = std::make_shared<SearchRequest>();
  request->id = ++searchId_;
  request->kind = kind;
  request->problem = problem;
  request->options = options;
  request->options.onAccepted = nullptr;
  request->options.onTried = nullptr;
  request->options.solve.progress = nullptr;
  request->options.solve.cancel = nullptr;
  runningSearchCancel_ = request->cancel;
  searchRunning_ = true;
  searchKind_ = kind;
  tsanRelease(request.get());  // queued to SolverWorker::search (postEvent)
  emit startSearch(request);
  return request->id;
}

void SolverController::cancelSearch() {
  if (runningSearchCancel_) runningSearchCancel_->store(true);
}

}  // namespace payload::widgets
