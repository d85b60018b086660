// MainWindow: the trade-off explorer dock (widgets/SweepPanel) and the direct limit overlay.
// Both run their solvers in background threads (widgets/SweepRunner); here is only wiring.
#include "app/MainWindow.hpp"

#include "core/ocp/OptimalControlProblem.hpp"
#include "widgets/ParameterPanel.hpp"
#include "widgets/PayloadMapPanel.hpp"
#include "widgets/SolverController.hpp"
#include "widgets/SweepPanel.hpp"
#include "widgets/SweepRunner.hpp"

#include <QDockWidget>
#include <QListWidget>
#include <QMenu>
#include <QMenuBar>
#include <QProgressBar>
#include <QPushButton>
#include <QSignalBlocker>
#include <QStatusBar>

#include <algorithm>
#include <cmath>

namespace payload::app {

using namespace payload::widgets;

void MainWindow::buildSweepUi(QMenu* run) {
  qRegisterMetaType<LimitRunPtr>();
  sweepPanel_ = new SweepPanel;
  sweepDock_ = new QDockWidget(tr("Trade-off explorer"), this);
  sweepDock_->setObjectName(QStringLiteral("sweepDock"));
  sweepDock_->setWidget(sweepPanel_);
  addDockWidget(Qt::RightDockWidgetArea, sweepDock_);
  sweepDock_->hide();
  sweepPanel_->setProjectSource(
      [this](Project& project, std::shared_ptr<const RobotModel>& model, QString* why) {
        if (!currentProblem(why)) return false;  // validates the panel's settings into project_
        project = project_;
        model = session_.model;
        return model != nullptr;
      });
  connect(sweepPanel_, &SweepPanel::runChosen, this, &MainWindow::loadSweepRun);

  QMenu* view = nullptr;
  for (QAction* a : menuBar()->actions())
    if (a->menu() && a->text().remove(QLatin1Char('&')) == tr("View")) view = a->menu();
  if (!view) view = menuBar()->addMenu(tr("&View"));
  QAction* toggle = sweepDock_->toggleViewAction();
  toggle->setText(tr("&Trade-off explorer (sweep)"));
  toggle->setShortcut(QKeySequence(Qt::CTRL | Qt::SHIFT | Qt::Key_T));
  view->addAction(toggle);

  limitRunner_ = new LimitRunner(this);
  connect(limitRunner_, &LimitRunner::finished, this, &MainWindow::onDirectLimit);
  connect(limitRunner_, &LimitRunner::progress, this, [this](int intervals, int iteration, double mp) {
    if (!limitRunner_->running()) return;
    // Mesh refinement doubles the intervals from 20 up to at most 640: six steps.
    const int step = intervals > 0 ? static_cast<int>(std::lround(std::log2(intervals / 20.0))) : 0;
    limitProgress_->setRange(0, 6);
    limitProgress_->setValue(std::clamp(step, 0, 6));
    limitProgress_->setFormat(
        tr("limit: %1 intervals · it. %2 · mp %3 kg").arg(intervals).arg(iteration).arg(mp, 0, 'f', 3));
  });
  run->addSeparator();
  run->addAction(tr("Compute &direct limit (IPOPT)"), QKeySequence(Qt::CTRL | Qt::SHIFT | Qt::Key_D), this,
                 &MainWindow::computeDirectLimit);
  run->addAction(tr("Cancel direct &limit"), this, &MainWindow::cancelDirectLimit);
}

bool MainWindow::directLimitRunning() const { return limitRunner_ && limitRunner_->running(); }

void MainWindow::computeDirectLimit() {
  if (limitRunner_->running()) {
    statusBar()->showMessage(tr("The direct limit is already being computed"), 3000);
    return;
  }
  QString why;
  const auto problem = currentProblem(&why);
  if (!problem) {
    showError(tr("Settings refused: %1").arg(why));
    return;
  }
  // Warm start from the solution on screen when it is this task's (payload, states, torques).
  if (!limitRunner_->start(*problem, stale_ ? nullptr : shown_, project_.solver.search.timeCap)) return;
  limitFor_ = session_.model;      // a result for another arm (a project opened since) is dropped
  limitProgress_->setRange(0, 0);  // busy until the first iteration is reported
  limitProgress_->setFormat(tr("limit: starting…"));
  limitProgress_->setValue(0);
  limitProgress_->show();
  limitCancel_->show();
  statusBar()->showMessage(tr("Computing the direct limit (IPOPT, mesh refinement)…"));
}

void MainWindow::cancelDirectLimit() {
  if (!limitRunner_ || !limitRunner_->running()) return;
  limitRunner_->cancel();
  limitProgress_->setFormat(tr("limit: cancelling…"));
}

void MainWindow::onDirectLimit(const LimitRunPtr& run) {
  limitProgress_->hide();
  limitCancel_->hide();
  if (limitFor_ != session_.model) {
    // Computed for the arm of a project that has since been closed: not this one's.
    statusBar()->showMessage(tr("A direct limit for the previous project was discarded"), 5000);
    emit directLimitFinished(false, 0.0);
    return;
  }
  const direct::LimitResult& r = run->limit;
  if (r.status == "cancelled") {
    statusBar()->showMessage(tr("Direct limit cancelled after %1 IPOPT iterations, %2 s")
                                 .arg(r.iterations)
                                 .arg(r.time_s, 0, 'f', 1),
                             10000);
    emit directLimitFinished(false, 0.0);
    return;
  }
  if (!run->error.isEmpty() || !run->trajectory) {
    const QString why = run->error.isEmpty() ? QString::fromStdString(r.message) : run->error;
    showError(tr("Direct limit failed: %1").arg(why));
    statusBar()->clearMessage();
    emit directLimitFinished(false, 0.0);
    return;
  }
  const QColor colour = overlayColour(overlayCount_++);
  const QString label = tr("direct limit mp=%1 kg").arg(r.mpLimit, 0, 'f', 3);
  pinned_.push_back({nullptr, run->trajectory, label, colour, false});
  rebuildRunList();
  refreshPlots();
  statusBar()->showMessage(tr("Direct limit: mp_limit = %1 kg (%2, %3 intervals, %4 IPOPT iterations, %5 s)")
                               .arg(r.mpLimit, 0, 'f', 3)
                               .arg(QString::fromStdString(r.status))
                               .arg(r.intervals)
                               .arg(r.iterations)
                               .arg(r.time_s, 0, 'f', 2),
                           15000);
  emit directLimitFinished(true, r.mpLimit);
}

void MainWindow::loadSweepRun(const std::shared_ptr<const SweepPoint>& point) {
  if (!point || !point->outcome.final || !point->trajectory) return;
  if (point->model != session_.model) {
    statusBar()->showMessage(tr("That sweep point belongs to the previous project's arm"), 5000);
    return;
  }
  // The point's project becomes the window's (the swept value applied, payload.mp = mp_max),
  // shown with the search's own solution at mp_max (no re-solve at the edge of feasibility).
  liveTimer_.stop();
  controller_->cancelSolve();
  controller_->cancelSearch();
  session_.project = point->project;
  project_ = point->project;
  {
    const QSignalBlocker block(panel_);
    panel_->setProject(project_, *session_.model);
  }
  onSolved(0, point->outcome.final, point->trajectory);
  mapPanel_->taskChanged(project_);  // another task: a map of the one before is cancelled
  setModified(true);
  panel_->setMaxPayload(point->outcome.mpMax, true, false, tr("(sweep point)"));
  statusBar()->showMessage(
      tr("Loaded the sweep point %1 = %2 (%3 costates): mp_max = %4 kg")
          .arg(QString::fromStdString(point->key))
          .arg(point->value, 0, 'g', 6)
          .arg(QString::fromUtf8(toString(point->formulation).data()))
          .arg(point->outcome.mpMax, 0, 'f', 3),
      10000);
}

}  // namespace payload::app
