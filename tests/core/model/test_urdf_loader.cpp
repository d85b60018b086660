// URDF → RobotModel: the paper's two-link arm, fixed-joint merging against closed forms, and
// the chain options (tip link, payload offset, prismatic and continuous joints).
#include "core/model/PlanarTwoLink.hpp"
#include "core/model/UrdfLoader.hpp"
#include "tests/core/model/ChainKinematics.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <iomanip>
#include <numbers>
#include <random>
#include <sstream>
#include <string>

namespace {

using payload::JointType;
using payload::RobotModel;
using payload::UrdfOptions;

constexpr double kDeg = std::numbers::pi / 180.0;

std::string twolinkPath() { return std::string(PAYLOAD_SOURCE_DIR) + "/models/twolink/twolink.urdf"; }

TEST(UrdfTwoLink, ChainMassesInertiasAxesLimits) {
  const RobotModel model = payload::loadUrdfFile(twolinkPath());
  ASSERT_EQ(model.dof(), 2);
  EXPECT_EQ(model.name, "twolink");
  EXPECT_EQ(model.rootLink, "base_link");
  EXPECT_EQ(model.tipLink, "tip");
  EXPECT_EQ(model.sourceFile, twolinkPath());
  const char* names[] = {"joint1", "joint2"};
  const char* children[] = {"link1", "link2"};
  for (size_t i = 0; i < 2; ++i) {
    const auto& joint = model.joints[i];
    EXPECT_EQ(joint.name, names[i]);
    EXPECT_EQ(joint.childLink, children[i]);
    EXPECT_EQ(joint.type, JointType::Revolute);
    EXPECT_TRUE(joint.axis.isApprox(Eigen::Vector3d(0, -1, 0), 1e-15));
    EXPECT_DOUBLE_EQ(joint.effort, 104.0);  // Table 1 stall torque
    EXPECT_DOUBLE_EQ(joint.velocity, 5.6);  // Table 1 no-load speed
    EXPECT_TRUE(joint.hasPositionLimits);
    EXPECT_NEAR(joint.upper, 2 * std::numbers::pi, 1e-12);
    EXPECT_NEAR(joint.lower, -2 * std::numbers::pi, 1e-12);
    const auto& body = model.bodies[i];
    EXPECT_DOUBLE_EQ(body.mass, 2.0);
    EXPECT_TRUE(body.com.isApprox(Eigen::Vector3d(0.5, 0, 0), 1e-15));
    EXPECT_NEAR(body.inertiaAtCom(1, 1), 0.166, 1e-15);  // about the rotation axis
    EXPECT_NEAR(body.inertiaAtCom(0, 0), 0.001, 1e-15);
    EXPECT_NEAR(body.inertiaAtCom(2, 2), 0.166, 1e-15);
    EXPECT_NEAR(body.inertiaAtCom(0, 1), 0.0, 1e-15);
  }
  EXPECT_TRUE(model.joints[0].placement.isApprox(Eigen::Isometry3d::Identity(), 1e-15));
  EXPECT_TRUE(model.joints[1].placement.translation().isApprox(Eigen::Vector3d(1, 0, 0), 1e-15));
  EXPECT_TRUE(model.payloadOffset.isApprox(Eigen::Vector3d(1, 0, 0), 1e-15));  // tip of link 2
  EXPECT_TRUE(model.gravity.isApprox(Eigen::Vector3d(0, 0, -9.81), 1e-15));
}

TEST(UrdfTwoLink, TipReachesThePapersEndPoints) {
  const RobotModel model = payload::loadUrdfFile(twolinkPath());
  // Eq. 28 (minus signs restored, see the reading notes): p0 = (1, 0), pf = (0, 1.73).
  const Eigen::Vector3d p0 = payload::test::payloadPoint(model, Eigen::Vector2d(60 * kDeg, -120 * kDeg));
  const Eigen::Vector3d pf = payload::test::payloadPoint(model, Eigen::Vector2d(120 * kDeg, -60 * kDeg));
  EXPECT_NEAR(p0.x(), 1.0, 1e-12);
  EXPECT_NEAR(p0.y(), 0.0, 1e-12);
  EXPECT_NEAR(p0.z(), 0.0, 1e-12);
  EXPECT_NEAR(pf.x(), 0.0, 1e-12);
  EXPECT_NEAR(pf.y(), 0.0, 1e-12);
  EXPECT_NEAR(pf.z(), std::sqrt(3.0), 1e-12);
}

TEST(UrdfTwoLink, TipMatchesPlanarClosedFormAtRandomAngles) {
  const RobotModel model = payload::loadUrdfFile(twolinkPath());
  const payload::PlanarTwoLinkParameters p;
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> angle(-std::numbers::pi, std::numbers::pi);
  for (int k = 0; k < 50; ++k) {
    const Eigen::Vector2d q(angle(rng), angle(rng));
    const Eigen::Vector3d tip = payload::test::payloadPoint(model, q);
    const Eigen::Vector2d expected = payload::planarTwoLinkTip(p, q);
    EXPECT_NEAR(tip.x(), expected.x(), 1e-12);
    EXPECT_NEAR(tip.z(), expected.y(), 1e-12);
    // Centre of mass of link 2 at mid-link in the plane as well.
    const Eigen::Vector3d c2 = payload::test::chainFrames(model, q)[1] * model.bodies[1].com;
    EXPECT_NEAR(c2.x(), std::cos(q(0)) + 0.5 * std::cos(q(0) + q(1)), 1e-12);
    EXPECT_NEAR(c2.z(), std::sin(q(0)) + 0.5 * std::sin(q(0) + q(1)), 1e-12);
  }
}

TEST(UrdfTwoLink, ExplicitTipAndPayloadOffsetAndGravity) {
  UrdfOptions options;
  options.tipLink = "link2";
  options.payloadOffset = Eigen::Vector3d(0.25, 0, 0);  // m, in link2's frame
  options.gravity = Eigen::Vector3d(0, 0, -1.62);
  const RobotModel model = payload::loadUrdfFile(twolinkPath(), options);
  EXPECT_EQ(model.tipLink, "link2");
  EXPECT_TRUE(model.payloadOffset.isApprox(Eigen::Vector3d(0.25, 0, 0), 1e-15));
  EXPECT_TRUE(model.gravity.isApprox(options.gravity, 1e-15));

  options.tipLink = "tip";  // tip link frame is 1 m along link 2: offsets add
  const RobotModel atTip = payload::loadUrdfFile(twolinkPath(), options);
  EXPECT_TRUE(atTip.payloadOffset.isApprox(Eigen::Vector3d(1.25, 0, 0), 1e-15));
}

// ---- Fixed-joint merging against the closed form of a uniform box ----

// Uniform box of mass m (kg) and edges a, b, c (m) along x, y, z: inertia about its centre.
Eigen::Vector3d boxInertia(double m, double a, double b, double c) {
  return Eigen::Vector3d(m * (b * b + c * c), m * (a * a + c * c), m * (a * a + b * b)) / 12.0;
}

// Full precision, so the closed forms below hold to rounding.
std::string num(double v) {
  std::ostringstream out;
  out << std::setprecision(17) << v;
  return out.str();
}

std::string inertiaXml(double m, const Eigen::Vector3d& diag, const std::string& origin) {
  return "<inertial><origin " + origin + "/><mass value=\"" + num(m) + "\"/><inertia ixx=\"" + num(diag.x()) +
         "\" iyy=\"" + num(diag.y()) + "\" izz=\"" + num(diag.z()) +
         "\" ixy=\"0\" ixz=\"0\" iyz=\"0\"/></inertial>";
}

std::string revoluteTo(const std::string& child) {
  return "<joint name=\"j\" type=\"revolute\"><parent link=\"base\"/><child link=\"" + child +
         "\"/><axis xyz=\"0 0 1\"/><limit lower=\"-1\" upper=\"1\" effort=\"10\" velocity=\"2\"/></joint>";
}

TEST(UrdfMerge, BoxSplitByFixedJointEqualsWholeBox) {
  // The box: mass 3 kg, edges 0.8 × 0.2 × 0.1 m, from x = 0 to x = 0.8 of link "arm".
  const double m = 3.0, a = 0.8, b = 0.2, c = 0.1;
  const std::string whole = "<robot name=\"w\"><link name=\"base\"/>" + revoluteTo("arm") +
                            "<link name=\"arm\">" + inertiaXml(m, boxInertia(m, a, b, c), "xyz=\"0.4 0 0\"") +
                            "</link></robot>";
  // Two halves 0.4 m long; the second half's link is turned 90° about x by the fixed joint
  // (its y, z swap) and its inertial frame turned back by −90° about x.
  const Eigen::Vector3d half = boxInertia(m / 2, a / 2, b, c);
  const std::string split =
      "<robot name=\"s\"><link name=\"base\"/>" + revoluteTo("arm") + "<link name=\"arm\">" +
      inertiaXml(m / 2, half, "xyz=\"0.2 0 0\"") +
      "</link><joint name=\"glue\" type=\"fixed\"><parent link=\"arm\"/><child link=\"arm2\"/>"
      "<origin xyz=\"0.4 0 0\" rpy=\"1.5707963267948966 0 0\"/></joint><link name=\"arm2\">" +
      inertiaXml(m / 2, half, "xyz=\"0.2 0 0\" rpy=\"-1.5707963267948966 0 0\"") + "</link></robot>";
  const RobotModel w = payload::loadUrdfString(whole);
  const RobotModel s = payload::loadUrdfString(split);
  ASSERT_EQ(s.dof(), 1);
  EXPECT_EQ(s.tipLink, "arm2");
  EXPECT_NEAR(s.bodies[0].mass, m, 1e-12);
  EXPECT_TRUE(s.bodies[0].com.isApprox(Eigen::Vector3d(a / 2, 0, 0), 1e-12));
  const Eigen::Matrix3d expected = boxInertia(m, a, b, c).asDiagonal();
  EXPECT_TRUE(s.bodies[0].inertiaAtCom.isApprox(expected, 1e-9)) << s.bodies[0].inertiaAtCom;
  EXPECT_TRUE(w.bodies[0].inertiaAtCom.isApprox(expected, 1e-9));
}

TEST(UrdfMerge, RotatedInertialFrameIsRotatedIntoBodyAxes) {
  // A box whose long edge lies along the inertial frame's x, turned 90° about z: in the body
  // frame the long edge is along y, so the diagonal's x and y entries swap.
  const double m = 2.0, a = 0.6, b = 0.2, c = 0.1;
  const std::string xml =
      "<robot name=\"r\"><link name=\"base\"/>" + revoluteTo("arm") + "<link name=\"arm\">" +
      inertiaXml(m, boxInertia(m, a, b, c), "xyz=\"0 0.3 0\" rpy=\"0 0 1.5707963267948966\"") +
      "</link></robot>";
  const RobotModel model = payload::loadUrdfString(xml);
  const Eigen::Vector3d d = boxInertia(m, a, b, c);
  const Eigen::Matrix3d expected = Eigen::Vector3d(d.y(), d.x(), d.z()).asDiagonal();
  EXPECT_TRUE(model.bodies[0].inertiaAtCom.isApprox(expected, 1e-9)) << model.bodies[0].inertiaAtCom;
  EXPECT_TRUE(model.bodies[0].com.isApprox(Eigen::Vector3d(0, 0.3, 0), 1e-15));
}

TEST(UrdfMerge, TwoPointLikeMassesGiveParallelAxisInertia) {
  // Two equal cubes (mass m, edge e) at x = ±d from the body origin, the second on a fixed link:
  // combined com at 0, Iyy = Izz = 2·(m e²/6 + m d²), Ixx = 2·m e²/6.
  const double m = 1.5, e = 0.1, d = 0.5;
  const Eigen::Vector3d cube = boxInertia(m, e, e, e);
  const std::string xml = "<robot name=\"p\"><link name=\"base\"/>" + revoluteTo("a") + "<link name=\"a\">" +
                          inertiaXml(m, cube, "xyz=\"-0.5 0 0\"") +
                          "</link><joint name=\"f\" type=\"fixed\"><parent link=\"a\"/><child link=\"b\"/>"
                          "<origin xyz=\"0.5 0 0\" rpy=\"0.3 -0.7 1.1\"/></joint><link name=\"b\">" +
                          inertiaXml(m, cube, "xyz=\"0 0 0\" rpy=\"0.2 0.4 0.6\"") + "</link></robot>";
  const RobotModel model = payload::loadUrdfString(xml);
  EXPECT_NEAR(model.bodies[0].mass, 2 * m, 1e-15);
  EXPECT_NEAR(model.bodies[0].com.norm(), 0.0, 1e-12);
  const double Ie = m * e * e / 6.0;  // cube about any centroidal axis
  const Eigen::Matrix3d expected =
      Eigen::Vector3d(2 * Ie, 2 * (Ie + m * d * d), 2 * (Ie + m * d * d)).asDiagonal();
  EXPECT_TRUE(model.bodies[0].inertiaAtCom.isApprox(expected, 1e-9)) << model.bodies[0].inertiaAtCom;
}

TEST(UrdfMerge, WorldFixedLinksComposeIntoFirstPlacementAndFixedJointsBetweenBodies) {
  const std::string xml =
      "<robot name=\"c\"><link name=\"world\"/><joint name=\"mount\" type=\"fixed\"><parent link=\"world\"/>"
      "<child link=\"base\"/><origin xyz=\"0 0 0.5\" rpy=\"0 0 1.5707963267948966\"/></joint>"
      "<link name=\"base\">" +
      inertiaXml(10, Eigen::Vector3d(1, 1, 1), "xyz=\"0 0 0\"") + "</link>" +
      "<joint name=\"j1\" type=\"continuous\"><parent link=\"base\"/><child link=\"l1\"/>"
      "<origin xyz=\"0.1 0 0\"/><axis xyz=\"0 0 3\"/></joint><link name=\"l1\">" +
      inertiaXml(1, Eigen::Vector3d(0.01, 0.01, 0.01), "xyz=\"0 0 0\"") +
      "</link><joint name=\"bracket\" type=\"fixed\"><parent link=\"l1\"/><child link=\"l1b\"/>"
      "<origin xyz=\"0 0 0.2\"/></joint><link name=\"l1b\"/>"
      "<joint name=\"j2\" type=\"prismatic\"><parent link=\"l1b\"/><child link=\"l2\"/>"
      "<origin xyz=\"0.3 0 0\"/><axis xyz=\"1 1 0\"/><limit lower=\"0\" upper=\"0.4\" effort=\"50\" "
      "velocity=\"0.5\"/></joint><link name=\"l2\">" +
      inertiaXml(1, Eigen::Vector3d(0.01, 0.01, 0.01), "xyz=\"0 0 0\"") + "</link></robot>";
  const RobotModel model = payload::loadUrdfString(xml, {}, "chain.urdf");
  ASSERT_EQ(model.dof(), 2);
  EXPECT_EQ(model.rootLink, "world");
  EXPECT_EQ(model.joints[0].type, JointType::Continuous);
  EXPECT_FALSE(model.joints[0].hasPositionLimits);
  EXPECT_TRUE(model.joints[0].axis.isApprox(Eigen::Vector3d::UnitZ(), 1e-15));
  // world → base (0, 0, 0.5) turned 90° about z, then 0.1 m along base x = world y.
  EXPECT_TRUE(model.joints[0].placement.translation().isApprox(Eigen::Vector3d(0, 0.1, 0.5), 1e-12));
  EXPECT_EQ(model.joints[1].type, JointType::Prismatic);
  EXPECT_TRUE(model.joints[1].axis.isApprox(Eigen::Vector3d(1, 1, 0).normalized(), 1e-15));
  EXPECT_TRUE(model.joints[1].placement.translation().isApprox(Eigen::Vector3d(0.3, 0, 0.2), 1e-12));
  EXPECT_TRUE(model.joints[1].hasPositionLimits);
  EXPECT_DOUBLE_EQ(model.joints[1].upper, 0.4);
  // The prismatic joint moves its body along the normalised axis by q metres.
  Eigen::VectorXd q(2);
  q << 0.0, 0.2;
  const Eigen::Vector3d end = payload::test::chainFrames(model, q)[1].translation();
  const Eigen::Vector3d expected = Eigen::Vector3d(0, 0.1, 0.5) + Eigen::Vector3d(0, 0.3, 0.2) +
                                   0.2 * Eigen::Vector3d(-1, 1, 0).normalized();
  EXPECT_TRUE(end.isApprox(expected, 1e-12)) << end.transpose();
}

TEST(UrdfMerge, FixedSideBranchIsMergedIntoItsBody) {
  // A 1 kg sensor on a fixed side branch of link l1, 0.2 m along y: tip must be chosen.
  const std::string xml =
      "<robot name=\"b\"><link name=\"base\"/>" + revoluteTo("l1") + "<link name=\"l1\">" +
      inertiaXml(1, Eigen::Vector3d(0.01, 0.01, 0.01), "xyz=\"0 0 0\"") +
      "</link><joint name=\"sensor_mount\" type=\"fixed\"><parent link=\"l1\"/><child link=\"sensor\"/>"
      "<origin xyz=\"0 0.2 0\"/></joint><link name=\"sensor\">" +
      inertiaXml(1, Eigen::Vector3d(0.01, 0.01, 0.01), "xyz=\"0 0 0\"") +
      "</link><joint name=\"flange_mount\" type=\"fixed\"><parent link=\"l1\"/><child link=\"flange\"/>"
      "<origin xyz=\"0.5 0 0\"/></joint><link name=\"flange\"/></robot>";
  UrdfOptions options;
  options.tipLink = "flange";
  const RobotModel model = payload::loadUrdfString(xml, options);
  EXPECT_NEAR(model.bodies[0].mass, 2.0, 1e-15);
  EXPECT_TRUE(model.bodies[0].com.isApprox(Eigen::Vector3d(0, 0.1, 0), 1e-15));
  EXPECT_NEAR(model.bodies[0].inertiaAtCom(0, 0), 0.02 + 2 * 1 * 0.1 * 0.1, 1e-12);
  EXPECT_NEAR(model.bodies[0].inertiaAtCom(1, 1), 0.02, 1e-12);
  EXPECT_TRUE(model.payloadOffset.isApprox(Eigen::Vector3d(0.5, 0, 0), 1e-15));
}

}  // namespace
