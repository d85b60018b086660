#pragma once

// Models for the dynamics tests and benchmarks: the paper's two-link arm built in code, a
// random spatial chain, and the URDF arms in models/ through the loader.

#include "core/model/PlanarTwoLink.hpp"
#include "core/model/RobotModel.hpp"
#include "core/model/UrdfLoader.hpp"

#include <Eigen/Geometry>

#include <random>
#include <string>

namespace payload::testmodels {

// The seed paper's Table 1 arm: axes (0, −1, 0) so q1 turns X towards +Z, joint 2 at
// x = L1, centres of mass at x = lc, I about y, payload at x = L2 of body 2.
inline RobotModel makeTwoLinkModel(const PlanarTwoLinkParameters& p = {}) {
  RobotModel m;
  m.name = "twolink-in-code";
  m.gravity = Eigen::Vector3d(0.0, 0.0, -p.g);
  m.joints.resize(2);
  m.bodies.resize(2);
  for (int i = 0; i < 2; ++i) {
    m.joints[i].name = std::string("joint").append(std::to_string(i + 1));
    m.joints[i].axis = Eigen::Vector3d(0.0, -1.0, 0.0);
  }
  m.joints[1].placement.translation() = Eigen::Vector3d(p.L1, 0.0, 0.0);
  m.bodies[0].mass = p.m1;
  m.bodies[0].com = Eigen::Vector3d(p.lc1, 0.0, 0.0);
  m.bodies[0].inertiaAtCom = Eigen::Vector3d(0.001, p.I1, p.I1).asDiagonal();
  m.bodies[1].mass = p.m2;
  m.bodies[1].com = Eigen::Vector3d(p.lc2, 0.0, 0.0);
  m.bodies[1].inertiaAtCom = Eigen::Vector3d(0.001, p.I2, p.I2).asDiagonal();
  m.payloadOffset = Eigen::Vector3d(p.L2, 0.0, 0.0);
  return m;
}

inline Eigen::Matrix3d randomRotation(std::mt19937& rng) {
  std::normal_distribution<double> nd(0.0, 1.0);
  Eigen::Quaterniond qn(nd(rng), nd(rng), nd(rng), nd(rng));
  return qn.normalized().toRotationMatrix();
}

// A spatial chain with random axes, placements and physical inertias; every third joint
// prismatic when withPrismatic.
inline RobotModel makeRandomSpatialModel(int n, unsigned seed, bool withPrismatic = false) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> u(-1.0, 1.0), mass(0.5, 5.0), moment(0.01, 0.2);
  RobotModel m;
  m.name = std::string("random-spatial-").append(std::to_string(n));
  m.joints.resize(n);
  m.bodies.resize(n);
  for (int i = 0; i < n; ++i) {
    Joint& j = m.joints[i];
    j.name = std::string("j").append(std::to_string(i));
    j.type = (withPrismatic && i % 3 == 1) ? JointType::Prismatic : JointType::Revolute;
    j.axis = Eigen::Vector3d(u(rng), u(rng), u(rng)).normalized();
    j.placement.linear() = randomRotation(rng);
    j.placement.translation() = 0.3 * Eigen::Vector3d(u(rng), u(rng), u(rng));
    BodyInertia& b = m.bodies[i];
    b.mass = mass(rng);
    b.com = 0.2 * Eigen::Vector3d(u(rng), u(rng), u(rng));
    // Principal moments from a box keep the triangle inequality.
    const double x = moment(rng), y = moment(rng), z = moment(rng);
    const Eigen::Vector3d principal(y + z, x + z, x + y);
    const Eigen::Matrix3d Rb = randomRotation(rng);
    b.inertiaAtCom = Rb * principal.asDiagonal() * Rb.transpose();
  }
  m.payloadOffset = 0.2 * Eigen::Vector3d(u(rng), u(rng), u(rng));
  return m;
}

// models/<name>/<name>.urdf through the URDF loader (payload at the tip link's origin).
inline RobotModel loadRepoModel(const std::string& name) {
  return loadUrdfFile(std::string(PAYLOAD_SOURCE_DIR) + "/models/" + name + "/" + name + ".urdf");
}

}  // namespace payload::testmodels
