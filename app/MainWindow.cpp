#include "app/MainWindow.hpp"

#include "core/Version.hpp"
#include "core/model/PlanarTwoLink.hpp"
#include "widgets/GravityTorquePlot.hpp"

#include <QApplication>
#include <QKeySequence>
#include <QMenuBar>
#include <QStatusBar>

namespace payload::app {

MainWindow::MainWindow(QWidget* parent) : QMainWindow(parent) {
  setWindowTitle(tr("Payload Studio %1").arg(QString::fromLatin1(versionString())));
  gravityPlot_ = new widgets::GravityTorquePlot(this);
  setCentralWidget(gravityPlot_);

  auto* fileMenu = menuBar()->addMenu(tr("&File"));
  fileMenu->addAction(tr("&Quit"), QKeySequence::Quit, qApp, &QApplication::quit);

  // The paper's Table 1 arm with the elbow at −60°, no payload.
  const PlanarTwoLinkParameters arm;
  gravityPlot_->setSweep(planarTwoLinkGravitySweep(arm, -60.0, 0.0, -180.0, 180.0, 361));
  statusBar()->showMessage(tr("Two-link arm of Korayem & Nikoobin (2009), Table 1: q2 = −60°, mp = 0 kg"));
  resize(900, 600);
}

}  // namespace payload::app
