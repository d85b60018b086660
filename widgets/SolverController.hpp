#pragma once

// The UI-side face of the solver thread(s). Owns two QThreads (one for single solves, one
// for payload searches) with a SolverWorker each. Every request gets an id; a newer request
// cancels (atomic flag) and supersedes the running one. Solve requests are coalesced by a
// short timer while a slider is dragged, so at most one is queued behind the running one.

#include "widgets/SolverTypes.hpp"
#include "widgets/SolverWorker.hpp"

#include <QObject>
#include <QThread>
#include <QTimer>

#include <mutex>

namespace payload::widgets {

class SolverController : public QObject {
  Q_OBJECT
 public:
  explicit SolverController(QObject* parent = nullptr);
  ~SolverController() override;

  // Queues a solve of `problem` warm-started from `warm` (null: cold). With `debounce`, the
  // request waits up to debounceMs for a newer one (slider drags); without, it goes now.
  quint64 requestSolve(const OptimalControlProblem& problem, ResultPtr warm, const OcpSolveOptions& options,
                       bool debounce);
  // Starts a payload search, cancelling a running one.
  quint64 requestSearch(SearchKind kind, const OptimalControlProblem& problem,
                        const PayloadSearchOptions& options);
  void cancelSearch();
  void cancelSolve();
  // The maximum-payload box's three figures (PayloadTruth) in a thread of their own,
  // cancelling a running request; `limit`: the direct limit's settings.
  // `known`: the search of problem.costates with these options, already made (it is used, not
  // repeated).
  quint64 requestTruth(const OptimalControlProblem& problem, const PayloadSearchOptions& options,
                       const direct::LimitOptions& limit, SearchResultPtr known = nullptr);
  void cancelTruth();
  quint64 latestTruthId() const { return truthId_; }
  bool truthRunning() const { return truthRunning_; }

  quint64 latestSolveId() const { return solveId_; }
  quint64 latestSearchId() const { return searchId_; }
  bool searchRunning() const { return searchRunning_; }
  SearchKind runningSearchKind() const { return searchKind_; }
  void setDebounceMs(int ms) { debounce_.setInterval(ms); }

 signals:
  // A result is forwarded when it is newer than the last one forwarded.
  void solved(quint64 id, payload::widgets::ResultPtr result, payload::widgets::TrajectoryPtr trajectory);
  void progress(payload::widgets::SolveProgress progress);
  void searchAccepted(quint64 id, payload::widgets::SearchKind kind, payload::widgets::ResultPtr result,
                      payload::widgets::TrajectoryPtr trajectory);
  void searchTried(quint64 id, payload::widgets::SearchKind kind, double mp, bool accepted);
  void searchFinished(quint64 id, payload::widgets::SearchKind kind,
                      payload::widgets::SearchResultPtr result);
  // The latest request's figures (older ones are dropped).
  void truthReady(quint64 id, payload::widgets::TruthPtr truth);

  // Internal: queued into the worker threads.
  void startSolve(payload::widgets::SolveRequestPtr request);
  void startSearch(payload::widgets::SearchRequestPtr request);
  void startTruth(payload::widgets::TruthRequestPtr request);

 protected:
  bool event(QEvent* event) override;

 private:
  void dispatchPending();

  // Held by a worker across each emit to this controller, taken by event() (see there).
  std::mutex postGate_;
  QThread solveThread_, searchThread_, truthThread_;
  SolverWorker* solveWorker_;
  SolverWorker* searchWorker_;
  SolverWorker* truthWorker_;
  std::shared_ptr<std::atomic<bool>> runningTruthCancel_;
  quint64 truthId_ = 0;
  bool truthRunning_ = false;
  QTimer debounce_;
  std::shared_ptr<SolveRequest> pending_;
  std::shared_ptr<std::atomic<bool>> runningSolveCancel_;
  std::shared_ptr<std::atomic<bool>> runningSearchCancel_;
  quint64 solveId_ = 0;
  quint64 shownSolveId_ = 0;  // newest result forwarded; older ones are dropped
  quint64 searchId_ = 0;
  quint64 cancelledSearchId_ = 0;  // the search cancelSearch() stopped: its queued results are dropped
  // A result of search `id` is shown: it is the latest search and not a cancelled one.
  bool shownSearch(quint64 id) const { return id == searchId_ && id != cancelledSearchId_; }
  bool searchRunning_ = false;
  SearchKind searchKind_ = SearchKind::Live;
};

}  // namespace payload::widgets
