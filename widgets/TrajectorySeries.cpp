#include "widgets/TrajectorySeries.hpp"

#include <algorithm>
#include <cmath>

namespace payload::widgets {

QColor jointColour(int joint) {
  static const QColor colours[] = {QColor(31, 119, 180),  QColor(214, 39, 40),  QColor(44, 160, 44),
                                   QColor(148, 103, 189), QColor(255, 127, 14), QColor(23, 190, 207)};
  return colours[joint % 6];
}

QColor overlayColour(int index) {
  static const QColor colours[] = {QColor(255, 127, 14), QColor(44, 160, 44),   QColor(148, 103, 189),
                                   QColor(140, 86, 75),  QColor(227, 119, 194), QColor(127, 127, 127),
                                   QColor(188, 189, 34), QColor(23, 190, 207)};
  return colours[index % 8];
}

QColor staleColour(const QColor& c) {
  const int g = qGray(c.rgb());
  return QColor((g + 2 * 190) / 3, (g + 2 * 190) / 3, (g + 2 * 190) / 3);
}

TrajectorySeries::TrajectorySeries(TrajectoryPtr trajectory, Accessor y, Accessor x)
    : trajectory_(std::move(trajectory)), x_(std::move(x)), y_(std::move(y)) {
  double x0 = INFINITY, x1 = -INFINITY, y0 = INFINITY, y1 = -INFINITY;
  for (size_t i = 0; i < size(); ++i) {
    const QPointF p = sample(i);
    if (!std::isfinite(p.x()) || !std::isfinite(p.y())) continue;
    x0 = std::min(x0, p.x());
    x1 = std::max(x1, p.x());
    y0 = std::min(y0, p.y());
    y1 = std::max(y1, p.y());
  }
  bounds_ = x0 <= x1 ? QRectF(QPointF(x0, y0), QPointF(x1, y1)) : QRectF(0, 0, -1, -1);
}

size_t TrajectorySeries::size() const { return trajectory_ ? static_cast<size_t>(trajectory_->t.size()) : 0; }

QPointF TrajectorySeries::sample(size_t i) const {
  const auto k = static_cast<Eigen::Index>(i);
  const double x = x_ ? x_(*trajectory_, k) : trajectory_->t(k);
  return {x, y_(*trajectory_, k)};
}

QRectF TrajectorySeries::boundingRect() const { return bounds_; }

TrajectorySeries::Accessor rowOf(const Eigen::MatrixXd Trajectory::*matrix, int row, double scale) {
  return [matrix, row, scale](const Trajectory& t, Eigen::Index i) { return scale * (t.*matrix)(row, i); };
}

}  // namespace payload::widgets
