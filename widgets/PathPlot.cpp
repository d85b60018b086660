#include "widgets/PathPlot.hpp"

#include "widgets/ArmGeometry.hpp"
#include "widgets/TrajectorySeries.hpp"

#include <qwt_plot_canvas.h>
#include <qwt_plot_curve.h>
#include <qwt_plot_zoomer.h>
#include <qwt_symbol.h>
#include <qwt_text.h>

namespace payload::widgets {

namespace {

QwtPlotCurve* polyline(const QString& title, const QPen& pen, bool legend) {
  auto* c = new QwtPlotCurve(title);
  c->setPen(pen);
  c->setRenderHint(QwtPlotItem::RenderAntialiased, true);
  c->setItemAttribute(QwtPlotItem::Legend, legend);
  return c;
}

QPolygonF stick(const ArmGeometry& arm, const Eigen::VectorXd& q) {
  QPolygonF p;
  for (const Eigen::Vector3d& x : arm.stickPoints(q)) p << QPointF(x.x(), x.z());
  return p;
}

}  // namespace

PathPlot::PathPlot(QWidget* parent)
    : TimePlot(tr("Payload path (x–z plane)"), tr("x (m)"), tr("z (m)"), false, parent) {
  iterate_ = polyline(tr("iterate"), QPen(QColor(120, 120, 120), 1.2, Qt::DotLine), false);
  iterate_->setZ(40);
  iterate_->attach(this);
  armNow_ = polyline(tr("arm at t"), QPen(QColor(60, 60, 60, 160), 3.0), false);
  armNow_->setSymbol(
      new QwtSymbol(QwtSymbol::Ellipse, QBrush(Qt::white), QPen(QColor(60, 60, 60)), QSize(6, 6)));
  armNow_->setZ(45);
  armNow_->attach(this);
}

void PathPlot::setArm(std::shared_ptr<const ArmGeometry> arm, const Eigen::VectorXd& q0,
                      const Eigen::VectorXd& qf) {
  arm_ = std::move(arm);
  q0_ = q0;
  qf_ = qf;
  updateFixedItems();
  if (zoomer()->zoomRectIndex() == 0) fitEqualAspect();
  scheduleReplot();
}

void PathPlot::resetZoom() {
  if (zoomer()->zoomRectIndex() != 0) return;
  fitEqualAspect();
}

void PathPlot::updateFixedItems() {
  for (QwtPlotCurve* c : fixed_) {
    c->detach();
    delete c;
  }
  fixed_.clear();
  if (!arm_) return;
  bool first = true;
  for (const auto& loop : arm_->workspaceOutline()) {
    QPolygonF p;
    for (const Eigen::Vector2d& x : loop) p << QPointF(x.x(), x.y());
    auto* c = polyline(tr("workspace"), QPen(QColor(170, 170, 170), 1.0, Qt::DashLine), first);
    c->setSamples(p);
    c->attach(this);
    fixed_.push_back(c);
    first = false;
  }
  struct Pose {
    const Eigen::VectorXd& q;
    QString title;
    QColor colour;
  };
  for (const Pose& pose :
       {Pose{q0_, tr("arm at 0"), QColor(90, 140, 200)}, Pose{qf_, tr("arm at tf"), QColor(200, 110, 90)}}) {
    if (pose.q.size() != arm_->model().dof()) continue;
    auto* c = polyline(pose.title, QPen(pose.colour, 4.0), true);
    c->setSymbol(new QwtSymbol(QwtSymbol::Ellipse, QBrush(Qt::white), QPen(pose.colour, 1.5), QSize(8, 8)));
    c->setSamples(stick(*arm_, pose.q));
    c->attach(this);
    fixed_.push_back(c);
  }
}

void PathPlot::setIterate(const Eigen::Matrix3Xd& payload) {
  QPolygonF p;
  for (Eigen::Index k = 0; k < payload.cols(); ++k) p << QPointF(payload(0, k), payload(2, k));
  iterate_->setSamples(p);
  scheduleReplot();
}

void PathPlot::setArmTime(double t) {
  armTime_ = t;
  if (arm_ && runs().current && runs().current->q.rows() == arm_->model().dof())
    armNow_->setSamples(stick(*arm_, configurationAt(*runs().current, t)));
  else
    armNow_->setSamples(QPolygonF());
  scheduleReplot();
}

void PathPlot::rebuild(const PlotRuns& runs) {
  auto x = [](const Trajectory& t, Eigen::Index i) { return t.payload(0, i); };
  auto z = [](const Trajectory& t, Eigen::Index i) { return t.payload(2, i); };
  for (const PlotRun& o : runs.overlays)
    addCurve(new TrajectorySeries(o.trajectory, z, x), QPen(o.colour, 1.2), o.label,
             false);  // named in the run list
  if (runs.current)
    addCurve(new TrajectorySeries(runs.current, z, x), currentPen(QColor(20, 20, 20), Qt::SolidLine, 2.0),
             tr("path"), true);
  setArmTime(armTime_);
}

void PathPlot::resizeEvent(QResizeEvent* event) {
  TimePlot::resizeEvent(event);
  if (zoomer()->zoomRectIndex() == 0) fitEqualAspect();
}

void PathPlot::fitEqualAspect() {
  QRectF box;
  auto grow = [&box](const QRectF& r) {
    if (r.width() < 0 || r.height() < 0) return;
    box = box.isNull() ? r : box.united(r);
  };
  // The arms and paths fill the view; the workspace outline may run beyond it.
  for (QwtPlotCurve* c : fixed_)
    if (c->title().text() != tr("workspace")) grow(c->boundingRect());
  for (QwtPlotCurve* c : curves()) grow(c->boundingRect());
  if (box.isNull())
    for (QwtPlotCurve* c : fixed_) grow(c->boundingRect());
  if (box.isNull()) return;
  const QSize canvasSize = canvas()->contentsRect().size();
  if (canvasSize.width() <= 0 || canvasSize.height() <= 0) return;
  const double margin = 0.12 * std::max(box.width(), box.height()) + 1e-3;
  box.adjust(-margin, -margin, margin, margin);
  const double pxPerM = std::min(canvasSize.width() / box.width(), canvasSize.height() / box.height());
  const double w = canvasSize.width() / pxPerM, h = canvasSize.height() / pxPerM;
  const QPointF c = box.center();
  setAxisScale(QwtAxis::XBottom, c.x() - w / 2, c.x() + w / 2);
  setAxisScale(QwtAxis::YLeft, c.y() - h / 2, c.y() + h / 2);
  updateAxes();
  zoomer()->setZoomBase(false);
  scheduleReplot();
}

}  // namespace payload::widgets
