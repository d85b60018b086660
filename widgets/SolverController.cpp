#include "widgets/SolverController.hpp"

#include "widgets/TsanHandoff.hpp"

#include <QEvent>

#include <chrono>
#include <condition_variable>
#include <mutex>

namespace payload::widgets {

SolverController::SolverController(QObject* parent)
    : QObject(parent),
      solveWorker_(new SolverWorker(postGate_)),
      searchWorker_(new SolverWorker(postGate_)),
      truthWorker_(new SolverWorker(postGate_)) {
  qRegisterMetaType<ResultPtr>();
  qRegisterMetaType<SearchResultPtr>();
  qRegisterMetaType<TrajectoryPtr>();
  qRegisterMetaType<SolveProgress>();
  qRegisterMetaType<SearchKind>();
  qRegisterMetaType<TruthPtr>();
  qRegisterMetaType<TruthRequestPtr>();
  qRegisterMetaType<SolveRequestPtr>();
  qRegisterMetaType<SearchRequestPtr>();

  solveWorker_->moveToThread(&solveThread_);
  searchWorker_->moveToThread(&searchThread_);
  truthWorker_->moveToThread(&truthThread_);
  // The workers are deleted by ~SolverController after QThread::wait(), not by deleteLater in
  // their threads: a worker's ~QObject there reads this controller (its connections) while
  // the UI thread may already be in ~SolverController.
  connect(this, &SolverController::startSolve, solveWorker_, &SolverWorker::solve, Qt::QueuedConnection);
  connect(this, &SolverController::startSearch, searchWorker_, &SolverWorker::search, Qt::QueuedConnection);
  connect(this, &SolverController::startTruth, truthWorker_, &SolverWorker::truth, Qt::QueuedConnection);
  connect(truthWorker_, &SolverWorker::truthReady, this, [this](quint64 id, TruthPtr truth) {
    if (id != truthId_) return;  // superseded
    truthRunning_ = false;
    emit truthReady(id, truth);
  });

  // Queued connections: each arrives as a QEvent::MetaCall event to this controller, ordered
  // for TSan by the post gate (event() below).
  connect(solveWorker_, &SolverWorker::solved, this, [this](quint64 id, ResultPtr r, TrajectoryPtr t) {
    if (id <= shownSolveId_) return;  // older than what is on screen
    shownSolveId_ = id;
    emit solved(id, r, t);
  });
  connect(solveWorker_, &SolverWorker::progress, this, [this](const SolveProgress& p) {
    if (p.id > shownSolveId_) emit progress(p);
  });
  // After cancelSearch() nothing more of that search is shown but its end: results it queued
  // before it saw the flag are dropped here (a fast search queues hundreds, and drawing
  // them would hold the cancel's finished signal back).
  connect(searchWorker_, &SolverWorker::progress, this, [this](const SolveProgress& p) {
    if (shownSearch(p.id)) emit progress(p);
  });
  connect(searchWorker_, &SolverWorker::searchAccepted, this,
          [this](quint64 id, SearchKind k, ResultPtr r, TrajectoryPtr t) {
            if (shownSearch(id)) emit searchAccepted(id, k, r, t);
          });
  connect(searchWorker_, &SolverWorker::searchTried, this,
          [this](quint64 id, SearchKind k, double mp, bool ok) {
            if (shownSearch(id)) emit searchTried(id, k, mp, ok);
          });
  connect(searchWorker_, &SolverWorker::searchFinished, this,
          [this](quint64 id, SearchKind k, SearchResultPtr r) {
            if (id == searchId_) searchRunning_ = false;
            emit searchFinished(id, k, r);  // also a superseded one: a caller timing cancel needs it
          });

  debounce_.setSingleShot(true);
  debounce_.setInterval(60);  // ms: coalesces slider drags
  connect(&debounce_, &QTimer::timeout, this, &SolverController::dispatchPending);

  solveThread_.setObjectName(QStringLiteral("payload-solve"));
  searchThread_.setObjectName(QStringLiteral("payload-search"));
  truthThread_.setObjectName(QStringLiteral("payload-truth"));

  // Each thread creates its event dispatcher (glib's eventfd) before it emits `started`; every
  // request posted to it writes that eventfd. Qt publishes the dispatcher with an atomic that
  // TSan cannot see, so the constructor waits until both threads have started (as long as a
  // thread start takes), through a std::mutex that TSan sees: the first request is posted
  // right after it returns.
  struct Started {
    std::mutex mutex;
    std::condition_variable cv;
    int count = 0;
  };
  auto started = std::make_shared<Started>();
  for (QThread* thread : {&solveThread_, &searchThread_, &truthThread_}) {
    // Direct connections: run in the thread itself, once `started` is emitted there.
    connect(
        thread, &QThread::started, thread,
        [started] {
          const std::lock_guard lock(started->mutex);
          ++started->count;
          started->cv.notify_all();
        },
        Qt::DirectConnection);
    // Last code of ours in the thread: ~SolverController acquires it after QThread::wait(),
    // which orders what Qt's event loop allocated there (freed by ~QThread in this thread).
    connect(
        thread, &QThread::finished, thread, [thread] { tsanRelease(thread); }, Qt::DirectConnection);
  }
  solveThread_.start();
  searchThread_.start();
  truthThread_.start();
  // Bounded: a thread that could not start (QThread::start only warns when pthread_create
  // fails) never emits `started`, and the UI must not hang on it; requests then wait in its
  // queue, as they did before this wait existed.
  std::unique_lock lock(started->mutex);
  if (!started->cv.wait_for(lock, std::chrono::seconds(5), [&] { return started->count == 3; }))
    qWarning("SolverController: a solver thread did not start within 5 s");
}

SolverController::~SolverController() {
  cancelSolve();
  cancelSearch();
  cancelTruth();
  solveThread_.quit();
  searchThread_.quit();
  truthThread_.quit();
  solveThread_.wait();
  searchThread_.wait();
  truthThread_.wait();
  // QThread::wait() orders everything the workers did (they release themselves on leaving
  // every slot); their threads have finished, so deleting them here is safe.
  tsanAcquire(solveWorker_);
  tsanAcquire(searchWorker_);
  tsanAcquire(truthWorker_);
  tsanAcquire(&solveThread_);  // released by the threads' `finished` (constructor)
  tsanAcquire(&searchThread_);
  tsanAcquire(&truthThread_);
  delete solveWorker_;
  delete searchWorker_;
  delete truthWorker_;
}

bool SolverController::event(QEvent* event) {
  // A worker's queued signal is copied into a QMetaCallEvent inside the emit (its arguments,
  // Qt's allocations), and Qt reads those copies here before any slot code of ours runs; the
  // locking that really orders them is Qt's own and invisible to TSan. The worker holds
  // postGate_ across the whole emit, and this takes it before Qt reads the event: an ordering
  // TSan sees, and in every build an uncontended lock of microseconds per result.
  if (event->type() == QEvent::MetaCall) {
    const std::lock_guard posted(postGate_);
  }
  return QObject::event(event);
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

namespace {

// The search options a worker thread runs with: no callbacks into the UI thread's objects and
// the request's own cancel flag (set by the worker).
PayloadSearchOptions workerSearchOptions(PayloadSearchOptions options) {
  options.onAccepted = nullptr;
  options.onTried = nullptr;
  options.solve.progress = nullptr;
  options.solve.cancel = nullptr;
  return options;
}

}  // namespace

quint64 SolverController::requestSearch(SearchKind kind, const OptimalControlProblem& problem,
                                        const PayloadSearchOptions& options) {
  if (runningSearchCancel_) runningSearchCancel_->store(true);
  auto request = std::make_shared<SearchRequest>();
  request->id = ++searchId_;
  request->kind = kind;
  request->problem = problem;
  request->options = workerSearchOptions(options);
  runningSearchCancel_ = request->cancel;
  searchRunning_ = true;
  searchKind_ = kind;
  tsanRelease(request.get());  // queued to SolverWorker::search (postEvent)
  emit startSearch(request);
  return request->id;
}

quint64 SolverController::requestTruth(const OptimalControlProblem& problem,
                                       const PayloadSearchOptions& options,
                                       const direct::LimitOptions& limit, SearchResultPtr known) {
  if (runningTruthCancel_) runningTruthCancel_->store(true);
  auto request = std::make_shared<TruthRequest>();
  request->id = ++truthId_;
  request->problem = problem;
  request->options = workerSearchOptions(options);
  request->limit = limit;
  request->known = std::move(known);
  request->limit.progress = nullptr;
  request->limit.cancel = nullptr;
  runningTruthCancel_ = request->cancel;
  truthRunning_ = true;
  tsanRelease(request.get());  // queued to SolverWorker::truth (postEvent)
  emit startTruth(request);
  return request->id;
}

void SolverController::cancelTruth() {
  if (runningTruthCancel_) runningTruthCancel_->store(true);
  ++truthId_;  // nothing in flight is shown any more
  truthRunning_ = false;
}

void SolverController::cancelSearch() {
  if (runningSearchCancel_) runningSearchCancel_->store(true);
  if (searchRunning_) cancelledSearchId_ = searchId_;
}

}  // namespace payload::widgets
