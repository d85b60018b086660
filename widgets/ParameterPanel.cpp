#include "widgets/ParameterPanel.hpp"

#include "widgets/EndpointEntry.hpp"
#include "widgets/ValueControls.hpp"

#include <QCheckBox>
#include <QComboBox>
#include <QDoubleSpinBox>
#include <QEvent>
#include <QFontMetrics>
#include <QFormLayout>
#include <QGridLayout>
#include <QGroupBox>
#include <QLabel>
#include <QPushButton>
#include <QVBoxLayout>

#include <cmath>
#include <limits>
#include <numbers>
#include <string_view>

namespace payload::widgets {

namespace {

constexpr double kDeg = 180.0 / std::numbers::pi;

// A formulation's or method's name (core/ocp/Formulation.hpp) as the combo box's item data.
template <typename E>
QString nameOf(E value) {
  const std::string_view name = toString(value);
  return QString::fromUtf8(name.data(), static_cast<qsizetype>(name.size()));
}

// Slider span (decades) of each weight; the entry takes values beyond it.
struct WeightRange {
  const char* key;
  double minExp, maxExp;
  bool allowZero;
  const char* help;
};
constexpr WeightRange kWeights[] = {
    {"W1", -4, 2, true, "W1: penalty on the joint angles X1 in the running cost (Eq. 9)"},
    {"W2", -4, 2, true, "W2: penalty on the joint velocities X2 in the running cost (Eq. 9)"},
    {"R", -7, 0, false, "R: penalty on the torques U (Eq. 9); must be > 0"},
    {"Wp", -3, 3, true, "Wp: terminal position error weight (Eq. 8)"},
    {"Wv", -3, 3, true, "Wv: terminal velocity error weight (Eq. 8)"},
};

WeightSpec& specOf(WeightSettings& w, const QString& key) {
  if (key == "W1") return w.W1;
  if (key == "W2") return w.W2;
  if (key == "R") return w.R;
  if (key == "Wp") return w.Wp;
  return w.Wv;
}

}  // namespace

QString modelSummary(const RobotModel& model) {
  return QObject::tr("%1: %2 joints, %3 → %4")
      .arg(QString::fromStdString(model.name))
      .arg(model.dof())
      .arg(QString::fromStdString(model.rootLink), QString::fromStdString(model.tipLink));
}

QStringList lockedJointLines(const RobotModel& model) {
  QStringList lines;
  for (const LockedJoint& j : model.lockedJoints) {
    const bool prismatic = j.type == JointType::Prismatic;
    const QString at = prismatic ? QObject::tr("%1 m").arg(j.position, 0, 'f', 3)
                                 : QObject::tr("%1°").arg(j.position * kDeg, 0, 'f', 1);
    lines << QObject::tr("%1 at %2 (%3)")
                 .arg(QString::fromStdString(j.name), at, QString::fromStdString(j.reason));
  }
  return lines;
}

ParameterPanel::ParameterPanel(QWidget* parent) : QWidget(parent), layout_(new QVBoxLayout(this)) {
  layout_->setContentsMargins(4, 4, 4, 4);

  auto* box = new QGroupBox(tr("Maximum payload"));
  auto* v = new QVBoxLayout(box);
  maxPayload_ = new QLabel(tr("mp_max: –"));
  maxPayload_->setObjectName(QStringLiteral("maxPayloadLabel"));
  QFont f = maxPayload_->font();
  f.setPointSizeF(f.pointSizeF() * 1.25);
  f.setBold(true);
  maxPayload_->setFont(f);
  // Its text changes on every recompute ("(stale, recomputing…)"): it wraps within the
  // panel's width and keeps two lines' height, so the panel never widens or reflows and the
  // sliders stay under the cursor.
  maxPayload_->setWordWrap(true);
  maxPayload_->setSizePolicy(QSizePolicy::Ignored, QSizePolicy::Fixed);
  maxPayload_->setFixedHeight(2 * QFontMetrics(f).lineSpacing() + 4);
  maxPayload_->setToolTip(
      tr("Largest payload whose TPBVP converges with terminal error ≤ ε (the paper's Fig. 1), "
         "recomputed in the background after every change"));
  v->addWidget(maxPayload_);
  auto* buttons = new QHBoxLayout;
  findMax_ = new QPushButton(tr("Find maximum payload"));
  findMax_->setToolTip(tr("Run the search and overlay each accepted payload's trajectory (Ctrl+M)"));
  useMax_ = new QPushButton(tr("Use mp_max"));
  useMax_->setToolTip(tr("Set the payload to the live maximum"));
  useMax_->setEnabled(false);
  buttons->addWidget(findMax_);
  buttons->addWidget(useMax_);
  v->addLayout(buttons);
  // The evidence beside the number: three methods side by side, each with its search end.
  auto* truth = new QGridLayout;
  truth->setHorizontalSpacing(6);
  truth->setVerticalSpacing(0);
  const QString heads[3] = {tr("paper's method"), tr("exact PMP"), tr("direct limit")};
  const QString headTips[3] = {
      tr("The indirect method with the paper's costate equations (Eq. 20), as printed"),
      tr("The indirect method with the exact costate equations (the active bound's ∂U±/∂X)"),
      tr("The direct method (Hermite–Simpson + IPOPT): the largest payload of any motion that obeys "
         "the dynamics, the end conditions and the motor bounds")};
  for (int c = 0; c < 3; ++c) {
    auto* head = new QLabel(heads[c]);
    head->setStyleSheet(QStringLiteral("color: #555;"));
    head->setToolTip(headTips[c]);
    head->setSizePolicy(QSizePolicy::Ignored, QSizePolicy::Preferred);
    truthFigure_[c] = new QLabel(QStringLiteral("–"));
    truthFigure_[c]->setObjectName(QStringLiteral("truthFigure%1").arg(c));
    QFont bold = truthFigure_[c]->font();
    bold.setBold(true);
    truthFigure_[c]->setFont(bold);
    truthFigure_[c]->setSizePolicy(QSizePolicy::Ignored, QSizePolicy::Preferred);
    truthEnd_[c] = new QLabel(QString());
    truthEnd_[c]->setObjectName(QStringLiteral("truthEnd%1").arg(c));
    truthEnd_[c]->setSizePolicy(QSizePolicy::Ignored, QSizePolicy::Preferred);
    truth->addWidget(head, 0, c);
    truth->addWidget(truthFigure_[c], 1, c);
    truth->addWidget(truthEnd_[c], 2, c);
    truth->setColumnStretch(c, 1);
  }
  v->addLayout(truth);
  limitMotion_ = new QPushButton(tr("Show the limit's motion"));
  limitMotion_->setObjectName(QStringLiteral("limitMotion"));
  limitMotion_->setToolTip(tr("Overlay the direct limit's trajectory on the plots"));
  limitMotion_->setEnabled(false);
  v->addWidget(limitMotion_);
  connect(limitMotion_, &QPushButton::clicked, this, &ParameterPanel::limitMotionClicked);
  layout_->addWidget(box);
  connect(findMax_, &QPushButton::clicked, this, &ParameterPanel::findMaxPayloadClicked);
  connect(useMax_, &QPushButton::clicked, this, [this] {
    if (!mp_) return;
    mp_->setValue(useMax_->property("mpMax").toDouble());
    emit changed(false);
  });
}

void ParameterPanel::setProject(const Project& project, const RobotModel& model) {
  if (body_) {
    layout_->removeWidget(body_);
    delete body_;
  }
  q0_.clear();
  qf_.clear();
  endpoints_ = nullptr;
  weights_.clear();
  body_ = new QWidget;
  auto* v = new QVBoxLayout(body_);
  v->setContentsMargins(0, 0, 0, 0);
  const int n = model.dof();
  auto emitChanged = [this](double, bool dragging) { emit changed(dragging); };

  auto* arm = new QGroupBox(tr("Arm"));
  auto* armLayout = new QVBoxLayout(arm);
  modelInfo_ = new QLabel;
  modelInfo_->setObjectName(QStringLiteral("modelInfo"));
  modelInfo_->setWordWrap(true);
  modelInfo_->setTextInteractionFlags(Qt::TextSelectableByMouse);
  {
    QString text = modelSummary(model).toHtmlEscaped();
    const QStringList locked = lockedJointLines(model);
    if (!locked.isEmpty()) {
      text += QStringLiteral("<br>") +
              tr("Locked off the chain (held still, mass lumped into the body it hangs from):");
      for (const QString& line : locked) text += QStringLiteral("<br>&nbsp;&nbsp;• ") + line.toHtmlEscaped();
    }
    modelInfo_->setText(text);
  }
  modelInfo_->setToolTip(
      tr("The chain from the root link to the tip link is what moves; joints off it (gripper fingers, "
         "mounts) are held at model.lockedJoints.NAME, or 0, or their nearest limit"));
  armLayout->addWidget(modelInfo_);
  v->addWidget(arm);

  auto* task = new QGroupBox(tr("Task"));
  auto* tf = new QFormLayout(task);
  for (int i = 0; i < n; ++i) {
    const Joint& j = model.joints[static_cast<size_t>(i)];
    const bool prismatic = j.type == JointType::Prismatic;
    const double scale = prismatic ? 1.0 : kDeg;
    double lo = j.hasPositionLimits && j.type != JointType::Continuous ? j.lower * scale : -360.0;
    double hi = j.hasPositionLimits && j.type != JointType::Continuous ? j.upper * scale : 360.0;
    const QString unit = prismatic ? tr(" m") : tr("°");
    for (int end = 0; end < 2; ++end) {
      auto* c = new LinearControl(lo, hi, prismatic ? 3 : 1, unit);
      const auto& values = end == 0 ? project.task.q0Degrees : project.task.qfDegrees;
      c->setValue(static_cast<size_t>(i) < values.size() ? values[static_cast<size_t>(i)] : 0.0);
      connect(c, &LinearControl::valueChanged, this, [this, end, i](double, bool dragging) {
        exact_[end][static_cast<size_t>(i)] = std::numeric_limits<double>::quiet_NaN();
        showEndpoint(end);
        emit changed(dragging);
      });
      tf->addRow(QStringLiteral("%1 %2").arg(end == 0 ? "q0" : "qf").arg(QString::fromStdString(j.name)), c);
      (end == 0 ? q0_ : qf_).push_back(c);
    }
  }
  // The project's own angles, unrounded (e.g. a payload-map cell's inverse kinematics): the
  // boxes show them to their decimals, the project keeps them until a joint is moved.
  for (int end = 0; end < 2; ++end) {
    const auto& values = end == 0 ? project.task.q0Degrees : project.task.qfDegrees;
    exact_[end].assign(static_cast<size_t>(n), std::numeric_limits<double>::quiet_NaN());
    for (size_t i = 0; i < values.size() && i < exact_[end].size(); ++i) exact_[end][i] = values[i];
  }
  if (auto planar = planarArmOf(model)) {
    endpoints_ = new EndpointEntry(std::move(*planar));
    endpoints_->setObjectName(QStringLiteral("endpointEntry"));
    auto* title = new QLabel(tr("End-effector points (inverse kinematics)"));
    title->setToolTip(
        tr("Enter where the payload starts and ends in the arm's plane; q0 and qf are "
           "solved from them (press Enter). Two links: closed form with the elbow choice"));
    tf->addRow(title);
    tf->addRow(endpoints_);
    connect(endpoints_, &EndpointEntry::pointSolved, this, [this](int end, const Eigen::VectorXd& q) {
      for (int i = 0; i < q.size(); ++i) {
        const double degrees = q(i) * kDeg;
        (end == 0 ? q0_ : qf_)[static_cast<size_t>(i)]->setValue(degrees);
        exact_[end][static_cast<size_t>(i)] = degrees;
      }
      emit changed(false);
    });
    showEndpoint(0);
    showEndpoint(1);
  }
  tf_ = new LinearControl(0.05, 20.0, 2, tr(" s"));
  tf_->setValue(project.task.tf);
  // The slider spans tf/2 … 2·tf of the project as opened, logarithmically; the box takes any.
  tf_->setLogSliderSpan(project.task.tf / 2.0, project.task.tf * 2.0);
  connect(tf_, &LinearControl::valueChanged, this, emitChanged);
  tf->addRow(tr("tf (travel time)"), tf_);
  mp_ = new LinearControl(0.0, 50.0, 2, tr(" kg"));
  mp_->setValue(project.mp);
  connect(mp_, &LinearControl::valueChanged, this, emitChanged);
  tf->addRow(tr("mp (payload)"), mp_);
  v->addWidget(task);

  auto* weights = new QGroupBox(tr("Penalty weights (diagonals)"));
  auto* wf = new QFormLayout(weights);
  for (const WeightRange& w : kWeights) {
    const QString key = QString::fromLatin1(w.key);
    Eigen::VectorXd diagonal;
    try {
      diagonal = specOf(const_cast<WeightSettings&>(project.weights), key).matrix(n, w.key).diagonal();
    } catch (const std::exception&) {
      diagonal = Eigen::VectorXd::Zero(n);
    }
    for (int i = 0; i < n; ++i) {
      auto* s = new LogSlider(w.minExp, w.maxExp, w.allowZero);
      s->setValue(diagonal(i));
      s->setToolTip(tr(w.help));
      s->setObjectName(QStringLiteral("%1_%2").arg(key).arg(i + 1));
      connect(s, &LogSlider::valueChanged, this, emitChanged);
      auto* label = new QLabel(QStringLiteral("%1 [%2,%2]").arg(key).arg(i + 1));
      label->setToolTip(tr(w.help));
      wf->addRow(label, s);
      weights_[key].push_back(s);
    }
  }
  v->addWidget(weights);

  auto* solver = new QGroupBox(tr("Solver"));
  auto* sf = new QFormLayout(solver);
  formulation_ = new QComboBox;
  formulation_->addItem(tr("paper (Eq. 20, ∂H/∂X at fixed U)"), nameOf(CostateFormulation::Paper));
  formulation_->addItem(tr("exact (with the active bound's ∂U±/∂X)"), nameOf(CostateFormulation::Exact));
  formulation_->setCurrentIndex(formulation_->findData(nameOf(project.solver.costates)));
  connect(formulation_, &QComboBox::currentIndexChanged, this, [this] { emit changed(false); });
  sf->addRow(tr("Costates"), formulation_);
  method_ = new QComboBox;
  method_->addItem(tr("collocation"), nameOf(SolverMethod::Collocation));
  method_->addItem(tr("multiple shooting (CVODES)"), nameOf(SolverMethod::Shooting));
  method_->setCurrentIndex(method_->findData(nameOf(project.solver.solve.method)));
  method_->setToolTip(
      tr("The BVP method: collocation (fast, the default) or multiple shooting "
         "(slower, more accurate at the same tolerance; a cross-check)"));
  connect(method_, &QComboBox::currentIndexChanged, this, [this] { emit changed(false); });
  sf->addRow(tr("Method"), method_);
  v->addWidget(solver);

  auto* limits = new QGroupBox(tr("URDF limits enforced (beyond the paper)"));
  auto* lv = new QVBoxLayout(limits);
  jointPosition_ = new QCheckBox(tr("Joint ranges: lower ≤ q ≤ upper"));
  jointPosition_->setObjectName(QStringLiteral("constraintJointPosition"));
  jointPosition_->setToolTip(
      tr("constraints.jointPosition. The indirect solver (this window's solves and searches) does not "
         "enforce it: it reports how far the motion leaves each range (status bar, joint-angle plot). "
         "The direct limit (Run ▸ Compute direct limit) enforces it. q0 and qf must lie inside the ranges"));
  jointVelocity_ = new QCheckBox(tr("Speed limits: |q̇| ≤ velocity"));
  jointVelocity_->setObjectName(QStringLiteral("constraintJointVelocity"));
  jointVelocity_->setToolTip(
      tr("constraints.jointVelocity: reported, not enforced, by the indirect solver (status bar, velocity "
         "plot); enforced by the direct limit"));
  torque_ = new QCheckBox(tr("Peak torques: |U| ≤ effort"));
  torque_->setObjectName(QStringLiteral("constraintTorque"));
  torque_->setToolTip(
      tr("constraints.torque: enforced by every solver; the torque bounds become "
         "[max(U−, −effort), min(U+, effort)]. Matters when the motors are given apart from the URDF's "
         "<limit effort>"));
  jointPosition_->setChecked(project.constraints.jointPosition);
  jointVelocity_->setChecked(project.constraints.jointVelocity);
  torque_->setChecked(project.constraints.torque);
  for (QCheckBox* box : {jointPosition_, jointVelocity_, torque_}) {
    connect(box, &QCheckBox::toggled, this, [this] { emit changed(false); });
    lv->addWidget(box);
  }
  v->addWidget(limits);
  v->addStretch(1);
  layout_->addWidget(body_, 1);
}

Project ParameterPanel::apply(Project p) const {
  const int n = static_cast<int>(q0_.size());
  p.task.q0Degrees.assign(static_cast<size_t>(n), 0.0);
  p.task.qfDegrees.assign(static_cast<size_t>(n), 0.0);
  for (int i = 0; i < n; ++i) {
    p.task.q0Degrees[static_cast<size_t>(i)] = jointDegrees(0, i);
    p.task.qfDegrees[static_cast<size_t>(i)] = jointDegrees(1, i);
  }
  if (tf_) p.task.tf = tf_->value();
  if (mp_) p.mp = mp_->value();
  for (const auto& [key, sliders] : weights_) {
    WeightSpec& spec = specOf(p.weights, key);
    if (spec.form == WeightSpec::Form::Full && spec.full.rows() == n) {
      for (int i = 0; i < n; ++i) spec.full(i, i) = sliders[static_cast<size_t>(i)]->value();
    } else {
      spec.form = WeightSpec::Form::Diagonal;
      spec.diagonal.clear();
      for (LogSlider* s : sliders) spec.diagonal.push_back(s->value());
    }
  }
  if (formulation_)
    p.solver.costates = parseCostateFormulation(formulation_->currentData().toString().toStdString())
                            .value_or(CostateFormulation::Paper);
  if (jointPosition_) p.constraints.jointPosition = jointPosition_->isChecked();
  if (jointVelocity_) p.constraints.jointVelocity = jointVelocity_->isChecked();
  if (torque_) p.constraints.torque = torque_->isChecked();
  if (method_)
    p.solver.solve.method =
        parseSolverMethod(method_->currentData().toString().toStdString()).value_or(SolverMethod::Collocation);
  return p;
}

double ParameterPanel::jointDegrees(int end, int joint) const {
  const LinearControl* c = (end == 0 ? q0_ : qf_)[static_cast<size_t>(joint)];
  const double exact = exact_[end][static_cast<size_t>(joint)];
  // The spin box rounds to its decimals; the IK angle it shows is kept unrounded.
  if (std::isfinite(exact) &&
      std::abs(exact - c->value()) <= 0.5 * std::pow(10.0, -c->spinBox()->decimals()) + 1e-12)
    return exact;
  return c->value();
}

void ParameterPanel::showEndpoint(int end) {
  if (!endpoints_) return;
  const auto& controls = end == 0 ? q0_ : qf_;
  if (static_cast<int>(controls.size()) != endpoints_->arm().dof()) return;
  Eigen::VectorXd q(static_cast<Eigen::Index>(controls.size()));
  for (Eigen::Index i = 0; i < q.size(); ++i) q(i) = jointDegrees(end, static_cast<int>(i)) / kDeg;
  endpoints_->showConfiguration(end, q);
}

void ParameterPanel::setMaxPayload(double mpMax, bool found, bool stale, const QString& note) {
  QString text = found ? tr("mp_max = %1 kg").arg(mpMax, 0, 'f', 2) : tr("mp_max: none feasible");
  if (stale) text += tr("  (stale, recomputing…)");
  if (!note.isEmpty()) text += QStringLiteral("  ") + note;
  maxPayload_->setText(text);
  maxPayload_->setStyleSheet(stale ? QStringLiteral("color: #888;") : QString());
  useMax_->setEnabled(found && !stale);
  useMax_->setProperty("mpMax", mpMax);
}

void ParameterPanel::changeEvent(QEvent* event) {
  QWidget::changeEvent(event);
  if (event->type() == QEvent::FontChange && maxPayload_) {  // presentation mode
    QFont f = font();
    f.setPointSizeF(f.pointSizeF() * 1.25);
    f.setBold(true);
    maxPayload_->setFont(f);
    maxPayload_->setFixedHeight(2 * QFontMetrics(f).lineSpacing() + 4);
  }
}

void ParameterPanel::setTruth(int column, const QString& figure, const QString& end, const QString& tooltip) {
  if (column < 0 || column > 2) return;
  truthFigure_[column]->setText(figure);
  truthEnd_[column]->setText(end);
  truthFigure_[column]->setToolTip(tooltip);
  truthEnd_[column]->setToolTip(tooltip);
}

void ParameterPanel::setMaxPayloadBusy(const QString& text) {
  maxPayload_->setText(text);
  maxPayload_->setStyleSheet(QStringLiteral("color: #888;"));
}

LogSlider* ParameterPanel::weight(const QString& key, int joint) const {
  const auto it = weights_.find(key);
  if (it == weights_.end() || joint < 0 || static_cast<size_t>(joint) >= it->second.size()) return nullptr;
  return it->second[static_cast<size_t>(joint)];
}

}  // namespace payload::widgets
