#include "widgets/TimePlot.hpp"

#include <qwt_legend.h>
#include <qwt_legend_label.h>
#include <qwt_plot_canvas.h>
#include <qwt_plot_curve.h>
#include <qwt_plot_grid.h>
#include <qwt_plot_marker.h>
#include <qwt_plot_panner.h>
#include <qwt_plot_zoomer.h>
#include <qwt_scale_widget.h>
#include <qwt_text.h>

namespace payload::widgets {

TimePlot::TimePlot(const QString& title, const QString& xTitle, const QString& yTitle, bool timeAxis,
                   QWidget* parent)
    : QwtPlot(parent), timeAxis_(timeAxis) {
  setAutoReplot(false);
  QwtText t(title);
  QFont f = t.font();
  f.setPointSizeF(f.pointSizeF() * 0.95);
  f.setBold(true);
  t.setFont(f);
  setTitle(t);
  setAxisTitle(QwtAxis::XBottom, xTitle);
  setAxisTitle(QwtAxis::YLeft, yTitle);
  setCanvasBackground(Qt::white);
  setMinimumSize(260, 200);

  auto* grid = new QwtPlotGrid;
  grid->setMajorPen(QColor(220, 220, 220), 0.0, Qt::DotLine);
  grid->attach(this);

  auto* legend = new QwtLegend;
  legend->setDefaultItemMode(QwtLegendData::Checkable);
  insertLegend(legend, QwtPlot::BottomLegend);
  connect(legend, &QwtLegend::checked, this, [this](const QVariant& info, bool on, int) {
    if (QwtPlotItem* item = infoToItem(info)) {
      item->setVisible(on);
      scheduleReplot();
    }
  });

  zoomer_ = new QwtPlotZoomer(canvas());
  zoomer_->setTrackerMode(QwtPicker::AlwaysOn);
  zoomer_->setRubberBandPen(QPen(Qt::darkGray, 1, Qt::DashLine));
  zoomer_->setTrackerPen(QPen(Qt::black));
  panner_ = new QwtPlotPanner(canvas());
  panner_->setMouseButton(Qt::MiddleButton);

  if (timeAxis_) {
    marker_ = new QwtPlotMarker;
    marker_->setLineStyle(QwtPlotMarker::VLine);
    marker_->setLinePen(QColor(80, 80, 80), 1.0, Qt::DashDotLine);
    marker_->setXValue(0.0);
    marker_->setZ(50);
    marker_->attach(this);
    connect(axisWidget(QwtAxis::XBottom), &QwtScaleWidget::scaleDivChanged, this, [this] {
      if (syncing_) return;
      const QwtInterval i = axisInterval(QwtAxis::XBottom);
      emit timeRangeChanged(i.minValue(), i.maxValue());
    });
  }

  replotTimer_.setSingleShot(true);
  replotTimer_.setInterval(30);  // ms
  connect(&replotTimer_, &QTimer::timeout, this, &TimePlot::doReplot);
}

void TimePlot::setRuns(const PlotRuns& runs) {
  runs_ = runs;
  clearCurves();
  rebuild(runs_);
  resetZoom();
  scheduleReplot();
}

QwtPlotCurve* TimePlot::curve(const QString& title) const {
  for (QwtPlotCurve* c : curves_)
    if (c->title().text() == title) return c;
  return nullptr;
}

void TimePlot::setTime(double t) {
  if (!marker_) return;
  marker_->setXValue(t);
  scheduleReplot();
}

void TimePlot::setTimeRange(double lower, double upper) {
  if (!timeAxis_) return;
  const QwtInterval i = axisInterval(QwtAxis::XBottom);
  if (i.minValue() == lower && i.maxValue() == upper) return;
  syncing_ = true;
  setAxisScale(QwtAxis::XBottom, lower, upper);
  syncing_ = false;
  scheduleReplot();
}

void TimePlot::scheduleReplot() {
  if (!replotTimer_.isActive()) replotTimer_.start();
}

void TimePlot::doReplot() {
  ++replots_;
  replot();
}

QwtPlotCurve* TimePlot::addCurve(QwtSeriesData<QPointF>* data, const QPen& pen, const QString& title,
                                 bool legend, QwtAxisId yAxis) {
  auto* c = new QwtPlotCurve(title);
  c->setData(data);
  c->setPen(pen);
  c->setRenderHint(QwtPlotItem::RenderAntialiased, true);
  c->setItemAttribute(QwtPlotItem::Legend, legend);
  c->setYAxis(yAxis);
  c->attach(this);
  curves_.push_back(c);
  if (legend) {
    if (auto* l = qobject_cast<QwtLegend*>(this->legend()))
      if (auto* label = qobject_cast<QwtLegendLabel*>(l->legendWidget(itemToInfo(c))))
        label->setChecked(true);
  }
  return c;
}

void TimePlot::clearCurves() {
  for (QwtPlotCurve* c : curves_) {
    c->detach();
    delete c;
  }
  curves_.clear();
}

QPen TimePlot::currentPen(const QColor& colour, Qt::PenStyle style, double width) const {
  QPen pen(runs_.stale ? staleColour(colour) : colour, width, style);
  return pen;
}

void TimePlot::resetZoom() {
  if (zoomer_->zoomRectIndex() != 0) return;  // keep the user's zoom
  setAxisAutoScale(QwtAxis::XBottom, true);
  setAxisAutoScale(QwtAxis::YLeft, true);
  setAxisAutoScale(QwtAxis::YRight, true);
  updateAxes();
  zoomer_->setZoomBase(false);
}

}  // namespace payload::widgets
