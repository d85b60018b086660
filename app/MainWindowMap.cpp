// MainWindow: the payload-map dock (widgets/PayloadMapPanel). The map runs in its own
// background thread (widgets/PayloadMapRunner); here is only wiring: the project it maps, the
// cancel on another project or task, and loading a clicked cell's task into the window.
#include "app/MainWindow.hpp"

#include "widgets/ParameterPanel.hpp"
#include "widgets/PayloadMapPanel.hpp"
#include "widgets/SolverController.hpp"

#include <QDockWidget>
#include <QMenu>
#include <QMenuBar>
#include <QScrollArea>
#include <QStyle>
#include <QSignalBlocker>
#include <QStatusBar>

#include <cmath>

namespace payload::app {

using namespace payload::widgets;

void MainWindow::buildMapUi() {
  mapPanel_ = new PayloadMapPanel;
  mapDock_ = new QDockWidget(tr("Payload map"), this);
  mapDock_->setObjectName(QStringLiteral("mapDock"));
  // Scrolls when the window is too low for the section's controls and the plot together.
  auto* scroll = new QScrollArea;
  scroll->setWidgetResizable(true);
  scroll->setFrameShape(QFrame::NoFrame);
  scroll->setWidget(mapPanel_);
  // As wide as the panel wants (a scroll area alone would ask for little): no horizontal bar.
  scroll->setMinimumWidth(mapPanel_->sizeHint().width() + scroll->style()->pixelMetric(QStyle::PM_ScrollBarExtent) +
                          2 * scroll->frameWidth() + 8);
  mapDock_->setWidget(scroll);
  addDockWidget(Qt::RightDockWidgetArea, mapDock_);
  mapDock_->hide();
  mapPanel_->setProjectSource([this](Project& project, std::shared_ptr<const RobotModel>& model, QString* why) {
    if (!currentProblem(why)) return false;  // validates the panel's settings into project_
    project = project_;
    model = session_.model;
    return model != nullptr;
  });
  connect(mapPanel_, &PayloadMapPanel::cellChosen, this, &MainWindow::loadMapCell);

  QMenu* view = nullptr;
  for (QAction* a : menuBar()->actions())
    if (a->menu() && a->text().remove(QLatin1Char('&')) == tr("View")) view = a->menu();
  if (!view) view = menuBar()->addMenu(tr("&View"));
  QAction* toggle = mapDock_->toggleViewAction();
  toggle->setText(tr("Payload &map"));
  toggle->setShortcut(QKeySequence(Qt::CTRL | Qt::SHIFT | Qt::Key_M));
  view->addAction(toggle);
}

void MainWindow::loadMapCell(const MapRunInfoPtr& run, const MapCell& cell, double mpMax) {
  if (!run || run->spec.model != session_.model) {
    statusBar()->showMessage(tr("That map belongs to the previous project's arm"), 5000);
    return;
  }
  // The map's project becomes the window's with the cell's configuration (rad → the
  // project's degrees, unrounded) as its goal or start; the usual solve runs on it.
  Project p = run->spec.project;
  const bool goal = run->spec.vary == MapVary::Goal;
  (goal ? p.task.qfDegrees : p.task.q0Degrees) = projectUnits(*session_.model, cell.q);
  liveTimer_.stop();
  controller_->cancelSolve();
  controller_->cancelSearch();
  session_.project = p;
  project_ = p;
  {
    const QSignalBlocker block(panel_);
    panel_->setProject(project_, *session_.model);
  }
  clearSearchOverlays();
  setModified(true);
  requestSolve(false, true);
  const QString where = tr("(%1, %2, %3) m")
                            .arg(cell.point.x(), 0, 'f', 3)
                            .arg(cell.point.y(), 0, 'f', 3)
                            .arg(cell.point.z(), 0, 'f', 3);
  statusBar()->showMessage(
      std::isfinite(mpMax)
          ? tr("Loaded the map cell %1 as the %2: its mp_max = %3 kg").arg(where, goal ? tr("goal") : tr("start")).arg(mpMax, 0, 'f', 3)
          : tr("Loaded the map cell %1 as the %2").arg(where, goal ? tr("goal") : tr("start")),
      10000);
}

}  // namespace payload::app
