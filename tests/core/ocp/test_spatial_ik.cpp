// Position-only inverse kinematics of a spatial arm (core/ocp/SpatialInverseKinematics) on the
// PUMA 560 of models/puma560: random configurations within the URDF's ranges give reachable
// points; the solver must put the payload point there to 1e-6 m or say it cannot. The check
// uses its own forward kinematics, composed here from the model's joint placements and axes
// (T_i = T_{i−1} · placement_i · motion_i(q_i)), not core's.

#include "core/ocp/SpatialInverseKinematics.hpp"
#include "tests/support/LoadProblem.hpp"

#include <gtest/gtest.h>
#include <Eigen/Geometry>

#include <random>

using namespace payload;

namespace {

Eigen::Vector3d payloadByHand(const RobotModel& model, const Eigen::VectorXd& q) {
  Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
  for (int i = 0; i < model.dof(); ++i) {
    const Joint& j = model.joints[static_cast<size_t>(i)];
    T = T * j.placement;
    if (j.type == JointType::Prismatic)
      T.translate(j.axis * q(i));
    else
      T.rotate(Eigen::AngleAxisd(q(i), j.axis));
  }
  return T * model.payloadOffset;  // m, world
}

TEST(SpatialInverseKinematics, ReachesRandomReachablePointsOfPuma560) {
  const OptimalControlProblem p = payload::testing::loadProblem("models/puma560/puma560.json");
  const RobotModel& model = *p.model;
  std::mt19937 random(12345);
  int reached = 0;
  const int points = 100;
  for (int k = 0; k < points; ++k) {
    Eigen::VectorXd q(model.dof());
    for (int i = 0; i < model.dof(); ++i) {
      const Joint& j = model.joints[static_cast<size_t>(i)];
      q(i) = std::uniform_real_distribution<double>(j.lower, j.upper)(random);
    }
    const Eigen::Vector3d target = payloadByHand(model, q);
    for (bool limits : {false, true}) {
      SpatialIkOptions options;
      options.jointLimits = limits;
      const SpatialIkResult r = spatialInverseKinematics(model, target, p.q0, options);
      EXPECT_LE(r.iterations, options.maxIterations);
      if (!r.ok) {
        EXPECT_FALSE(r.why.empty());
        EXPECT_GT(r.residual, 1e-6);
        continue;
      }
      EXPECT_LE((payloadByHand(model, r.q) - target).norm(), 1e-6) << k;
      EXPECT_NEAR(r.residual, (payloadByHand(model, r.q) - target).norm(), 1e-12);
      if (limits) {
        for (int i = 0; i < model.dof(); ++i) {
          EXPECT_GE(r.q(i), model.joints[static_cast<size_t>(i)].lower);
          EXPECT_LE(r.q(i), model.joints[static_cast<size_t>(i)].upper);
        }
      } else {
        ++reached;
      }
    }
  }
  // Every point is reachable by construction; a local minimum may still stop the iteration.
  EXPECT_GE(reached, points * 95 / 100) << reached << " of " << points;
}

TEST(SpatialInverseKinematics, SaysAFarPointIsUnreachable) {
  const OptimalControlProblem p = payload::testing::loadProblem("models/puma560/puma560.json");
  const SpatialIkResult r = spatialInverseKinematics(*p.model, Eigen::Vector3d(2.0, 2.0, 2.0), p.q0);
  EXPECT_FALSE(r.ok);
  EXPECT_GT(r.residual, 1.0);  // m: the arm reaches about 0.9 m
  EXPECT_NE(r.why.find("no joint position"), std::string::npos) << r.why;
  const SpatialIkResult same = spatialInverseKinematics(*p.model, Eigen::Vector3d(2.0, 2.0, 2.0), p.q0);
  EXPECT_EQ(same.q, r.q);  // deterministic
  EXPECT_FALSE(spatialInverseKinematics(*p.model, Eigen::Vector3d(NAN, 0.0, 0.0), p.q0).ok);
}

}  // namespace
