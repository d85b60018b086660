#pragma once

// The payload point's path in the arm's plane (x–z for the two-link arm), with the arm
// drawn at the start and the end (and at the scrubber's time), the reachable workspace
// outline, the overlays' paths and, while a solve runs, the iterate's path.

#include "widgets/TimePlot.hpp"

#include <Eigen/Core>

#include <memory>

namespace payload::widgets {

class ArmGeometry;

class PathPlot : public TimePlot {
  Q_OBJECT
 public:
  explicit PathPlot(QWidget* parent = nullptr);
  void setArm(std::shared_ptr<const ArmGeometry> arm, const Eigen::VectorXd& q0, const Eigen::VectorXd& qf);
  // The iterate of a running solve (m, world), or empty to hide it.
  void setIterate(const Eigen::Matrix3Xd& payload);
  void setArmTime(double t);  // s: the arm drawn at this instant of the current run

 protected:
  void rebuild(const PlotRuns& runs) override;
  void resizeEvent(QResizeEvent* event) override;
  void resetZoom() override;

 private:
  void updateFixedItems();
  void fitEqualAspect();  // x and z in the same scale, everything in view
  std::shared_ptr<const ArmGeometry> arm_;
  Eigen::VectorXd q0_, qf_;
  std::vector<QwtPlotCurve*> fixed_;  // workspace and arm at start/end
  QwtPlotCurve* iterate_ = nullptr;
  QwtPlotCurve* armNow_ = nullptr;
  double armTime_ = 0.0;
};

}  // namespace payload::widgets
