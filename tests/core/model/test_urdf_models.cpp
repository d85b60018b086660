// The shipped arm models: the PUMA 560 URDF against a standard-DH forward kinematics written
// here from the published table, and the three-link arm against its closed-form geometry.
#include "core/model/UrdfLoader.hpp"
#include "tests/core/model/ChainKinematics.hpp"

#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <numbers>
#include <random>
#include <string>

namespace {

using payload::RobotModel;
constexpr double kPi = std::numbers::pi;

std::string modelPath(const std::string& relative) {
  return std::string(PAYLOAD_SOURCE_DIR) + "/models/" + relative;
}

// PUMA 560 standard DH table (Armstrong, Khatib & Burdick 1986; Corke's Robotics Toolbox).
struct DhRow {
  double a, alpha, d;  // m, rad, m
};
constexpr std::array<DhRow, 6> kPumaDh = {{{0.0, kPi / 2, 0.0},
                                           {0.4318, 0.0, 0.0},
                                           {0.0203, -kPi / 2, 0.15005},
                                           {0.0, kPi / 2, 0.4318},
                                           {0.0, -kPi / 2, 0.0},
                                           {0.0, 0.0, 0.0}}};
// Published mass (kg), com r (m, DH frame i) and principal inertias (kg·m², DH frame i).
constexpr std::array<double, 6> kPumaMass = {0.001 /* assumed, see README */, 17.4, 4.8, 0.82, 0.34, 0.09};
const std::array<Eigen::Vector3d, 6> kPumaCom = {Eigen::Vector3d(0, 0, 0),
                                                 Eigen::Vector3d(-0.3638, 0.006, 0.2275),
                                                 Eigen::Vector3d(-0.0203, -0.0141, 0.070),
                                                 Eigen::Vector3d(0, 0.019, 0),
                                                 Eigen::Vector3d(0, 0, 0),
                                                 Eigen::Vector3d(0, 0, 0.032)};
const std::array<Eigen::Vector3d, 6> kPumaInertia = {
    Eigen::Vector3d(1e-4, 0.35, 1e-4),       Eigen::Vector3d(0.13, 0.524, 0.539),
    Eigen::Vector3d(0.066, 0.086, 0.0125),   Eigen::Vector3d(1.8e-3, 1.3e-3, 1.8e-3),
    Eigen::Vector3d(0.3e-3, 0.4e-3, 0.3e-3), Eigen::Vector3d(0.15e-3, 0.15e-3, 0.04e-3)};

// The textbook standard-DH link transform A = Rz(θ) Tz(d) Tx(a) Rx(α), written out.
Eigen::Matrix4d dhTransform(double theta, const DhRow& row) {
  const double ct = std::cos(theta), st = std::sin(theta), ca = std::cos(row.alpha), sa = std::sin(row.alpha);
  Eigen::Matrix4d A;
  A << ct, -st * ca, st * sa, row.a * ct,  //
      st, ct * ca, -ct * sa, row.a * st,   //
      0, sa, ca, row.d,                    //
      0, 0, 0, 1;
  return A;
}

TEST(UrdfPuma560, ChainAndPublishedParameters) {
  const RobotModel model = payload::loadUrdfFile(modelPath("puma560/puma560.urdf"));
  ASSERT_EQ(model.dof(), 6);
  EXPECT_EQ(model.tipLink, "flange");
  double total = 0;
  for (int i = 0; i < 6; ++i) {
    EXPECT_EQ(model.joints[i].type, payload::JointType::Revolute);
    EXPECT_NEAR(model.bodies[i].mass, kPumaMass[i], 1e-15);
    total += model.bodies[i].mass;
  }
  EXPECT_NEAR(total, 0.001 + 17.4 + 4.8 + 0.82 + 0.34 + 0.09, 1e-12);
  EXPECT_NEAR(model.joints[0].upper, 160 * kPi / 180, 1e-12);
  EXPECT_NEAR(model.joints[1].lower, -45 * kPi / 180, 1e-12);
  EXPECT_DOUBLE_EQ(model.joints[1].effort, 186.4);
  EXPECT_TRUE(model.payloadOffset.isZero(0.0));  // flange = DH frame 6 origin
}

TEST(UrdfPuma560, ForwardKinematicsComAndInertiaMatchDhAtRandomQ) {
  const RobotModel model = payload::loadUrdfFile(modelPath("puma560/puma560.urdf"));
  std::mt19937 rng(560);
  std::uniform_real_distribution<double> angle(-kPi, kPi);
  for (int trial = 0; trial < 100; ++trial) {
    Eigen::VectorXd q(6);
    for (int i = 0; i < 6; ++i) q(i) = angle(rng);
    const auto frames = payload::test::chainFrames(model, q);
    Eigen::Matrix4d dh = Eigen::Matrix4d::Identity();  // world → DH frame i
    for (int i = 0; i < 6; ++i) {
      dh = dh * dhTransform(q(i), kPumaDh[i]);
      const Eigen::Matrix3d Rdh = dh.topLeftCorner<3, 3>();
      // Centre of mass in the world, both ways.
      const Eigen::Vector3d comDh = Rdh * kPumaCom[i] + dh.topRightCorner<3, 1>();
      const Eigen::Vector3d comUrdf = frames[i] * model.bodies[i].com;
      EXPECT_LT((comDh - comUrdf).norm(), 1e-12) << "body " << i;
      // Inertia tensor about the com in world axes, both ways.
      const Eigen::Matrix3d Idh = Rdh * kPumaInertia[i].asDiagonal() * Rdh.transpose();
      const Eigen::Matrix3d Iurdf =
          frames[i].linear() * model.bodies[i].inertiaAtCom * frames[i].linear().transpose();
      EXPECT_LT((Idh - Iurdf).cwiseAbs().maxCoeff(), 1e-12) << "body " << i;
      // The joint axis of joint i is z of DH frame i−1, i.e. of the body frame after Rz(q).
      const Eigen::Vector3d axisUrdf = frames[i].linear() * model.joints[i].axis;
      Eigen::Matrix4d previous = dh * dhTransform(q(i), kPumaDh[i]).inverse();
      EXPECT_LT((axisUrdf - previous.block<3, 1>(0, 2)).norm(), 1e-12) << "joint " << i;
    }
    // The flange (= body 6 frame here, F6 = identity): full pose.
    const Eigen::Matrix4d flange = frames[5].matrix();
    EXPECT_LT((flange - dh).cwiseAbs().maxCoeff(), 1e-12) << "trial " << trial;
    EXPECT_LT((payload::test::payloadPoint(model, q) - dh.topRightCorner<3, 1>()).norm(), 1e-12);
  }
}

TEST(UrdfPuma560, ZeroPoseFlangePositionFromTheTable) {
  // At q = 0 the standard-DH PUMA reaches x = a2 + a3, y = −d3, z = d4: frame 1's z
  // axis (along which d3 is measured) is world −y, since α1 = +π/2 (the Toolbox's qz pose).
  const RobotModel model = payload::loadUrdfFile(modelPath("puma560/puma560.urdf"));
  const Eigen::Vector3d p = payload::test::payloadPoint(model, Eigen::VectorXd::Zero(6));
  EXPECT_NEAR(p.x(), 0.4318 + 0.0203, 1e-12);
  EXPECT_NEAR(p.y(), -0.15005, 1e-12);
  EXPECT_NEAR(p.z(), 0.4318, 1e-12);
}

TEST(UrdfThreeLink, GeometryAndMasses) {
  const RobotModel model = payload::loadUrdfFile(modelPath("threelink/threelink.urdf"));
  ASSERT_EQ(model.dof(), 3);
  EXPECT_TRUE(model.joints[0].axis.isApprox(Eigen::Vector3d::UnitZ(), 1e-15));
  EXPECT_TRUE(model.joints[1].axis.isApprox(-Eigen::Vector3d::UnitY(), 1e-15));
  EXPECT_TRUE(model.joints[2].axis.isApprox(-Eigen::Vector3d::UnitY(), 1e-15));
  EXPECT_NEAR(model.bodies[0].mass + model.bodies[1].mass + model.bodies[2].mass, 10.0, 1e-12);
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> angle(-kPi, kPi);
  for (int trial = 0; trial < 20; ++trial) {
    const Eigen::Vector3d q(angle(rng), angle(rng), angle(rng));
    // Spherical-coordinate closed form: reach r in the vertical plane at waist angle q0.
    const double r = 0.5 * std::cos(q(1)) + 0.5 * std::cos(q(1) + q(2));
    const double z = 0.3 + 0.5 * std::sin(q(1)) + 0.5 * std::sin(q(1) + q(2));
    const Eigen::Vector3d expected(r * std::cos(q(0)), r * std::sin(q(0)), z);
    EXPECT_LT((payload::test::payloadPoint(model, q) - expected).norm(), 1e-12);
  }
}

}  // namespace
