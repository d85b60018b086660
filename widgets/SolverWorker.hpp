#pragma once

// The worker object of the solver thread (Qt's worker-object pattern): it lives in a QThread,
// is driven by queued calls, runs core (solveOcp / solveFrom / findMaxPayload) and hands
// results back as immutable values. It never touches a widget.

#include "widgets/SolverTypes.hpp"

#include "core/ocp/OcpSolver.hpp"

#include <QObject>

#include <atomic>
#include <memory>
#include <mutex>

namespace payload::widgets {

struct SolveRequest {
  quint64 id = 0;
  OptimalControlProblem problem;
  ResultPtr warm;           // last good solution (same arm) or null: cold start
  OcpSolveOptions options;  // without cancel/progress (the worker sets them)
  std::shared_ptr<std::atomic<bool>> cancel = std::make_shared<std::atomic<bool>>(false);
};

struct SearchRequest {
  quint64 id = 0;
  SearchKind kind = SearchKind::Live;
  OptimalControlProblem problem;
  PayloadSearchOptions options;  // without callbacks and cancel (the worker sets them)
  std::shared_ptr<std::atomic<bool>> cancel = std::make_shared<std::atomic<bool>>(false);
};

// The three figures of the maximum-payload box: the search with the paper's costates, with
// the exact ones (both direct-seeded, as payload-cli maxpayload), and the direct limit of
// the same problem, which certifies how each search ended (core/direct/SearchEnd).
struct TruthRequest {
  quint64 id = 0;
  OptimalControlProblem problem;
  PayloadSearchOptions options;  // of the project; the formulation is set per search
  direct::LimitOptions limit;
  // The search of problem.costates with these options when it is already made (the live
  // search of the same settings): taken as it is instead of searching again.
  SearchResultPtr known;
  std::shared_ptr<std::atomic<bool>> cancel = std::make_shared<std::atomic<bool>>(false);
};
using TruthRequestPtr = std::shared_ptr<const TruthRequest>;

using SolveRequestPtr = std::shared_ptr<const SolveRequest>;
using SearchRequestPtr = std::shared_ptr<const SearchRequest>;

class SolverWorker : public QObject {
  Q_OBJECT
 public:
  // `postGate` is held across every emit of the signals below (queued to the UI thread); the
  // receiver takes it before Qt reads the event (SolverController::event).
  explicit SolverWorker(std::mutex& postGate, QObject* parent = nullptr);
  std::mutex& postGate() const { return *postGate_; }

 public slots:
  // Solves one request; skipped when already cancelled (superseded before it started).
  void solve(payload::widgets::SolveRequestPtr request);
  void search(payload::widgets::SearchRequestPtr request);
  void truth(payload::widgets::TruthRequestPtr request);

 signals:
  void solved(quint64 id, payload::widgets::ResultPtr result, payload::widgets::TrajectoryPtr trajectory);
  void progress(payload::widgets::SolveProgress progress);
  void searchAccepted(quint64 id, payload::widgets::SearchKind kind, payload::widgets::ResultPtr result,
                      payload::widgets::TrajectoryPtr trajectory);
  void searchTried(quint64 id, payload::widgets::SearchKind kind, double mp, bool accepted);
  void searchFinished(quint64 id, payload::widgets::SearchKind kind,
                      payload::widgets::SearchResultPtr result);
  void truthReady(quint64 id, payload::widgets::TruthPtr truth);

 private:
  std::mutex* postGate_;
};

}  // namespace payload::widgets

Q_DECLARE_METATYPE(payload::widgets::SolveRequestPtr)
Q_DECLARE_METATYPE(payload::widgets::SearchRequestPtr)
Q_DECLARE_METATYPE(payload::widgets::TruthRequestPtr)
