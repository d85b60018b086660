#include "widgets/PayloadMapPanel.hpp"

#include "core/io/AtomicFile.hpp"
#include "core/model/PlanarInverseKinematics.hpp"
#include "widgets/PayloadMapPlot.hpp"

#include <QCheckBox>
#include <QComboBox>
#include <QDoubleSpinBox>
#include <QFileDialog>
#include <QFormLayout>
#include <QGridLayout>
#include <QGroupBox>
#include <QHBoxLayout>
#include <QLabel>
#include <QProgressBar>
#include <QPushButton>
#include <QSpinBox>
#include <QStandardItemModel>
#include <QThread>
#include <QVBoxLayout>

#include <cmath>
#include <numbers>
#include <optional>
#include <string>

namespace payload::widgets {

namespace {

constexpr int kMaxCellsPerAxis = 1000;  // as payload-cli map

QDoubleSpinBox* metreBox(double v, double lo = -100.0, double hi = 100.0) {
  auto* b = new QDoubleSpinBox;
  b->setDecimals(3);
  b->setRange(lo, hi);
  b->setSingleStep(0.1);
  b->setSuffix(QStringLiteral(" m"));
  b->setValue(v);
  return b;
}

QDoubleSpinBox* componentBox(double v) {
  auto* b = new QDoubleSpinBox;
  b->setDecimals(3);
  b->setRange(-1.0, 1.0);
  b->setSingleStep(0.1);
  b->setValue(v);
  return b;
}

Eigen::VectorXd configurationOf(const RobotModel& model, const std::vector<double>& projectValues) {
  Eigen::VectorXd q(static_cast<Eigen::Index>(projectValues.size()));
  for (size_t i = 0; i < projectValues.size(); ++i) {
    const bool prismatic = i < model.joints.size() && model.joints[i].type == JointType::Prismatic;
    q(static_cast<Eigen::Index>(i)) = prismatic ? projectValues[i] : projectValues[i] * std::numbers::pi / 180.0;
  }
  return q;
}

// The project with what the map varies (the moving endpoint) and what it does not use (the
// payload of a single solve) blanked: two projects with the same key give the same map.
std::string mapTaskKey(Project p, MapVary vary) {
  (vary == MapVary::Goal ? p.task.qfDegrees : p.task.q0Degrees).clear();
  p.mp = 0.0;
  return projectToJson(p);
}

QString metres(double v) { return QString::number(v, 'f', 3); }

QString searchEndWords(const std::string& end) {
  if (end == "fold") return QObject::tr("fold (the branch of extremals ends)");
  if (end == "limit") return QObject::tr("limit (= the arm's limit)");
  if (end == "unresolved") return QObject::tr("unresolved (a lower bound)");
  return end.empty() ? QObject::tr("none") : QString::fromStdString(end);
}

}  // namespace

std::vector<double> projectUnits(const RobotModel& model, const Eigen::VectorXd& q) {
  std::vector<double> out(static_cast<size_t>(q.size()));
  for (Eigen::Index i = 0; i < q.size(); ++i) {
    const bool prismatic = static_cast<size_t>(i) < model.joints.size() &&
                           model.joints[static_cast<size_t>(i)].type == JointType::Prismatic;
    out[static_cast<size_t>(i)] = prismatic ? q(i) : q(i) * 180.0 / std::numbers::pi;
  }
  return out;
}

PayloadMapPanel::PayloadMapPanel(QWidget* parent) : QWidget(parent), runner_(new PayloadMapRunner(this)) {
  qRegisterMetaType<MapCell>();
  auto* outer = new QVBoxLayout(this);

  planarBox_ = new QGroupBox(tr("Grid in the arm's plane"));
  auto* pf = new QGridLayout(planarBox_);
  x0_ = metreBox(-2.0);
  x1_ = metreBox(2.0);
  z0_ = metreBox(-2.0);
  z1_ = metreBox(2.0);
  pf->addWidget(new QLabel(tr("x")), 0, 0);
  pf->addWidget(x0_, 0, 1);
  pf->addWidget(new QLabel(tr("to")), 0, 2);
  pf->addWidget(x1_, 0, 3);
  pf->addWidget(new QLabel(tr("z")), 1, 0);
  pf->addWidget(z0_, 1, 1);
  pf->addWidget(new QLabel(tr("to")), 1, 2);
  pf->addWidget(z1_, 1, 3);
  outer->addWidget(planarBox_);

  sectionBox_ = new QGroupBox(tr("Plane section"));
  auto* sf = new QGridLayout(sectionBox_);
  const char* rows[] = {"origin", "axis u", "axis v"};
  QDoubleSpinBox** boxes[] = {origin_, u_, v_};
  for (int r = 0; r < 3; ++r) {
    sf->addWidget(new QLabel(tr(rows[r])), r, 0);
    for (int k = 0; k < 3; ++k) {
      boxes[r][k] = r == 0 ? metreBox(0.0) : componentBox((r == 1 && k == 0) || (r == 2 && k == 2) ? 1.0 : 0.0);
      sf->addWidget(boxes[r][k], r, k + 1);
    }
  }
  origin_[0]->setToolTip(tr("World coordinates of the section's origin"));
  u_[0]->setToolTip(tr("The first axis (normalised when the map runs)"));
  a0_ = metreBox(-0.3);
  a1_ = metreBox(0.3);
  b0_ = metreBox(-0.3);
  b1_ = metreBox(0.3);
  sf->addWidget(new QLabel(tr("along u")), 3, 0);
  sf->addWidget(a0_, 3, 1);
  sf->addWidget(a1_, 3, 2);
  sf->addWidget(new QLabel(tr("along v")), 4, 0);
  sf->addWidget(b0_, 4, 1);
  sf->addWidget(b1_, 4, 2);
  outer->addWidget(sectionBox_);
  sectionBox_->hide();

  auto* form = new QFormLayout;
  nx_ = new QSpinBox;
  nz_ = new QSpinBox;
  for (QSpinBox* b : {nx_, nz_}) {
    b->setRange(1, kMaxCellsPerAxis);
    b->setValue(10);
  }
  auto* counts = new QHBoxLayout;
  counts->addWidget(nx_);
  counts->addWidget(new QLabel(QStringLiteral("×")));
  counts->addWidget(nz_);
  form->addRow(tr("Cells"), counts);
  vary_ = new QComboBox;
  vary_->addItem(tr("goal moves, start fixed"), static_cast<int>(MapVary::Goal));
  vary_->addItem(tr("start moves, goal fixed"), static_cast<int>(MapVary::Start));
  form->addRow(tr("Endpoint"), vary_);
  branch_ = new QComboBox;
  branch_->addItem(tr("nearest the fixed endpoint"), static_cast<int>(MapBranch::Nearest));
  branch_->addItem(tr("elbow up"), static_cast<int>(MapBranch::ElbowUp));
  branch_->addItem(tr("elbow down"), static_cast<int>(MapBranch::ElbowDown));
  branch_->setToolTip(tr("Which inverse-kinematics solution a cell takes (elbow up / down: two-link arms)"));
  form->addRow(tr("Branch"), branch_);
  limit_ = new QCheckBox(tr("with the direct limit mp_limit (IPOPT; slow)"));
  form->addRow(QString(), limit_);
  threads_ = new QSpinBox;
  threads_->setRange(0, 256);
  threads_->setSpecialValueText(tr("all cores"));
  form->addRow(tr("Threads"), threads_);
  contour_ = new QDoubleSpinBox;
  contour_->setDecimals(2);
  contour_->setRange(0.0, 1e6);
  contour_->setSuffix(QStringLiteral(" kg"));
  contour_->setSpecialValueText(tr("none"));
  contour_->setValue(5.0);
  contour_->setToolTip(tr("Draw the line where mp_max equals this payload"));
  form->addRow(tr("Contour at"), contour_);
  outer->addLayout(form);

  auto* buttons = new QHBoxLayout;
  run_ = new QPushButton(tr("Run map"));
  cancel_ = new QPushButton(tr("Cancel"));
  cancel_->setEnabled(false);
  export_ = new QPushButton(tr("Export CSV…"));
  export_->setEnabled(false);
  progress_ = new QProgressBar;
  progress_->setRange(0, 1);
  progress_->setValue(0);
  progress_->setFormat(tr("%v / %m cells"));
  buttons->addWidget(run_);
  buttons->addWidget(cancel_);
  buttons->addWidget(progress_, 1);
  buttons->addWidget(export_);
  outer->addLayout(buttons);
  status_ = new QLabel;
  status_->setWordWrap(true);
  status_->setObjectName(QStringLiteral("mapStatus"));
  outer->addWidget(status_);
  plot_ = new PayloadMapPlot;
  plot_->setMinimumHeight(280);
  plot_->setContourLevel(contour_->value());
  outer->addWidget(plot_, 1);
  auto* legend = new QLabel(
      tr("Colour: mp_max (kg). ▨ unreachable · × search did not end cleanly · ○ lower bound "
         "(search_end unresolved) · black line: the contour. Click a cell to load its task."));
  legend->setWordWrap(true);
  legend->setStyleSheet(QStringLiteral("color: #555;"));
  outer->addWidget(legend);

  connect(run_, &QPushButton::clicked, this, [this] { run(); });
  connect(cancel_, &QPushButton::clicked, this, &PayloadMapPanel::cancel);
  connect(export_, &QPushButton::clicked, this, &PayloadMapPanel::exportClicked);
  connect(contour_, &QDoubleSpinBox::valueChanged, plot_, &PayloadMapPlot::setContourLevel);
  connect(runner_, &PayloadMapRunner::cellsReady, this, &PayloadMapPanel::onCells);
  connect(runner_, &PayloadMapRunner::cellFinished, this, &PayloadMapPanel::onCell);
  connect(runner_, &PayloadMapRunner::finished, this, &PayloadMapPanel::onFinished);
  connect(plot_, &PayloadMapPlot::cellClicked, this, &PayloadMapPanel::chooseCell);
}

void PayloadMapPanel::setArm(std::shared_ptr<const RobotModel> model, const Project& project) {
  if (runner_->running()) {
    runner_->cancel();
    discard_ = true;
  }
  model_ = std::move(model);
  info_.reset();
  cells_.reset();
  results_.clear();
  export_->setEnabled(false);
  progress_->setRange(0, 1);
  progress_->setValue(0);
  status_->clear();
  if (!model_) return;
  const std::optional<PlanarArm> arm = planarArmOf(*model_);
  planar_ = arm.has_value();
  twoLink_ = arm && arm->dof() == 2;
  planarBox_->setVisible(planar_);
  sectionBox_->setVisible(!planar_);
  // Elbow up / down exist for two-link planar arms only.
  if (auto* items = qobject_cast<QStandardItemModel*>(branch_->model()))
    for (int i = 1; i <= 2; ++i) items->item(i)->setEnabled(twoLink_);
  if (!twoLink_) branch_->setCurrentIndex(0);
  MapGrid grid;
  if (arm) {
    planarBox_->setTitle(arm->xz ? tr("Grid in the arm's x–z plane") : tr("Grid in the arm's (u, v) plane"));
    // The square around the shoulder that holds the whole reach (as payload-cli map's default).
    setPlanarRange(arm->shoulder.x() - arm->maxReach, arm->shoulder.x() + arm->maxReach,
                   arm->shoulder.y() - arm->maxReach, arm->shoulder.y() + arm->maxReach);
    setCells(10, 10);
    grid.a0 = x0_->value(), grid.a1 = x1_->value(), grid.b0 = z0_->value(), grid.b1 = z1_->value();
    grid.nx = grid.nz = 10;
    plot_->setGrid(grid, arm->xz ? tr("x [m]") : tr("u [m]"), arm->xz ? tr("z [m]") : tr("v [m]"));
  } else {
    Eigen::Vector3d start = Eigen::Vector3d::Zero();
    try {
      start = payloadPointAt(*model_, configurationOf(*model_, project.task.q0Degrees));
    } catch (const std::exception&) {
      // A project whose q0 does not fit the arm: the section starts at the origin.
    }
    setSection(start, Eigen::Vector3d::UnitX(), Eigen::Vector3d::UnitZ(), -0.3, 0.3, -0.3, 0.3);
    setCells(6, 6);
    grid.a0 = -0.3, grid.a1 = 0.3, grid.b0 = -0.3, grid.b1 = 0.3;
    grid.nx = grid.nz = 6;
    plot_->setGrid(grid, tr("along u [m]"), tr("along v [m]"));
  }
}

void PayloadMapPanel::taskChanged(const Project& project) {
  if (!runner_->running() || !info_) return;
  if (mapTaskKey(project, info_->spec.vary) == runKey_) return;
  cancelReason_ = tr("the task changed");
  cancel();
}

void PayloadMapPanel::setPlanarRange(double x0, double x1, double z0, double z1) {
  x0_->setValue(x0);
  x1_->setValue(x1);
  z0_->setValue(z0);
  z1_->setValue(z1);
}

void PayloadMapPanel::setSection(const Eigen::Vector3d& origin, const Eigen::Vector3d& u, const Eigen::Vector3d& v,
                                 double a0, double a1, double b0, double b1) {
  for (int k = 0; k < 3; ++k) {
    origin_[k]->setValue(origin(k));
    u_[k]->setValue(u(k));
    v_[k]->setValue(v(k));
  }
  a0_->setValue(a0);
  a1_->setValue(a1);
  b0_->setValue(b0);
  b1_->setValue(b1);
}

void PayloadMapPanel::setCells(int nx, int nz) {
  nx_->setValue(nx);
  nz_->setValue(nz);
}

void PayloadMapPanel::setVary(MapVary vary) { vary_->setCurrentIndex(vary == MapVary::Goal ? 0 : 1); }
void PayloadMapPanel::setBranch(MapBranch branch) { branch_->setCurrentIndex(static_cast<int>(branch)); }
void PayloadMapPanel::setLimitEnabled(bool on) { limit_->setChecked(on); }
void PayloadMapPanel::setThreads(int threads) { threads_->setValue(threads); }
void PayloadMapPanel::setContourLevel(double mp) { contour_->setValue(mp); }
QString PayloadMapPanel::statusText() const { return status_->text(); }

bool PayloadMapPanel::buildGrid(const Project& project, const RobotModel& model, MapGrid* grid,
                                QString* why) const {
  const auto vary = static_cast<MapVary>(vary_->currentData().toInt());
  if (const std::optional<PlanarArm> arm = planarArmOf(model)) {
    const auto& fixedDegrees = vary == MapVary::Goal ? project.task.q0Degrees : project.task.qfDegrees;
    *grid = planarGridFrame(*arm, payloadPointAt(model, configurationOf(model, fixedDegrees)));
    grid->a0 = x0_->value();
    grid->a1 = x1_->value();
    grid->b0 = z0_->value();
    grid->b1 = z1_->value();
  } else {
    Eigen::Vector3d u, v;
    for (int k = 0; k < 3; ++k) {
      grid->origin(k) = origin_[k]->value();
      u(k) = u_[k]->value();
      v(k) = v_[k]->value();
    }
    if (u.norm() == 0.0 || v.norm() == 0.0) {
      *why = tr("an axis of the section has zero length");
      return false;
    }
    grid->u = u.normalized();
    grid->v = v.normalized();
    grid->a0 = a0_->value();
    grid->a1 = a1_->value();
    grid->b0 = b0_->value();
    grid->b1 = b1_->value();
  }
  grid->nx = nx_->value();
  grid->nz = nz_->value();
  if (const std::string problem = gridProblem(*grid); !problem.empty()) {
    *why = QString::fromStdString(problem);
    return false;
  }
  return true;
}

bool PayloadMapPanel::run() {
  if (runner_->running()) return false;
  MapSpec spec;
  QString why;
  if (!source_ || !source_(spec.project, spec.model, &why)) {
    status_->setText(tr("Cannot map: %1").arg(why.isEmpty() ? tr("no project") : why));
    return false;
  }
  spec.vary = static_cast<MapVary>(vary_->currentData().toInt());
  spec.branch = static_cast<MapBranch>(branch_->currentData().toInt());
  spec.limit = limit_->isChecked();
  spec.threads = threads_->value();
  try {
    if (!buildGrid(spec.project, *spec.model, &spec.grid, &why)) {
      status_->setText(tr("Cannot map: %1").arg(why));
      return false;
    }
  } catch (const std::exception& e) {  // the fixed endpoint does not fit the arm
    status_->setText(tr("Cannot map: %1").arg(QString::fromUtf8(e.what())));
    return false;
  }
  if (spec.branch != MapBranch::Nearest && !twoLink_) {
    status_->setText(tr("Cannot map: the elbow-up / elbow-down branches are for two-link planar arms"));
    return false;
  }
  if (!runner_->start(spec, &why)) {
    status_->setText(tr("Cannot map: %1").arg(why));
    return false;
  }
  model_ = spec.model;
  discard_ = false;
  cancelReason_.clear();
  info_ = runner_->info();
  runKey_ = mapTaskKey(spec.project, spec.vary);
  cells_.reset();
  results_.assign(static_cast<size_t>(spec.grid.cells()), nullptr);
  done_ = 0;
  const bool xz = planar_ && planarArmOf(*spec.model)->xz;
  plot_->setGrid(spec.grid, planar_ ? (xz ? tr("x [m]") : tr("u [m]")) : tr("along u [m]"),
                 planar_ ? (xz ? tr("z [m]") : tr("v [m]")) : tr("along v [m]"));
  progress_->setRange(0, spec.grid.cells());
  progress_->setValue(0);
  run_->setEnabled(false);
  cancel_->setEnabled(true);
  export_->setEnabled(false);
  const int threads = spec.threads > 0 ? spec.threads : QThread::idealThreadCount();
  status_->setText(tr("Mapping %1 × %2 cells (%3 costates, %4 threads)…")
                       .arg(spec.grid.nx)
                       .arg(spec.grid.nz)
                       .arg(QString::fromUtf8(std::string(toString(spec.project.solver.costates)).c_str()))
                       .arg(threads));
  return true;
}

void PayloadMapPanel::cancel() {
  if (!runner_->running()) return;
  runner_->cancel();
  status_->setText(cancelReason_.isEmpty() ? tr("Cancelling…") : tr("Cancelling: %1…").arg(cancelReason_));
}

void PayloadMapPanel::onCells(const MapCellsPtr& cells) {
  if (discard_) return;
  cells_ = cells;
  for (const MapCell& c : *cells) {
    const QString where = planar_ ? tr("x = %1 m, z = %2 m").arg(metres(c.point.x()), metres(c.point.z()))
                                  : tr("(%1, %2, %3) m").arg(metres(c.point.x()), metres(c.point.y()),
                                                              metres(c.point.z()));
    if (!c.reachable)
      plot_->setCell(c.index, PayloadMapPlot::Mark::Unreachable, std::nan(""),
                     tr("%1\nunreachable: %2").arg(where, QString::fromStdString(c.why)));
    else
      plot_->setCell(c.index, PayloadMapPlot::Mark::Pending, std::nan(""), tr("%1\nnot computed yet").arg(where));
  }
}

void PayloadMapPanel::onCell(const MapCellResultPtr& r) {
  if (discard_ || r->cell.index < 0 || r->cell.index >= static_cast<int>(results_.size())) return;
  auto& slot = results_[static_cast<size_t>(r->cell.index)];
  if (!slot) ++done_;
  slot = r;
  progress_->setValue(done_);
  export_->setEnabled(true);
  const MapCell& c = r->cell;
  if (!c.reachable) return;  // marked by onCells
  const MapCellOutcome& o = r->outcome;
  const bool clean = o.found && o.status == "found";
  const auto mark = !clean                       ? PayloadMapPlot::Mark::Stopped
                    : o.searchEnd == "unresolved" ? PayloadMapPlot::Mark::LowerBound
                                                  : PayloadMapPlot::Mark::Solved;
  const QString where = planar_ ? tr("x = %1 m, z = %2 m").arg(metres(c.point.x()), metres(c.point.z()))
                                : tr("(%1, %2, %3) m").arg(metres(c.point.x()), metres(c.point.y()),
                                                            metres(c.point.z()));
  QString tip = tr("%1\nmp_max = %2\nsearch_end: %3\nsearch: %4, %5 solves, %6 s")
                    .arg(where, o.found ? tr("%1 kg").arg(o.mpMax, 0, 'f', 3) : tr("none found"),
                         searchEndWords(o.searchEnd), QString::fromStdString(o.status))
                    .arg(o.solves)
                    .arg(o.time_s, 0, 'f', 2);
  if (r->hasLimit)
    tip += tr("\nmp_limit = %1 kg (%2)").arg(r->mpLimit, 0, 'f', 3).arg(QString::fromStdString(r->limitStatus));
  plot_->setCell(c.index, mark, o.found ? o.mpMax : std::nan(""), tip);
}

void PayloadMapPanel::onFinished(bool cancelled, int done, double seconds) {
  run_->setEnabled(true);
  cancel_->setEnabled(false);
  plot_->replotNow();
  const bool discarded = discard_;
  discard_ = false;
  if (discarded) {
    emit mapFinished(true);
    return;
  }
  const QString failure = runner_->lastError();
  const int total = static_cast<int>(results_.size());
  status_->setText(!failure.isEmpty() ? tr("Failed after %1 of %2 cells: %3").arg(done).arg(total).arg(failure)
                   : cancelled
                       ? tr("Cancelled%1: %2 of %3 cells in %4 s")
                             .arg(cancelReason_.isEmpty() ? QString() : tr(" (%1)").arg(cancelReason_))
                             .arg(done)
                             .arg(total)
                             .arg(seconds, 0, 'f', 1)
                       : (done == 1 ? tr("1 cell in %1 s") : tr("%1 cells in %2 s").arg(done))
                             .arg(seconds, 0, 'f', 1));
  emit mapFinished(cancelled);
}

void PayloadMapPanel::chooseCell(int index) {
  if (!cells_ || !info_ || index < 0 || index >= static_cast<int>(cells_->size())) return;
  const MapCell& c = (*cells_)[static_cast<size_t>(index)];
  if (!c.reachable) {
    status_->setText(tr("That cell is unreachable: %1").arg(QString::fromStdString(c.why)));
    return;
  }
  const MapCellResultPtr& r = results_[static_cast<size_t>(index)];
  emit cellChosen(info_, c, r && r->outcome.found ? r->outcome.mpMax : std::nan(""));
}

bool PayloadMapPanel::exportCsv(const QString& path, QString* error) {
  if (!info_) {
    if (error) *error = tr("no map to export");
    return false;
  }
  std::string csv = joinCsv(mapCsvColumns(info_->spec.limit)) + "\n";
  for (const auto& r : results_)
    if (r) csv += joinCsv(r->csvFields) + "\n";
  try {
    writeFileAtomically(path.toStdString(), csv);
  } catch (const std::exception& e) {
    if (error) *error = QString::fromUtf8(e.what());
    return false;
  }
  return true;
}

void PayloadMapPanel::exportClicked() {
  const QString path = QFileDialog::getSaveFileName(this, tr("Export the payload map"), QStringLiteral("map.csv"),
                                                    tr("CSV (*.csv)"));
  if (path.isEmpty()) return;
  QString why;
  status_->setText(exportCsv(path, &why) ? tr("Wrote %1").arg(path) : tr("Export failed: %1").arg(why));
}

}  // namespace payload::widgets
