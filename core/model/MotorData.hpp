#pragma once

// Motor data for the torque bounds of the seed paper (Eq. 24): each joint's actuator is a DC
// motor with a linear torque–speed line through the stall torque τs (at q̇ = 0) and the
// no-load speed ωm (at zero torque). K1 = τs and K2 = τs/ωm per joint.

#include "core/model/RobotModel.hpp"

#include <Eigen/Core>

#include <stdexcept>
#include <string>
#include <vector>

namespace payload {

struct Motor {
  double stallTorque = 0.0;     // τs, N·m (revolute) or N (prismatic)
  double noLoadSpeed = 0.0;     // ωm, rad/s or m/s
  bool fromUrdfLimits = false;  // true when taken from the URDF <limit effort velocity>
};

// ModelError naming the joint unless τs and ωm are finite and > 0.
void validateMotor(const Motor& motor, const std::string& jointName);
// Checks one motor per joint of `model` and each motor as above.
void validateMotors(const RobotModel& model, const std::vector<Motor>& motors);

// One motor per joint from <limit effort> (τs) and <limit velocity> (ωm). Appends a line per
// joint to `log` (if given): "joint X: no motor entry, using URDF limit effort=... velocity=...".
// ModelError naming the joint if its limit is missing or not usable (≤ 0).
std::vector<Motor> motorsFromUrdfLimits(const RobotModel& model, std::vector<std::string>* log = nullptr);

Eigen::VectorXd stallTorques(const std::vector<Motor>& motors);       // K1 = τs, N·m or N
Eigen::VectorXd torqueSpeedSlopes(const std::vector<Motor>& motors);  // K2 = τs/ωm, N·m·s/rad or N·s/m

// Eq. 24: Uplus = τs − (τs/ωm)·q̇, Uminus = −τs − (τs/ωm)·q̇, per joint.
template <class Scalar>
void torqueBounds(const std::vector<Motor>& motors, const Eigen::Matrix<Scalar, -1, 1>& qd,
                  Eigen::Matrix<Scalar, -1, 1>& Uplus, Eigen::Matrix<Scalar, -1, 1>& Uminus) {
  if (static_cast<Eigen::Index>(motors.size()) != qd.size())
    throw std::invalid_argument("torqueBounds: " + std::to_string(motors.size()) + " motors but " +
                                std::to_string(qd.size()) + " joint velocities");
  Uplus.resize(qd.size());
  Uminus.resize(qd.size());
  for (Eigen::Index i = 0; i < qd.size(); ++i) {
    const Motor& motor = motors[static_cast<size_t>(i)];
    const double K1 = motor.stallTorque;                      // N·m
    const double K2 = motor.stallTorque / motor.noLoadSpeed;  // N·m·s/rad
    const Scalar slope = K2 * qd(i);
    Uplus(i) = K1 - slope;
    Uminus(i) = -K1 - slope;
  }
}

}  // namespace payload
