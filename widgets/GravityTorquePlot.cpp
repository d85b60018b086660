#include "widgets/GravityTorquePlot.hpp"

#include "core/model/PlanarTwoLink.hpp"

#include <qwt_legend.h>
#include <qwt_plot_curve.h>
#include <qwt_plot_grid.h>
#include <qwt_text.h>

#include <QPen>

namespace payload::widgets {

namespace {
QwtPlotCurve* makeCurve(const QString& title, const QColor& colour, QwtPlot* plot) {
  auto* curve = new QwtPlotCurve(title);
  curve->setPen(QPen(colour, 2.0));
  curve->setRenderHint(QwtPlotItem::RenderAntialiased);
  curve->attach(plot);
  return curve;
}
}  // namespace

GravityTorquePlot::GravityTorquePlot(QWidget* parent) : QwtPlot(parent) {
  setTitle(tr("Gravity torque of the two-link arm"));
  setAxisTitle(QwtAxis::XBottom, tr("q1 [deg]"));
  setAxisTitle(QwtAxis::YLeft, tr("G(q) [N·m]"));
  setCanvasBackground(Qt::white);
  insertLegend(new QwtLegend(), QwtPlot::BottomLegend);
  auto* grid = new QwtPlotGrid();
  grid->setMajorPen(QPen(QColor(220, 220, 220), 0.0));
  grid->attach(this);
  curveG1_ = makeCurve(tr("G1 (joint 1)"), QColor(31, 119, 180), this);
  curveG2_ = makeCurve(tr("G2 (joint 2)"), QColor(214, 39, 40), this);
}

void GravityTorquePlot::setSweep(const GravitySweep& sweep) {
  // setSamples copies into Qwt's own point storage once per new sweep, not per frame.
  const int n = static_cast<int>(sweep.q1Degrees.size());
  curveG1_->setSamples(sweep.q1Degrees.data(), sweep.G1.data(), n);
  curveG2_->setSamples(sweep.q1Degrees.data(), sweep.G2.data(), n);
  replot();
}

}  // namespace payload::widgets
