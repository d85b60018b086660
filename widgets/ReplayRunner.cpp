#include "widgets/ReplayRunner.hpp"

#include "widgets/TsanHandoff.hpp"

#include <QLabel>

#include <chrono>
#include <cmath>

namespace payload::widgets {

ReplayRunner::ReplayRunner(QObject* parent) : QObject(parent), label_(new QLabel) {
  qRegisterMetaType<ReplayPtr>();
  pool_.setMaxThreadCount(1);  // replays run one after the other, never on the UI thread
  idle_.setSingleShot(true);
  idle_.setInterval(400);  // ms of no new solution before a deferred replay runs
  connect(&idle_, &QTimer::timeout, this, &ReplayRunner::start);
  label_->setObjectName(QStringLiteral("replayStatus"));
  label_->setToolTip(
      tr("Open-loop replay: the solved torques U(t) applied to the forward dynamics alone "
         "(CVODE, tight tolerances). Terminal error is Eq. 26 at the replayed X(tf); max deviation "
         "is the largest difference from the BVP's q and q̇ (a check of the BVP's accuracy)."));
}

ReplayRunner::~ReplayRunner() {
  latest_->store(0);
  if (running_) running_->store(true);
  pool_.waitForDone();  // a running replay stops at its next CVODE step
}

void ReplayRunner::request(ResultPtr result, TrajectoryPtr trajectory) {
  if (!result || !result->converged()) return;
  result_ = std::move(result);
  trajectory_ = std::move(trajectory);
  latest_->store(++pendingId_);  // supersedes a queued or running replay
  if (running_) running_->store(true);
  const bool cheap = costRatio_ >= 0.0 && costRatio_ <= budget_;
  label_->setStyleSheet(QStringLiteral("color: #888;"));
  if (costRatio_ < 0.0 || cheap) {
    idle_.stop();
    start();
  } else {
    label_->setText(tr("replay: waiting for the sliders to rest…"));
    idle_.start();  // restarted by every new solution
  }
}

void ReplayRunner::start() {
  if (!result_) return;
  const quint64 id = pendingId_;
  label_->setText(tr("replay: running…"));
  auto figures = std::make_shared<ReplayFigures>();
  figures->result = result_;
  figures->trajectory = trajectory_;
  auto latest = latest_;
  if (running_) running_->store(true);
  auto cancel = std::make_shared<std::atomic<bool>>(false);
  running_ = cancel;
  tsanRelease(figures.get());  // QThreadPool::start hands the task over under its QMutex
  pool_.start([this, id, figures, latest, cancel] {
    tsanAcquire(figures.get());
    if (latest->load() != id) return;  // superseded before it started
    const auto begin = std::chrono::steady_clock::now();
    sim::ReplayOptions options;
    options.cancel = cancel.get();
    options.amplificationSegments = sim::kAmplificationSegments;  // why it needs feedback, when it does
    figures->replay = sim::replayOpenLoop(*figures->result, options);
    figures->time_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - begin).count();
    if (latest->load() != id) return;
    tsanRelease(figures.get());  // invokeMethod, queued to the UI thread (postEvent)
    QMetaObject::invokeMethod(
        this,
        [this, id, figures] {
          tsanAcquire(figures.get());
          finished(id, figures);
        },
        Qt::QueuedConnection);
  });
}

void ReplayRunner::finished(quint64 id, ReplayPtr figures) {
  if (id != pendingId_) return;  // a newer solution is on screen
  doneId_ = id;
  last_ = figures;
  const double solve = figures->result->time_s;
  costRatio_ = solve > 0.0 ? figures->time_s / solve : 1.0;
  label_->setText(describe(*figures));
  label_->setStyleSheet(figures->replay.ok ? QString() : QStringLiteral("color: #b00000;"));
  emit replayed(figures);
}

QString ReplayRunner::describe(const ReplayFigures& f) {
  const sim::ReplayResult& r = f.replay;
  if (!r.ok) return tr("replay failed: %1").arg(QString::fromStdString(r.message));
  // Within kOpenLoopTolerance (core/ocp/OpenLoopTolerance.hpp) the torques alone take the
  // arm along the motion; beyond it a controller has to.
  // The amplification says why: a state error at t = 0 grows up to that factor by tf.
  const QString verdict = r.followsOpenLoop()              ? tr("follows open loop")
                          : std::isfinite(r.amplification) ? tr("needs feedback (errors grow ×%1)").arg(r.amplification, 0, 'g', 2)
                                                           : tr("needs feedback");
  return tr("replay: error %1 · Δq %2 rad, Δq̇ %3 rad/s · %4 · %5 switches · %6 ms")
      .arg(r.terminalError, 0, 'g', 3)
      .arg(r.maxDeviationQ, 0, 'g', 3)
      .arg(r.maxDeviationQd, 0, 'g', 3)
      .arg(verdict)
      .arg(r.switches)
      .arg(f.time_s * 1e3, 0, 'f', 1);
}

}  // namespace payload::widgets
