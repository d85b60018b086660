#include "core/model/MotorData.hpp"

#include <cmath>
#include <sstream>

namespace payload {

namespace {

std::string number(double v) {
  std::ostringstream out;
  out << v;
  return out.str();
}

}  // namespace

void validateMotor(const Motor& motor, const std::string& jointName) {
  if (!std::isfinite(motor.stallTorque) || motor.stallTorque <= 0.0)
    throw ModelError("joint '" + jointName + "': motor stall torque must be a finite number > 0 (got " +
                     number(motor.stallTorque) + ")");
  if (!std::isfinite(motor.noLoadSpeed) || motor.noLoadSpeed <= 0.0)
    throw ModelError("joint '" + jointName + "': motor no-load speed must be a finite number > 0 (got " +
                     number(motor.noLoadSpeed) + ")");
}

void validateMotors(const RobotModel& model, const std::vector<Motor>& motors) {
  if (static_cast<int>(motors.size()) != model.dof())
    throw ModelError(model.sourceFile + ": " + std::to_string(motors.size()) + " motors for " +
                     std::to_string(model.dof()) + " joints");
  for (size_t i = 0; i < motors.size(); ++i) validateMotor(motors[i], model.joints[i].name);
}

std::vector<Motor> motorsFromUrdfLimits(const RobotModel& model, std::vector<std::string>* log) {
  std::vector<Motor> motors;
  motors.reserve(model.joints.size());
  for (const Joint& joint : model.joints) {
    if (!(joint.effort > 0.0) || !(joint.velocity > 0.0))
      throw ModelError(model.sourceFile + ": joint '" + joint.name +
                       "': no motor entry and no usable URDF <limit effort velocity> (effort=" +
                       number(joint.effort) + " velocity=" + number(joint.velocity) + ")");
    Motor motor{joint.effort, joint.velocity, true};
    validateMotor(motor, joint.name);
    if (log)
      log->push_back("joint " + joint.name + ": no motor entry, using URDF limit effort=" +
                     number(joint.effort) + " velocity=" + number(joint.velocity));
    motors.push_back(motor);
  }
  return motors;
}

Eigen::VectorXd stallTorques(const std::vector<Motor>& motors) {
  Eigen::VectorXd K1(static_cast<Eigen::Index>(motors.size()));
  for (size_t i = 0; i < motors.size(); ++i) K1(static_cast<Eigen::Index>(i)) = motors[i].stallTorque;
  return K1;
}

Eigen::VectorXd torqueSpeedSlopes(const std::vector<Motor>& motors) {
  Eigen::VectorXd K2(static_cast<Eigen::Index>(motors.size()));
  for (size_t i = 0; i < motors.size(); ++i)
    K2(static_cast<Eigen::Index>(i)) = motors[i].stallTorque / motors[i].noLoadSpeed;
  return K2;
}

}  // namespace payload
