// MainWindow: the maximum-payload searches (live and explicit) and the run overlays.
#include "app/MainWindow.hpp"

#include "core/ocp/OptimalControlProblem.hpp"
#include "widgets/ParameterPanel.hpp"
#include "widgets/PathPlot.hpp"
#include "widgets/SolverController.hpp"

#include <QLabel>
#include <QListWidget>
#include <QProgressBar>
#include <QPushButton>
#include <QStatusBar>

#include <cmath>

namespace payload::app {

using namespace payload::widgets;

namespace {

PayloadSearchOptions searchOptions(const Project& p) {
  PayloadSearchOptions o;
  o.mpMin = p.solver.mpMin;
  o.step = p.solver.step;
  o.accuracy = p.solver.payloadAccuracy;
  o.epsilon = p.solver.epsilon;
  o.timeCap = p.solver.searchTimeCap;
  o.solve = solveOptionsFrom(p.solver);
  return o;
}

QString weightsLabel(const OptimalControlProblem& p) {
  auto diag = [](const Eigen::MatrixXd& m) {
    QStringList v;
    for (int i = 0; i < m.rows(); ++i) v << QString::number(m(i, i), 'g', 3);
    return v.join(QLatin1Char(','));
  };
  return QStringLiteral("W1=%1 W2=%2 R=%3").arg(diag(p.W1), diag(p.W2), diag(p.R));
}

}  // namespace

void MainWindow::setLiveMaxPayload(bool on) {
  liveMaxPayload_ = on;
  if (!on) {
    liveTimer_.stop();
    if (controller_->runningSearchKind() == SearchKind::Live) controller_->cancelSearch();
  }
}

void MainWindow::startLiveSearch() {
  if (!liveMaxPayload_) return;
  if (controller_->searchRunning() && controller_->runningSearchKind() == SearchKind::Explicit) return;
  QString why;
  const auto problem = currentProblem(&why);
  if (!problem) return;
  controller_->requestSearch(SearchKind::Live, *problem, searchOptions(project_));
}

void MainWindow::findMaxPayload() {
  QString why;
  const auto problem = currentProblem(&why);
  if (!problem) {
    showError(tr("Settings refused: %1").arg(why));
    return;
  }
  liveTimer_.stop();
  if (!searchRuns_.empty()) {  // a new search replaces the last one's overlays
    searchRuns_.clear();
    runList_->clear();
    overlayCount_ = 0;
    for (const Pinned& p : pinned_) addRunItem(p.label, p.colour);
    overlayCount_ = static_cast<int>(pinned_.size());
  }
  searchPlotTimer_.stop();
  refreshPlots();
  searchStep_ = project_.solver.step;
  searchAccuracy_ = project_.solver.payloadAccuracy;
  searchProgress_->setValue(0);
  searchProgress_->show();
  cancelButton_->show();
  panel_->findMaxButton()->setEnabled(false);
  panel_->setMaxPayloadBusy(tr("mp_max: searching…"));
  controller_->requestSearch(SearchKind::Explicit, *problem, searchOptions(project_));
}

void MainWindow::cancelSearch() { controller_->cancelSearch(); }

void MainWindow::onSearchAccepted(quint64, SearchKind kind, ResultPtr result, TrajectoryPtr trajectory) {
  if (kind != SearchKind::Explicit || !trajectory) return;
  // Each accepted payload's trajectory appears as it is found (the paper's Figs. 3–5).
  const QColor colour = overlayColour(overlayCount_++);
  const QString label = tr("mp = %1 kg").arg(result->problem.mp, 0, 'f', 3);
  searchRuns_.push_back({result, trajectory, label, colour});
  addRunItem(label + tr(" (search)"), colour);
  panel_->setMaxPayloadBusy(tr("mp_max ≥ %1 kg (searching…)").arg(result->problem.mp, 0, 'f', 3));
  if (!searchPlotTimer_.isActive()) searchPlotTimer_.start();  // refreshPlots() soon, once
}

void MainWindow::onSearchTried(quint64, SearchKind kind, double mp, bool accepted) {
  if (kind != SearchKind::Explicit) return;
  if (!accepted) searchStep_ /= 2.0;  // the search halves its step on a failure
  const double done = std::log2(project_.solver.step / searchStep_) /
                      std::max(std::log2(project_.solver.step / searchAccuracy_), 1e-9);
  searchProgress_->setValue(std::clamp(static_cast<int>(1000 * done), 0, 1000));
  statusBar()->showMessage(
      tr("tried mp = %1 kg: %2").arg(mp, 0, 'f', 3).arg(accepted ? tr("accepted") : tr("failed")), 3000);
}

void MainWindow::onSearchFinished(quint64 id, SearchKind kind, SearchResultPtr result) {
  if (searchPlotTimer_.isActive()) {  // the accepted payloads not drawn yet
    searchPlotTimer_.stop();
    refreshPlots();
  }
  emit searchFinished(kind, result);
  if (id != controller_->latestSearchId()) return;  // superseded
  const PayloadSearchResult& r = *result;
  const bool cancelled = r.status == "cancelled";
  if (kind == SearchKind::Explicit) {
    progressLabel_->clear();
    path_->setIterate({});
    searchProgress_->hide();
    cancelButton_->hide();
    panel_->findMaxButton()->setEnabled(true);
    statusBar()->showMessage(cancelled ? tr("Search cancelled after %1 solves").arg(r.solves)
                                       : tr("Search %1: mp_max = %2 kg, %3 solves (%4 failed), %5 s")
                                             .arg(QString::fromStdString(r.status))
                                             .arg(r.mpMax, 0, 'f', 3)
                                             .arg(r.solves)
                                             .arg(r.failedSolves)
                                             .arg(r.time_s, 0, 'f', 2),
                             10000);
  }
  if (cancelled) {
    if (kind == SearchKind::Explicit) panel_->setMaxPayload(r.mpMax, r.found, true, tr("(cancelled)"));
    return;
  }
  panel_->setMaxPayload(r.mpMax, r.found, false,
                        r.status == "found" || r.status == "infeasible"
                            ? QString()
                            : QStringLiteral("(%1)").arg(QString::fromStdString(r.status)));
}

void MainWindow::pinCurrentRun() {
  if (!shown_ || !shownTrajectory_) return;
  const QColor colour = overlayColour(overlayCount_++);
  const QString label =
      tr("mp = %1 kg, %2").arg(shown_->problem.mp, 0, 'f', 2).arg(weightsLabel(shown_->problem));
  pinned_.push_back({shown_, shownTrajectory_, label, colour});
  addRunItem(label, colour);
  refreshPlots();
}

void MainWindow::addRunItem(const QString& label, const QColor& colour) {
  auto* item = new QListWidgetItem(label);
  QPixmap swatch(12, 12);
  swatch.fill(colour);
  item->setIcon(QIcon(swatch));
  runList_->addItem(item);
  runList_->scrollToBottom();
}

void MainWindow::clearOverlays() {
  pinned_.clear();
  searchRuns_.clear();
  runList_->clear();
  overlayCount_ = 0;
  refreshPlots();
}

}  // namespace payload::app
