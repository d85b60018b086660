#include "widgets/EndpointEntry.hpp"

#include <QComboBox>
#include <QGridLayout>
#include <QLabel>
#include <QLineEdit>
#include <QLocale>
#include <QSignalBlocker>
#include <QToolTip>

#include <cmath>
#include <numbers>

namespace payload::widgets {

namespace {
constexpr const char* kRefused = "background: #ffd6d6;";
}

EndpointEntry::EndpointEntry(PlanarArm arm, QWidget* parent) : QWidget(parent), arm_(std::move(arm)) {
  auto* grid = new QGridLayout(this);
  grid->setContentsMargins(0, 0, 0, 0);
  const QString u = arm_.xz ? QStringLiteral("x") : QStringLiteral("u");
  const QString v = arm_.xz ? QStringLiteral("z") : QStringLiteral("v");
  grid->addWidget(new QLabel(tr("%1 (m)").arg(u)), 0, 1);
  grid->addWidget(new QLabel(tr("%1 (m)").arg(v)), 0, 2);
  grid->addWidget(new QLabel(tr("elbow")), 0, 3);
  const bool twoLinks = arm_.dof() == 2;
  for (int end = 0; end < 2; ++end) {
    grid->addWidget(new QLabel(end == Start ? tr("start") : tr("end")), end + 1, 0);
    x_[end] = new QLineEdit;
    z_[end] = new QLineEdit;
    x_[end]->setObjectName(QStringLiteral("endpoint_%1_x").arg(end));
    z_[end]->setObjectName(QStringLiteral("endpoint_%1_z").arg(end));
    elbow_[end] = new QComboBox;
    elbow_[end]->addItem(tr("up"), static_cast<int>(Elbow::Up));
    elbow_[end]->addItem(tr("down"), static_cast<int>(Elbow::Down));
    elbow_[end]->setEnabled(twoLinks);
    elbow_[end]->setToolTip(twoLinks ? tr("Which of the two solutions: the elbow above or below the other")
                                     : tr("%1 links: solved by damped least squares from the current "
                                          "angles; the elbow choice is for two-link arms")
                                           .arg(arm_.dof()));
    for (QLineEdit* e : {x_[end], z_[end]}) {
      e->setMinimumWidth(64);
      e->setMaximumWidth(90);
      e->setToolTip(tr("Payload point %1 in the arm's plane (m), solved for the joint angles on Enter; "
                       "the arm reaches %2–%3 m from the shoulder")
                        .arg(end == Start ? tr("at t = 0") : tr("at tf"))
                        .arg(arm_.minReach, 0, 'f', 2)
                        .arg(arm_.maxReach, 0, 'f', 2));
      connect(e, &QLineEdit::returnPressed, this, [this, end] { onEntered(end); });
      connect(e, &QLineEdit::textEdited, this, [this, end] { clearMarks(end); });
    }
    connect(elbow_[end], &QComboBox::activated, this, [this, end] { onEntered(end); });
    grid->addWidget(x_[end], end + 1, 1);
    grid->addWidget(z_[end], end + 1, 2);
    grid->addWidget(elbow_[end], end + 1, 3);
    q_[end] = Eigen::VectorXd::Zero(arm_.dof());
  }
}

Elbow EndpointEntry::elbowChoice(int end) const {
  return static_cast<Elbow>(elbow_[end]->currentData().toInt());
}

void EndpointEntry::showConfiguration(int end, const Eigen::VectorXd& q) {
  if (q.size() != arm_.dof()) return;
  q_[end] = q;
  const Eigen::Vector2d p = arm_.tip(q);
  x_[end]->setText(QLocale::c().toString(p.x(), 'f', 3));
  z_[end]->setText(QLocale::c().toString(p.y(), 'f', 3));
  clearMarks(end);
  if (arm_.dof() != 2) return;
  // Which elbow this configuration has: the solution of its own point nearest to it.
  const PlanarIkResult up = planarInverseKinematics(arm_, p, Elbow::Up, q);
  const PlanarIkResult down = planarInverseKinematics(arm_, p, Elbow::Down, q);
  if (!up.ok || !down.ok) return;
  const double dUp = std::abs(std::remainder(up.q(1) - q(1), 2.0 * std::numbers::pi));
  const double dDown = std::abs(std::remainder(down.q(1) - q(1), 2.0 * std::numbers::pi));
  const QSignalBlocker block(elbow_[end]);
  elbow_[end]->setCurrentIndex(dUp <= dDown ? 0 : 1);
}

bool EndpointEntry::enterPoint(int end, double x, double z, QString* why) {
  x_[end]->setText(QLocale::c().toString(x, 'g', 10));
  z_[end]->setText(QLocale::c().toString(z, 'g', 10));
  const PlanarIkResult r = planarInverseKinematics(arm_, Eigen::Vector2d(x, z), elbowChoice(end), q_[end]);
  if (!r.ok) {
    const QString reason = QString::fromStdString(r.why);
    markRefused(end, reason);
    if (why) *why = reason;
    return false;
  }
  clearMarks(end);
  q_[end] = r.q;
  emit pointSolved(end, r.q);
  return true;
}

void EndpointEntry::onEntered(int end) {
  bool okX = false, okZ = false;
  const double x = QLocale::c().toDouble(x_[end]->text().trimmed(), &okX);
  const double z = QLocale::c().toDouble(z_[end]->text().trimmed(), &okZ);
  if (!okX || !okZ || !std::isfinite(x) || !std::isfinite(z)) {
    QLineEdit* bad = okX ? z_[end] : x_[end];
    markRefused(end, tr("'%1' is not a number").arg(bad->text()));
    return;
  }
  enterPoint(end, x, z);
}

void EndpointEntry::markRefused(int end, const QString& why) {
  for (QLineEdit* e : {x_[end], z_[end]}) {
    e->setStyleSheet(QString::fromLatin1(kRefused));
    e->setProperty("refusal", why);
  }
  x_[end]->setToolTip(why);
  z_[end]->setToolTip(why);
  QToolTip::showText(x_[end]->mapToGlobal(QPoint(0, x_[end]->height())), why, x_[end]);
}

void EndpointEntry::clearMarks(int end) {
  for (QLineEdit* e : {x_[end], z_[end]}) {
    if (e->property("refusal").toString().isEmpty()) continue;
    e->setStyleSheet(QString());
    e->setProperty("refusal", QString());
    e->setToolTip(tr("Payload point in the arm's plane (m), solved for the joint angles on Enter; the arm "
                     "reaches %1–%2 m from the shoulder")
                      .arg(arm_.minReach, 0, 'f', 2)
                      .arg(arm_.maxReach, 0, 'f', 2));
  }
}

}  // namespace payload::widgets
