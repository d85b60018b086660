#include "widgets/VelocityPlot.hpp"

#include "widgets/TrajectorySeries.hpp"

namespace payload::widgets {

VelocityPlot::VelocityPlot(QWidget* parent)
    : TimePlot(tr("Joint velocities"), tr("t (s)"), tr("q̇ (rad/s)"), true, parent) {}

void VelocityPlot::rebuild(const PlotRuns& runs) {
  for (const PlotRun& o : runs.overlays) {
    const int n = static_cast<int>(o.trajectory->qd.rows());
    for (int i = 0; i < n; ++i)
      addCurve(new TrajectorySeries(o.trajectory, rowOf(&Trajectory::qd, i)),
               QPen(o.colour, 1.2, i == 0 ? Qt::SolidLine : Qt::DashDotLine), o.label,
               false);  // overlays are named in the run list
  }
  if (!runs.current) return;
  for (int i = 0; i < runs.current->qd.rows(); ++i)
    addCurve(new TrajectorySeries(runs.current, rowOf(&Trajectory::qd, i)), currentPen(jointColour(i)),
             QStringLiteral("q̇%1").arg(i + 1), true);
}

}  // namespace payload::widgets
