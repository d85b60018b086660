// Planar inverse kinematics against the general forward kinematics of core/dynamics (an
// independent computation from the URDF's frames): IK then FK returns the point to 1e-9 m
// for both elbows and for a three-link arm; unreachable points are refused with the
// distance and the reach in the message; non-planar arms are recognised as such.
#include "core/model/PlanarInverseKinematics.hpp"

#include "core/dynamics/DynamicsData.hpp"
#include "core/dynamics/Kinematics.hpp"
#include "core/model/PlanarTwoLink.hpp"
#include "core/model/UrdfLoader.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <random>

using namespace payload;

namespace {

std::string modelPath(const std::string& relative) {
  return std::string(PAYLOAD_SOURCE_DIR) + "/models/" + relative;
}

// World payload point by core's forward kinematics.
Eigen::Vector3d payloadAt(const RobotModel& model, const Eigen::VectorXd& q) {
  const DynamicsModel dynamics(model);
  DynamicsData<double> data(dynamics);
  forwardKinematics<double>(dynamics, data, q);
  return data.payloadPosition;
}

Eigen::Vector3d elbowAt(const RobotModel& model, const Eigen::VectorXd& q) {
  const DynamicsModel dynamics(model);
  DynamicsData<double> data(dynamics);
  forwardKinematics<double>(dynamics, data, q);
  return bodyFrame(data, 1).translation();
}

// A planar three-link arm turning about world −y, lifted off the x–z plane by 0.1 m along
// the axis at the second joint (which must not matter).
RobotModel threeLinkPlanar() {
  RobotModel m;
  m.name = "three-link planar";
  const double lengths[3] = {0.5, 0.4, 0.3};  // m
  for (int i = 0; i < 3; ++i) {
    Joint j;
    j.name = std::string(1, 'j').append(std::to_string(i + 1));  // not "j" + …: GCC 12 -Wrestrict false positive
    j.axis = Eigen::Vector3d(0, -1, 0);
    j.placement = Eigen::Isometry3d::Identity();
    if (i > 0) j.placement.translation() = Eigen::Vector3d(lengths[i - 1], i == 1 ? 0.1 : 0.0, 0.0);
    j.hasPositionLimits = true;
    j.lower = -3.0;
    j.upper = 3.0;
    m.joints.push_back(j);
    BodyInertia b;
    b.mass = 1.0;
    m.bodies.push_back(b);
  }
  m.payloadOffset = Eigen::Vector3d(lengths[2], 0, 0);
  return m;
}

TEST(PlanarIk, TwoLinkArmIsPlanarInXz) {
  const RobotModel model = loadUrdfFile(modelPath("twolink/twolink.urdf"));
  const auto arm = planarArmOf(model);
  ASSERT_TRUE(arm);
  EXPECT_TRUE(arm->xz);
  EXPECT_EQ(arm->dof(), 2);
  EXPECT_NEAR(arm->minReach, 0.0, 1e-12);  // L1 = L2 = 1 m (Table 1)
  EXPECT_NEAR(arm->maxReach, 2.0, 1e-12);
  // Its in-plane FK is the paper's closed form.
  const Eigen::Vector2d q(0.7, -1.1);
  EXPECT_LT((arm->tip(q) - planarTwoLinkTip(PlanarTwoLinkParameters{}, q)).norm(), 1e-12);
}

TEST(PlanarIk, TwoLinkRoundTripBothElbows) {
  const RobotModel model = loadUrdfFile(modelPath("twolink/twolink.urdf"));
  const auto arm = planarArmOf(model);
  ASSERT_TRUE(arm);
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> radius(0.05, 1.999), angle(-3.1, 3.1);
  for (int trial = 0; trial < 200; ++trial) {
    const double r = radius(rng), a = angle(rng);
    const Eigen::Vector2d target(r * std::cos(a), r * std::sin(a));  // (x, z), m
    const PlanarIkResult up = planarInverseKinematics(*arm, target, Elbow::Up);
    const PlanarIkResult down = planarInverseKinematics(*arm, target, Elbow::Down);
    ASSERT_TRUE(up.ok) << up.why;
    ASSERT_TRUE(down.ok) << down.why;
    for (const PlanarIkResult* s : {&up, &down}) {
      const Eigen::Vector3d p = payloadAt(model, s->q);
      EXPECT_NEAR(p.x(), target.x(), 1e-9);
      EXPECT_NEAR(p.z(), target.y(), 1e-9);
    }
    // Two distinct solutions (away from full stretch), the elbow-up one's elbow higher.
    EXPECT_GT(std::abs(std::remainder(up.q(1) - down.q(1), 2 * M_PI)), 1e-3);
    EXPECT_GE(elbowAt(model, up.q).z(), elbowAt(model, down.q).z() - 1e-12);
  }
}

TEST(PlanarIk, GuessPicksTheNearestWholeTurn) {
  const RobotModel model = loadUrdfFile(modelPath("twolink/twolink.urdf"));  // limits ±2π
  const auto arm = planarArmOf(model);
  const Eigen::Vector2d target = arm->tip(Eigen::Vector2d(0.3, 0.8));
  const PlanarIkResult near = planarInverseKinematics(*arm, target, Elbow::Up, Eigen::Vector2d(0.3, 0.8));
  const PlanarIkResult shifted =
      planarInverseKinematics(*arm, target, Elbow::Up, Eigen::Vector2d(0.3 - 2 * M_PI, 0.8));
  ASSERT_TRUE(near.ok && shifted.ok);
  EXPECT_NEAR(near.q(0) - shifted.q(0), 2 * M_PI, 1e-9);
}

TEST(PlanarIk, UnreachablePointIsRefusedWithTheReach) {
  const RobotModel model = loadUrdfFile(modelPath("twolink/twolink.urdf"));
  const auto arm = planarArmOf(model);
  const PlanarIkResult r = planarInverseKinematics(*arm, Eigen::Vector2d(1.5, 2.0), Elbow::Up);
  EXPECT_FALSE(r.ok);
  EXPECT_NE(r.why.find("point is 2.50 m from the shoulder"), std::string::npos) << r.why;
  EXPECT_NE(r.why.find("reaches 0.00–2.00 m"), std::string::npos) << r.why;

  // A hole in the middle: links 1.0 and 0.4 m reach 0.6–1.4 m.
  RobotModel unequal = model;
  unequal.payloadOffset *= 0.4;  // the tip point 0.4 m from joint 2 instead of 1 m
  const auto arm2 = planarArmOf(unequal);
  ASSERT_TRUE(arm2);
  const PlanarIkResult inside = planarInverseKinematics(*arm2, Eigen::Vector2d(0.3, 0.0), Elbow::Down);
  EXPECT_FALSE(inside.ok);
  EXPECT_NE(inside.why.find("point is 0.30 m from the shoulder; the arm reaches 0.60–1.40 m"),
            std::string::npos)
      << inside.why;
}

TEST(PlanarIk, JointLimitsRefuseAnElbow) {
  RobotModel model = loadUrdfFile(modelPath("twolink/twolink.urdf"));
  model.joints[1].lower = 0.0;  // rad: the elbow bends one way only
  model.joints[1].upper = 3.0;
  const auto arm = planarArmOf(model);
  const Eigen::Vector2d target(1.2, 0.3);
  const PlanarIkResult a = planarInverseKinematics(*arm, target, Elbow::Up);
  const PlanarIkResult b = planarInverseKinematics(*arm, target, Elbow::Down);
  EXPECT_NE(a.ok, b.ok);  // exactly one elbow has q2 in [0, 3]
  const PlanarIkResult& refused = a.ok ? b : a;
  EXPECT_NE(refused.why.find("outside its joint limits"), std::string::npos) << refused.why;
  const PlanarIkResult& solved = a.ok ? a : b;
  EXPECT_GE(solved.q(1), 0.0);
  EXPECT_NEAR((payloadAt(model, solved.q) - Eigen::Vector3d(1.2, 0, 0.3)).norm(), 0.0, 1e-9);
}

TEST(PlanarIk, ThreeLinkDampedLeastSquaresRoundTrip) {
  const RobotModel model = threeLinkPlanar();
  const auto arm = planarArmOf(model);
  ASSERT_TRUE(arm);
  EXPECT_NEAR(arm->maxReach, 1.2, 1e-12);
  EXPECT_NEAR(arm->minReach, 0.0, 1e-12);
  std::mt19937 rng(11);
  std::uniform_real_distribution<double> joint(-1.5, 1.5);
  for (int trial = 0; trial < 50; ++trial) {
    // A reachable point: the tip of a random configuration; start elsewhere.
    const Eigen::Vector3d qTrue(joint(rng), joint(rng), joint(rng));
    const Eigen::Vector3d p = payloadAt(model, qTrue);
    const Eigen::Vector2d target(p.x(), p.z());
    const PlanarIkResult s = planarInverseKinematics(*arm, target, Elbow::Up, Eigen::Vector3d(0.1, 0.2, 0.3));
    ASSERT_TRUE(s.ok) << s.why;
    EXPECT_LE(s.iterations, PlanarIkOptions{}.maxIterations);
    const Eigen::Vector3d back = payloadAt(model, s.q);
    EXPECT_NEAR(back.x(), target.x(), 1e-9);
    EXPECT_NEAR(back.z(), target.y(), 1e-9);
  }
  EXPECT_FALSE(planarInverseKinematics(*arm, Eigen::Vector2d(1.3, 0.0), Elbow::Up).ok);
}

TEST(PlanarIk, SpatialArmsAreNotPlanar) {
  EXPECT_FALSE(planarArmOf(loadUrdfFile(modelPath("puma560/puma560.urdf"))));
  EXPECT_FALSE(planarArmOf(loadUrdfFile(modelPath("threelink/threelink.urdf"))));
}

}  // namespace
