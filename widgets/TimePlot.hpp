#pragma once

// Common base of the plots: grid, legend whose items toggle their curves, a zoomer (left
// drag; right click zooms out) that also reads values at the cursor, a panner (middle drag),
// a vertical time marker, and replots batched to at most one per ~30 ms. Subclasses build
// their curves from PlotRuns in rebuild().

#include "widgets/PlotRun.hpp"

#include <qwt_plot.h>

#include <QPen>
#include <QTimer>

#include <vector>

class QwtPlotCurve;
class QwtPlotMarker;
class QwtPlotZoomer;
class QwtPlotPanner;
class QwtSeriesDataBase;
template <typename T>
class QwtSeriesData;

namespace payload::widgets {

class TimePlot : public QwtPlot {
  Q_OBJECT
 public:
  // timeAxis: x is time (gets the marker and is synchronised with the other time plots).
  TimePlot(const QString& title, const QString& xTitle, const QString& yTitle, bool timeAxis,
           QWidget* parent = nullptr);

  void setRuns(const PlotRuns& runs);
  const PlotRuns& runs() const { return runs_; }
  bool isTimePlot() const { return timeAxis_; }

  // The curve with this legend title (current run), or null.
  QwtPlotCurve* curve(const QString& title) const;
  std::vector<QwtPlotCurve*> curves() const { return curves_; }
  int replotCount() const { return replots_; }

 public slots:
  void setTime(double t);                         // s, the vertical marker
  void setTimeRange(double lower, double upper);  // s, from another time plot
  void scheduleReplot();                          // batched replot (≤ one per ~30 ms)

 signals:
  void timeRangeChanged(double lower, double upper);

 protected:
  virtual void rebuild(const PlotRuns& runs) = 0;
  // A curve of the current run (legend item) or of an overlay (legend only when `legend`).
  QwtPlotCurve* addCurve(QwtSeriesData<QPointF>* data, const QPen& pen, const QString& title, bool legend,
                         QwtAxisId yAxis = QwtAxis::YLeft);
  void clearCurves();
  // Pen of a current-run curve, greyed when stale.
  QPen currentPen(const QColor& colour, Qt::PenStyle style = Qt::SolidLine, double width = 1.8) const;
  // After new data: autoscale, unless the user has zoomed in.
  virtual void resetZoom();
  QwtPlotZoomer* zoomer() const { return zoomer_; }

 private:
  void doReplot();

  bool timeAxis_;
  PlotRuns runs_;
  std::vector<QwtPlotCurve*> curves_;
  QwtPlotMarker* marker_ = nullptr;
  QwtPlotZoomer* zoomer_ = nullptr;
  QwtPlotPanner* panner_ = nullptr;
  QTimer replotTimer_;
  bool syncing_ = false;
  int replots_ = 0;
};

}  // namespace payload::widgets
