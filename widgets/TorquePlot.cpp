#include "widgets/TorquePlot.hpp"

#include "widgets/TrajectorySeries.hpp"

namespace payload::widgets {

TorquePlot::TorquePlot(QWidget* parent)
    : TimePlot(tr("Joint torques and motor limits (Eq. 24)"), tr("t (s)"), tr("torque (N·m)"), true, parent) {
}

void TorquePlot::rebuild(const PlotRuns& runs) {
  for (const PlotRun& o : runs.overlays) {
    const int n = static_cast<int>(o.trajectory->U.rows());
    for (int i = 0; i < n; ++i) {
      const Qt::PenStyle style = i == 0 ? Qt::SolidLine : Qt::DashDotLine;
      addCurve(new TrajectorySeries(o.trajectory, rowOf(&Trajectory::U, i)), QPen(o.colour, 1.2, style),
               o.label, false);  // overlays are named in the run list
      addCurve(new TrajectorySeries(o.trajectory, rowOf(&Trajectory::Uplus, i)),
               QPen(o.colour, 0.8, Qt::DotLine), o.label + QStringLiteral(" U%1+").arg(i + 1), false);
      addCurve(new TrajectorySeries(o.trajectory, rowOf(&Trajectory::Uminus, i)),
               QPen(o.colour, 0.8, Qt::DotLine), o.label + QStringLiteral(" U%1−").arg(i + 1), false);
    }
  }
  if (!runs.current) return;
  const int n = static_cast<int>(runs.current->U.rows());
  for (int i = 0; i < n; ++i) {
    const QColor c = jointColour(i);
    addCurve(new TrajectorySeries(runs.current, rowOf(&Trajectory::U, i)), currentPen(c),
             QStringLiteral("U%1").arg(i + 1), true);
    addCurve(new TrajectorySeries(runs.current, rowOf(&Trajectory::Uplus, i)),
             currentPen(c, Qt::DashLine, 1.2), QStringLiteral("U%1+").arg(i + 1), true);
    addCurve(new TrajectorySeries(runs.current, rowOf(&Trajectory::Uminus, i)),
             currentPen(c, Qt::DashLine, 1.2), QStringLiteral("U%1−").arg(i + 1), true);
  }
}

}  // namespace payload::widgets
