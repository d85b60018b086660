#include "widgets/CostatePlot.hpp"

#include "widgets/TrajectorySeries.hpp"

namespace payload::widgets {

CostatePlot::CostatePlot(QWidget* parent)
    : TimePlot(tr("Costates λ1, λ2"), tr("t (s)"), tr("λ"), true, parent) {}

void CostatePlot::rebuild(const PlotRuns& runs) {
  if (!runs.current) return;
  const int n = static_cast<int>(runs.current->q.rows());
  for (int i = 0; i < n; ++i) {
    addCurve(new TrajectorySeries(runs.current, rowOf(&Trajectory::lambda, i)),
             currentPen(jointColour(i), Qt::DashLine, 1.4), QStringLiteral("λ1,%1").arg(i + 1), true);
    addCurve(new TrajectorySeries(runs.current, rowOf(&Trajectory::lambda, n + i)),
             currentPen(jointColour(i)), QStringLiteral("λ2,%1").arg(i + 1), true);
  }
}

}  // namespace payload::widgets
