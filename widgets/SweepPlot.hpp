#pragma once

// The trade-off explorer's plot: mp_max (kg) against the swept value, one curve per costate
// formulation, and the direct limit mp_limit — a curve when it changes with the swept key
// (e.g. task.tf), a horizontal line when it was computed once. A click near a point emits
// pointClicked with that point's job index.

#include "core/io/Project.hpp"

#include <qwt_plot.h>

#include <QString>

#include <map>
#include <vector>

class QwtPlotCurve;
class QwtPlotMarker;
class QwtPlotPicker;

namespace payload::widgets {

class SweepPlot : public QwtPlot {
  Q_OBJECT
 public:
  explicit SweepPlot(QWidget* parent = nullptr);

  void clear(const QString& key, bool logScale);
  void addPoint(int job, double value, CostateFormulation formulation, bool found, double mpMax);
  void addLimit(double value, double mpLimit, bool perValue);

  // The job of the point drawn nearest to `pixel` (canvas coordinates), within `radius`
  // pixels; −1 if none. Canvas position of a job's point (for tests).
  int jobNear(const QPoint& pixel, double radius = 12.0) const;
  QPoint pixelOf(int job) const;
  int curvePoints(CostateFormulation formulation) const;
  int limitPoints() const;
  double limitLine() const;  // kg, NaN when none

 signals:
  void pointClicked(int job);

 private:
  struct Pt {
    double value, mp;
    int job;
  };
  void refresh();

  std::map<CostateFormulation, std::vector<Pt>> points_;
  std::vector<std::pair<double, double>> limit_;  // per value
  double limitOnce_;
  QwtPlotCurve* paper_;
  QwtPlotCurve* exact_;
  QwtPlotCurve* limitCurve_;
  QwtPlotMarker* limitMarker_;
  QwtPlotPicker* picker_;
};

}  // namespace payload::widgets
