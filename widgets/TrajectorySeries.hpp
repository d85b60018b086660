#pragma once

// Qwt curve data read straight from a shared Trajectory (no copy into the widget): sample i
// is (t_i, row r of one of its matrices), or a pair of rows for the x–z path.

#include "widgets/PlotRun.hpp"

#include <qwt_series_data.h>

#include <functional>

namespace payload::widgets {

class TrajectorySeries : public QwtSeriesData<QPointF> {
 public:
  // value(trajectory, i) for sample i; x is t_i unless `x` is given.
  using Accessor = std::function<double(const Trajectory&, Eigen::Index)>;
  TrajectorySeries(TrajectoryPtr trajectory, Accessor y, Accessor x = {});

  size_t size() const override;
  QPointF sample(size_t i) const override;
  QRectF boundingRect() const override;

 private:
  TrajectoryPtr trajectory_;
  Accessor x_, y_;
  QRectF bounds_;
};

// Accessors of common rows.
TrajectorySeries::Accessor rowOf(const Eigen::MatrixXd Trajectory::*matrix, int row, double scale = 1.0);

}  // namespace payload::widgets
