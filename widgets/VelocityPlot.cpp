#include "widgets/VelocityPlot.hpp"

#include "widgets/TrajectorySeries.hpp"

#include <qwt_series_data.h>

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
  if (!replay_ || replay_->trajectory != runs.current || !replay_->replay.ok) return;
  const sim::ReplayResult& r = replay_->replay;
  const int n = static_cast<int>(r.x.rows() / 2);
  for (int i = 0; i < n; ++i) {
    QVector<QPointF> points(static_cast<qsizetype>(r.t.size()));
    for (Eigen::Index k = 0; k < r.t.size(); ++k) points[k] = QPointF(r.t(k), r.x(n + i, k));
    addCurve(new QwtPointSeriesData(points), currentPen(jointColour(i).darker(140), Qt::DashLine, 1.2),
             QStringLiteral("q̇%1 replay").arg(i + 1), true);
  }
}

void VelocityPlot::setReplay(ReplayPtr replay) {
  replay_ = std::move(replay);
  setRuns(runs());
}

}  // namespace payload::widgets
