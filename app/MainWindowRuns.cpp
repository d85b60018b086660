// MainWindow: the maximum-payload searches (live and explicit) and the run overlays.
#include "app/MainWindow.hpp"

#include "core/io/ProjectOptions.hpp"
#include "core/ocp/OptimalControlProblem.hpp"
#include "widgets/ParameterPanel.hpp"
#include "widgets/PathPlot.hpp"
#include "widgets/SolverController.hpp"
#include "widgets/SolverWorker.hpp"

#include <QLabel>
#include <QListWidget>
#include <QProgressBar>
#include <QPushButton>
#include <QStatusBar>

#include <nlohmann/json.hpp>

#include <algorithm>
#include <cmath>
#include <map>

namespace payload::app {

using namespace payload::widgets;

namespace {

// A project value as a label shows it: numbers to 3 digits, arrays joined by commas.
// digits = 12: a canonical form for comparing (0.0 and [0, 0] are the same W1).
QString shortValue(const nlohmann::json& v, int digits = 3) {
  if (v.is_number()) return QString::number(v.get<double>(), 'g', digits);
  if (v.is_string()) return QString::fromStdString(v.get<std::string>());
  if (v.is_boolean()) return v.get<bool>() ? QStringLiteral("on") : QStringLiteral("off");
  if (v.is_array()) {
    QStringList parts;
    bool same = !v.empty();
    for (const auto& e : v) {
      parts << shortValue(e, digits);
      same = same && e == v.front();
    }
    return same && v.size() > 1 ? parts.front() : parts.join(QLatin1Char(','));  // W2=0.05 for 0.05·I
  }
  return QString::fromStdString(v.dump());
}

// "section.key" → value of every leaf two levels down (the project file's keys).
std::map<std::string, nlohmann::json> projectKeys(const Project& p) {
  std::map<std::string, nlohmann::json> out;
  const nlohmann::json j = nlohmann::json::parse(projectToJson(p));
  for (const auto& [section, body] : j.items()) {
    if (!body.is_object()) continue;
    for (const auto& [key, value] : body.items()) out[section + "." + key] = value;
  }
  return out;
}

// Which overlays of `count` accepted payloads are drawn: at most `keep`, evenly spread,
// always the last (the highest payload, mp_max).
std::vector<int> thinnedIndices(int count, int keep) {
  std::vector<int> out;
  if (count <= keep) {
    for (int i = 0; i < count; ++i) out.push_back(i);
    return out;
  }
  for (int k = 0; k < keep; ++k)
    out.push_back(static_cast<int>(std::lround(static_cast<double>(k) * (count - 1) / (keep - 1))));
  out.erase(std::unique(out.begin(), out.end()), out.end());
  return out;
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
  QString why;
  const auto problem = currentProblem(&why);
  if (!problem || (controller_->searchRunning() && controller_->runningSearchKind() == SearchKind::Explicit)) {
    requestTruth();
    return;
  }
  // The three figures once this search is done (onSearchFinished), with its result as the
  // figure of the project's formulation.
  truthAfterLive_ = problemGeneration_;
  controller_->requestSearch(SearchKind::Live, *problem, payloadSearchOptionsFrom(project_.solver));
}

void MainWindow::requestTruth(widgets::SearchResultPtr known) {
  QString why;
  const auto problem = currentProblem(&why);
  if (!problem) return;
  truth_.reset();
  panel_->limitMotionButton()->setEnabled(false);
  for (int c = 0; c < 3; ++c)
    panel_->setTruth(c, tr("…"), tr("computing"), tr("Computed in the background after every change"));
  // The direct limit as payload-cli maxpayload --certify runs it: from 40 intervals, at most
  // 160, two minutes.
  direct::LimitOptions limit;
  limit.intervals = 40;
  limit.maxIntervals = 160;
  limit.timeCap = std::min(120.0, project_.solver.search.timeCap);
  controller_->requestTruth(*problem, payloadSearchOptionsFrom(project_.solver), limit, std::move(known));
}

void MainWindow::onTruth(quint64, TruthPtr truth) {
  truth_ = truth;
  const PayloadSearchResult* searches[2] = {&truth->paper, &truth->exact};
  for (int c = 0; c < 2; ++c) {
    const PayloadSearchResult& r = *searches[c];
    if (!r.found) {
      panel_->setTruth(c, tr("none"),
                       r.status == "infeasible" ? tr("infeasible") : QString::fromStdString(r.status),
                       QString::fromStdString(r.message));
      continue;
    }
    QString tip = searchEndMeaning(r.searchEnd);
    if (!r.searchEndEvidence.empty())
      tip += QStringLiteral("\n\n") + QString::fromStdString(r.searchEndEvidence);
    panel_->setTruth(c, tr("%1 kg").arg(r.mpMax, 0, 'f', 2), searchEndWords(r.searchEnd), tip);
  }
  if (truth->hasLimit) {
    const direct::LimitResult& l = truth->limit;
    const bool converged = l.status == "converged";
    panel_->setTruth(
        2, tr("%1 kg").arg(l.mpLimit, 0, 'f', 2), converged ? tr("the capacity") : tr("not converged"),
        tr("The direct method's limit (%1 intervals, %2): the largest payload any motion obeying the "
           "dynamics, the end conditions and the motor bounds can carry, up to the discretisation. "
           "It does not enforce the URDF's joint ranges unless their box is on.")
            .arg(l.intervals)
            .arg(QString::fromStdString(l.status)));
  } else {
    panel_->setTruth(2, tr("none"), QString::fromStdString(truth->limit.status),
                     QString::fromStdString(truth->limit.message));
  }
  panel_->limitMotionButton()->setEnabled(truth->limitTrajectory != nullptr);
  emit payloadTruthShown(truth);
}

void MainWindow::showLimitMotion() {
  if (!truth_ || !truth_->limitTrajectory) return;
  const QString label = tr("direct limit mp=%1 kg").arg(truth_->limit.mpLimit, 0, 'f', 3);
  for (const Pinned& p : pinned_)
    if (p.trajectory == truth_->limitTrajectory) return;  // already shown
  const QColor colour = overlayColour(overlayCount_++);
  pinned_.push_back({nullptr, truth_->limitTrajectory, label, colour, false});
  rebuildRunList();
  refreshPlots();
}

void MainWindow::findMaxPayload() {
  QString why;
  const auto problem = currentProblem(&why);
  if (!problem) {
    showError(tr("Settings refused: %1").arg(why));
    return;
  }
  liveTimer_.stop();
  clearSearchOverlays();  // a new search replaces the last one's overlays
  searchStep_ = project_.solver.search.step;
  searchAccuracy_ = project_.solver.search.accuracy;
  searchProgress_->setValue(0);
  searchProgress_->show();
  cancelButton_->show();
  panel_->findMaxButton()->setEnabled(false);
  panel_->setMaxPayloadBusy(tr("mp_max: searching…"));
  controller_->requestSearch(SearchKind::Explicit, *problem, payloadSearchOptionsFrom(project_.solver));
  requestTruth();  // the box's three figures too (the live search's timer was stopped)
}

void MainWindow::cancelSearch() { controller_->cancelSearch(); }

void MainWindow::onSearchAccepted(quint64, SearchKind kind, ResultPtr result, TrajectoryPtr trajectory) {
  if (kind != SearchKind::Explicit || !trajectory) return;
  // Each accepted payload's trajectory appears as it is found (the paper's Figs. 3–5),
  // faded; at most kSearchOverlaysShown of them, evenly spread, are drawn.
  QColor colour = overlayColour(overlayCount_++);
  colour.setAlpha(140);
  const QString label = tr("search mp = %1 kg").arg(result->problem.mp, 0, 'f', 3);
  searchAll_.push_back({result, trajectory, label, colour});
  searchRuns_.clear();
  for (int i : thinnedIndices(static_cast<int>(searchAll_.size()), kSearchOverlaysShown))
    searchRuns_.push_back(searchAll_[static_cast<size_t>(i)]);
  rebuildRunList();
  panel_->setMaxPayloadBusy(tr("mp_max ≥ %1 kg (searching…)").arg(result->problem.mp, 0, 'f', 3));
  if (!searchPlotTimer_.isActive()) searchPlotTimer_.start();  // refreshPlots() soon, once
}

void MainWindow::onSearchTried(quint64, SearchKind kind, double mp, bool accepted) {
  if (kind != SearchKind::Explicit) return;
  if (!accepted) searchStep_ /= 2.0;  // the search halves its step on a failure
  const double done = std::log2(project_.solver.search.step / searchStep_) /
                      std::max(std::log2(project_.solver.search.step / searchAccuracy_), 1e-9);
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
  if (kind == SearchKind::Live && truthAfterLive_ >= 0) {
    // The settings have not changed since this search started: its result stands for the
    // project's formulation in the box, and the other two figures are computed now.
    const bool current = truthAfterLive_ == problemGeneration_ && !cancelled;
    truthAfterLive_ = -1;
    if (current) requestTruth(result);
  }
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

QString MainWindow::runLabel(const Project& project, double mp) const {
  QStringList parts;
  parts << QString::fromUtf8(toString(project.solver.costates).data());
  parts << tr("tf %1 s").arg(project.task.tf, 0, 'f', 2);
  parts << tr("mp %1 kg").arg(mp, 0, 'f', 2);
  // The keys changed from the project as opened (formulation, tf and mp are said above).
  QStringList changed;
  try {
    const auto before = projectKeys(session_.project);
    for (const auto& [key, value] : projectKeys(project)) {
      if (key == "payload.mp" || key == "task.tf" || key == "solver.costates") continue;
      const auto it = before.find(key);
      if (it != before.end() && shortValue(it->second, 12) == shortValue(value, 12)) continue;
      QString name = QString::fromStdString(key);
      if (name.startsWith(QLatin1String("weights."))) name = name.mid(8);  // W2=0.05
      changed << QStringLiteral("%1=%2").arg(name, shortValue(value));
    }
  } catch (const std::exception&) {
    // Not a project the file format writes: the label without the keys.
  }
  if (changed.size() > 3) {
    const int more = static_cast<int>(changed.size()) - 3;
    changed = changed.mid(0, 3);
    changed << tr("+%1 more").arg(more);
  }
  parts += changed;
  return parts.join(QStringLiteral(" · "));
}

void MainWindow::pinCurrentRun() {
  if (!shown_ || !shownTrajectory_) return;
  const QColor colour = overlayColour(overlayCount_++);
  const QString label = runLabel(project_, shown_->problem.mp);
  pinned_.push_back({shown_, shownTrajectory_, label, colour});
  rebuildRunList();
  refreshPlots();
}

void MainWindow::addRunItem(const QString& label, const QColor& colour) {
  auto* item = new QListWidgetItem(label);
  item->setToolTip(label);
  QPixmap swatch(12, 12);
  swatch.fill(colour);
  item->setIcon(QIcon(swatch));
  runList_->addItem(item);
  runList_->scrollToBottom();
}

void MainWindow::rebuildRunList() {
  runList_->clear();
  for (const Pinned& p : pinned_) addRunItem(p.label, p.colour);
  for (const Pinned& p : searchRuns_) addRunItem(p.label, p.colour);
  if (searchAll_.size() > searchRuns_.size())
    runList_->addItem(
        tr("(%1 of the search's %2 accepted payloads drawn)").arg(searchRuns_.size()).arg(searchAll_.size()));
}

void MainWindow::clearSearchOverlays() {
  searchPlotTimer_.stop();
  const bool had = !searchAll_.empty();
  searchAll_.clear();
  searchRuns_.clear();
  overlayCount_ = static_cast<int>(pinned_.size());
  if (!had) return;
  rebuildRunList();
  refreshPlots();
}

void MainWindow::clearOverlays() {
  pinned_.clear();
  searchAll_.clear();
  searchRuns_.clear();
  runList_->clear();
  overlayCount_ = 0;
  refreshPlots();
}

}  // namespace payload::app
