#pragma once

// The open-loop replay check on screen: core's sim::replayOpenLoop (CVODE, the solved U(t)
// applied to the forward dynamics alone) run off the UI thread for the solution on screen,
// its figures in a status label and its q̇(t) handed to the velocity plot (dashed).
// Scheduling: right after each solution while a replay costs ≤ 20 % of that solution's solve
// time, otherwise once the solutions have come to rest for idleMs (a slider drag brings a
// solution every few tens of ms; replaying each would double the work). A newer solution
// supersedes a pending or running replay (its result is dropped).

#include "core/sim/OpenLoopReplay.hpp"
#include "widgets/SolverTypes.hpp"

#include <QObject>
#include <QThreadPool>
#include <QTimer>

#include <atomic>
#include <memory>

class QLabel;

namespace payload::widgets {

struct ReplayFigures {
  ResultPtr result;          // the solution replayed
  TrajectoryPtr trajectory;  // its sampled trajectory as plotted (to match the plot's run)
  sim::ReplayResult replay;  // core's figures
  double time_s = 0.0;       // s, wall time of the replay
};
using ReplayPtr = std::shared_ptr<const ReplayFigures>;

class ReplayRunner : public QObject {
  Q_OBJECT
 public:
  explicit ReplayRunner(QObject* parent = nullptr);
  ~ReplayRunner() override;

  // The solution now on screen (converged). Schedules its replay.
  void request(ResultPtr result, TrajectoryPtr trajectory);
  void setIdleMs(int ms) { idle_.setInterval(ms); }
  void setCostBudget(double fraction) { budget_ = fraction; }  // of a solve's time; 0: always idle

  QLabel* label() const { return label_; }
  ReplayPtr last() const { return last_; }
  bool pending() const { return pendingId_ != doneId_; }
  double lastCostRatio() const { return costRatio_; }  // replay time / solve time, last replay

  // The label's text for these figures (also what tests compare with).
  static QString describe(const ReplayFigures& figures);

 signals:
  void replayed(payload::widgets::ReplayPtr figures);

 private:
  void start();
  void finished(quint64 id, ReplayPtr figures);

  QThreadPool pool_;
  QTimer idle_;
  QLabel* label_;
  ResultPtr result_;
  TrajectoryPtr trajectory_;
  quint64 pendingId_ = 0, doneId_ = 0;
  std::shared_ptr<std::atomic<quint64>> latest_ = std::make_shared<std::atomic<quint64>>(0);
  // The cancel flag of the replay last started: set when a newer solution or the window's
  // close supersedes it, so a long replay stops instead of running to its step cap.
  std::shared_ptr<std::atomic<bool>> running_;
  ReplayPtr last_;
  double costRatio_ = -1.0;  // unknown until the first replay
  double budget_ = 0.2;
};

}  // namespace payload::widgets

Q_DECLARE_METATYPE(payload::widgets::ReplayPtr)
