#pragma once

// Gravity torque G(q) of the two-link arm against q1: the skeleton's plot, fed by core.

#include <qwt_plot.h>

class QwtPlotCurve;

namespace payload {
struct GravitySweep;
}

namespace payload::widgets {

class GravityTorquePlot : public QwtPlot {
  Q_OBJECT
 public:
  explicit GravityTorquePlot(QWidget* parent = nullptr);

  void setSweep(const GravitySweep& sweep);

  const QwtPlotCurve* curveG1() const { return curveG1_; }
  const QwtPlotCurve* curveG2() const { return curveG2_; }

 private:
  QwtPlotCurve* curveG1_;
  QwtPlotCurve* curveG2_;
};

}  // namespace payload::widgets
