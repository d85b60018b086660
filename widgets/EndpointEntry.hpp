#pragma once

// Numeric entry of a planar arm's end-effector start and end points: (x, z) in metres in
// the arm's plane, solved by core's planar inverse kinematics with an elbow-up / elbow-down
// choice (two links; more links are solved by damped least squares from the current angles).
// An unreachable point is refused at the field, with a tooltip saying why. It never edits
// the joint controls itself: it emits the solved angles.

#include "core/model/PlanarInverseKinematics.hpp"

#include <Eigen/Core>

#include <QWidget>

class QComboBox;
class QLabel;
class QLineEdit;

namespace payload::widgets {

class EndpointEntry : public QWidget {
  Q_OBJECT
 public:
  enum End { Start = 0, Finish = 1 };
  explicit EndpointEntry(PlanarArm arm, QWidget* parent = nullptr);

  // Shows the point of configuration q (rad) of one end and the elbow it has (no signal).
  void showConfiguration(int end, const Eigen::VectorXd& q);
  // Solves (x, z) (m) for one end with the end's elbow choice, as pressing Enter does: on
  // success emits pointSolved; on refusal marks the fields and returns false with `why`.
  bool enterPoint(int end, double x, double z, QString* why = nullptr);

  const PlanarArm& arm() const { return arm_; }
  QLineEdit* xEntry(int end) const { return x_[end]; }
  QLineEdit* zEntry(int end) const { return z_[end]; }
  QComboBox* elbow(int end) const { return elbow_[end]; }
  Elbow elbowChoice(int end) const;

 signals:
  void pointSolved(int end, Eigen::VectorXd q);  // rad

 private:
  void onEntered(int end);
  void markRefused(int end, const QString& why);
  void clearMarks(int end);

  PlanarArm arm_;
  QLineEdit* x_[2] = {};
  QLineEdit* z_[2] = {};
  QComboBox* elbow_[2] = {};
  Eigen::VectorXd q_[2];  // rad, the configuration shown (the guess of the next solve)
};

}  // namespace payload::widgets
