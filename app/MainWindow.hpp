#pragma once

#include <QMainWindow>

namespace payload::widgets {
class GravityTorquePlot;
}

namespace payload::app {

// The main window of payload-studio. For now: the gravity-torque plot of the paper's arm.
class MainWindow : public QMainWindow {
  Q_OBJECT
 public:
  explicit MainWindow(QWidget* parent = nullptr);

  widgets::GravityTorquePlot* gravityPlot() const { return gravityPlot_; }

 private:
  widgets::GravityTorquePlot* gravityPlot_;
};

}  // namespace payload::app
