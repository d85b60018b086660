#pragma once

// Motor data for a newly opened URDF: stall torque τs and no-load speed ωm per joint
// (Eq. 24), prefilled from the URDF's <limit effort> and <limit velocity>.

#include "core/io/Project.hpp"
#include "core/model/RobotModel.hpp"

#include <QDialog>

#include <map>
#include <string>

class QTableWidget;
class QLabel;

namespace payload::widgets {

class MotorDialog : public QDialog {
  Q_OBJECT
 public:
  MotorDialog(const RobotModel& model, QWidget* parent = nullptr);
  // The entries (valid only when accept() was reached: all finite and > 0).
  std::map<std::string, MotorEntry> motors() const;
  QTableWidget* table() const { return table_; }

  // Prefill of one joint from its URDF limits (0 where absent).
  static MotorEntry fromUrdf(const Joint& joint);

 public slots:
  void accept() override;

 private:
  const RobotModel& model_;
  QTableWidget* table_;
  QLabel* error_;
};

}  // namespace payload::widgets
