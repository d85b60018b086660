// Motor data and the torque bounds of Eq. 24 against hand-computed values.
#include "core/model/MotorData.hpp"
#include "core/model/UrdfLoader.hpp"

#include <gtest/gtest.h>
#include <unsupported/Eigen/AutoDiff>

#include <cmath>
#include <limits>
#include <string>

namespace {

using payload::Motor;

std::string twolinkPath() { return std::string(PAYLOAD_SOURCE_DIR) + "/models/twolink/twolink.urdf"; }

TEST(MotorData, FromTwoLinkUrdfLimitsWithLog) {
  const auto model = payload::loadUrdfFile(twolinkPath());
  std::vector<std::string> log;
  const auto motors = payload::motorsFromUrdfLimits(model, &log);
  ASSERT_EQ(motors.size(), 2u);
  for (const Motor& m : motors) {
    EXPECT_DOUBLE_EQ(m.stallTorque, 104.0);  // Table 1
    EXPECT_DOUBLE_EQ(m.noLoadSpeed, 5.6);
    EXPECT_TRUE(m.fromUrdfLimits);
  }
  ASSERT_EQ(log.size(), 2u);
  EXPECT_EQ(log[0], "joint joint1: no motor entry, using URDF limit effort=104 velocity=5.6");
  EXPECT_EQ(log[1], "joint joint2: no motor entry, using URDF limit effort=104 velocity=5.6");
  EXPECT_NO_THROW(payload::validateMotors(model, motors));
}

TEST(MotorData, Eq24BoundsAtHandValues) {
  // τs = 104 N·m, ωm = 5.6 rad/s: K2 = 104/5.6 = 18.571428... N·m·s/rad.
  const std::vector<Motor> motors = {{104.0, 5.6}, {104.0, 5.6}, {50.0, 2.0}};
  Eigen::VectorXd qd(3);
  qd << 0.0, 2.8, -1.0;  // rad/s
  Eigen::VectorXd Uplus, Uminus;
  payload::torqueBounds(motors, qd, Uplus, Uminus);
  EXPECT_DOUBLE_EQ(Uplus(0), 104.0);
  EXPECT_DOUBLE_EQ(Uminus(0), -104.0);
  EXPECT_NEAR(Uplus(1), 52.0, 1e-12);     // half the no-load speed: half the stall torque
  EXPECT_NEAR(Uminus(1), -156.0, 1e-12);  // −104 − 52
  EXPECT_NEAR(Uplus(2), 75.0, 1e-12);     // 50 + 25
  EXPECT_NEAR(Uminus(2), -25.0, 1e-12);   // −50 + 25
  // At the no-load speed the motor can give no more positive torque.
  qd << 5.6, -5.6, 2.0;
  payload::torqueBounds(motors, qd, Uplus, Uminus);
  EXPECT_NEAR(Uplus(0), 0.0, 1e-12);
  EXPECT_NEAR(Uminus(1), 0.0, 1e-12);
  EXPECT_NEAR(Uplus(2), 0.0, 1e-12);

  const Eigen::VectorXd K1 = payload::stallTorques(motors);
  const Eigen::VectorXd K2 = payload::torqueSpeedSlopes(motors);
  EXPECT_DOUBLE_EQ(K1(2), 50.0);
  EXPECT_NEAR(K2(0), 104.0 / 5.6, 1e-13);
  EXPECT_DOUBLE_EQ(K2(2), 25.0);
  EXPECT_TRUE((Uplus - (K1 - K2.cwiseProduct(qd))).isZero(1e-12));
}

TEST(MotorData, BoundsWithAutoDiffCarryTheSlope) {
  using AD = Eigen::AutoDiffScalar<Eigen::VectorXd>;
  const std::vector<Motor> motors = {{104.0, 5.6}};
  Eigen::Matrix<AD, -1, 1> qd(1), Uplus, Uminus;
  qd(0) = AD(1.0, 1, 0);  // d/dq̇ seeded
  payload::torqueBounds(motors, qd, Uplus, Uminus);
  EXPECT_NEAR(Uplus(0).value(), 104.0 - 104.0 / 5.6, 1e-12);
  EXPECT_NEAR(Uplus(0).derivatives()(0), -104.0 / 5.6, 1e-12);
  EXPECT_NEAR(Uminus(0).derivatives()(0), -104.0 / 5.6, 1e-12);
}

TEST(MotorData, ValidationNamesTheJoint) {
  const double nan = std::numeric_limits<double>::quiet_NaN();
  for (const Motor& bad :
       {Motor{0.0, 1.0}, Motor{-1.0, 1.0}, Motor{1.0, 0.0}, Motor{nan, 1.0}, Motor{1.0, INFINITY}}) {
    try {
      payload::validateMotor(bad, "elbow");
      FAIL() << "accepted " << bad.stallTorque << " " << bad.noLoadSpeed;
    } catch (const payload::ModelError& error) {
      EXPECT_NE(std::string(error.what()).find("joint 'elbow'"), std::string::npos) << error.what();
    }
  }
  Eigen::VectorXd Uplus, Uminus;
  const Eigen::VectorXd twoVelocities = Eigen::VectorXd::Zero(2);
  EXPECT_THROW(payload::torqueBounds(std::vector<Motor>{{1.0, 1.0}}, twoVelocities, Uplus, Uminus),
               std::invalid_argument);
}

TEST(MotorData, MissingUrdfLimitNamesTheJoint) {
  // A continuous joint without <limit>: nothing to take the motor data from.
  const std::string xml =
      "<robot name=\"m\"><link name=\"base\"/><joint name=\"spin\" type=\"continuous\"><parent "
      "link=\"base\"/>"
      "<child link=\"rotor\"/></joint><link name=\"rotor\"><inertial><mass value=\"1\"/><inertia ixx=\"1\" "
      "iyy=\"1\" izz=\"1\" ixy=\"0\" ixz=\"0\" iyz=\"0\"/></inertial></link></robot>";
  const auto model = payload::loadUrdfString(xml, {}, "spin.urdf");
  try {
    payload::motorsFromUrdfLimits(model, nullptr);
    FAIL() << "no error";
  } catch (const payload::ModelError& error) {
    const std::string message = error.what();
    EXPECT_NE(message.find("spin.urdf"), std::string::npos) << message;
    EXPECT_NE(message.find("joint 'spin'"), std::string::npos) << message;
  }
}

}  // namespace
