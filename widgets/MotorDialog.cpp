#include "widgets/MotorDialog.hpp"

#include <QDialogButtonBox>
#include <QHeaderView>
#include <QLabel>
#include <QLocale>
#include <QTableWidget>
#include <QVBoxLayout>

#include <cmath>

namespace payload::widgets {

MotorEntry MotorDialog::fromUrdf(const Joint& joint) { return {joint.effort, joint.velocity}; }

MotorDialog::MotorDialog(const RobotModel& model, QWidget* parent)
    : QDialog(parent), model_(model), table_(new QTableWidget(model.dof(), 2)), error_(new QLabel) {
  setWindowTitle(tr("Motor data for %1").arg(QString::fromStdString(model.name)));
  auto* layout = new QVBoxLayout(this);
  layout->addWidget(
      new QLabel(tr("Eq. 24: U± = ±τs − (τs/ωm)·q̇. Prefilled from the URDF's <limit effort velocity>.")));
  table_->setHorizontalHeaderLabels(
      {tr("stall torque τs (N·m or N)"), tr("no-load speed ωm (rad/s or m/s)")});
  table_->horizontalHeader()->setSectionResizeMode(QHeaderView::Stretch);
  for (int i = 0; i < model.dof(); ++i) {
    const Joint& j = model.joints[static_cast<size_t>(i)];
    const MotorEntry m = fromUrdf(j);
    table_->setVerticalHeaderItem(i, new QTableWidgetItem(QString::fromStdString(j.name)));
    table_->setItem(i, 0, new QTableWidgetItem(QLocale::c().toString(m.stallTorque, 'g', 6)));
    table_->setItem(i, 1, new QTableWidgetItem(QLocale::c().toString(m.noLoadSpeed, 'g', 6)));
  }
  layout->addWidget(table_);
  error_->setStyleSheet(QStringLiteral("color: #b00000;"));
  layout->addWidget(error_);
  auto* buttons = new QDialogButtonBox(QDialogButtonBox::Ok | QDialogButtonBox::Cancel);
  connect(buttons, &QDialogButtonBox::accepted, this, &MotorDialog::accept);
  connect(buttons, &QDialogButtonBox::rejected, this, &QDialog::reject);
  layout->addWidget(buttons);
  resize(560, 140 + 32 * model.dof());
}

std::map<std::string, MotorEntry> MotorDialog::motors() const {
  std::map<std::string, MotorEntry> out;
  for (int i = 0; i < model_.dof(); ++i) {
    MotorEntry m;
    m.stallTorque = QLocale::c().toDouble(table_->item(i, 0)->text());
    m.noLoadSpeed = QLocale::c().toDouble(table_->item(i, 1)->text());
    out[model_.joints[static_cast<size_t>(i)].name] = m;
  }
  return out;
}

void MotorDialog::accept() {
  // Refused at the field: the first bad cell is selected and the reason shown.
  for (int i = 0; i < model_.dof(); ++i)
    for (int c = 0; c < 2; ++c) {
      bool ok = false;
      const double v = QLocale::c().toDouble(table_->item(i, c)->text().trimmed(), &ok);
      if (!ok || !std::isfinite(v) || v <= 0.0) {
        const QString why = tr("%1 of joint %2 must be a number > 0 (got '%3')")
                                .arg(c == 0 ? tr("τs") : tr("ωm"))
                                .arg(QString::fromStdString(model_.joints[static_cast<size_t>(i)].name))
                                .arg(table_->item(i, c)->text());
        error_->setText(why);
        table_->item(i, c)->setToolTip(why);
        table_->item(i, c)->setBackground(QColor(255, 214, 214));
        table_->setCurrentCell(i, c);
        return;
      }
      table_->item(i, c)->setBackground(QBrush());
      table_->item(i, c)->setToolTip(QString());
    }
  QDialog::accept();
}

}  // namespace payload::widgets
