// The closed-form two-link model against independent expectations: gravity torque as the
// gradient of the potential energy (from link positions), and the mass matrix as the
// Hessian of the kinetic energy (from link velocities).
#include "core/model/PlanarTwoLink.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <random>

namespace {

using payload::PlanarTwoLinkParameters;

// Potential energy from the heights of the link centres and the tip, J.
double potentialEnergy(const PlanarTwoLinkParameters& p, const Eigen::Vector2d& q, double mp) {
  const double z1 = p.lc1 * std::sin(q(0));
  const double z2 = p.L1 * std::sin(q(0)) + p.lc2 * std::sin(q(0) + q(1));
  const double zt = p.L1 * std::sin(q(0)) + p.L2 * std::sin(q(0) + q(1));
  return p.g * (p.m1 * z1 + p.m2 * z2 + mp * zt);
}

// Kinetic energy from the velocities of the link centres, the link rotations and the tip, J.
double kineticEnergy(const PlanarTwoLinkParameters& p, const Eigen::Vector2d& q, const Eigen::Vector2d& qd,
                     double mp) {
  const double w1 = qd(0), w12 = qd(0) + qd(1);
  const Eigen::Vector2d v1 = p.lc1 * w1 * Eigen::Vector2d(-std::sin(q(0)), std::cos(q(0)));
  const Eigen::Vector2d e1 = p.L1 * w1 * Eigen::Vector2d(-std::sin(q(0)), std::cos(q(0)));
  const Eigen::Vector2d d12(-std::sin(q(0) + q(1)), std::cos(q(0) + q(1)));
  const Eigen::Vector2d v2 = e1 + p.lc2 * w12 * d12;
  const Eigen::Vector2d vt = e1 + p.L2 * w12 * d12;
  return 0.5 * (p.m1 * v1.squaredNorm() + p.I1 * w1 * w1 + p.m2 * v2.squaredNorm() + p.I2 * w12 * w12 +
                mp * vt.squaredNorm());
}

TEST(PlanarTwoLink, GravityIsGradientOfPotentialEnergy) {
  const PlanarTwoLinkParameters p;
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> angle(-3.0, 3.0), mass(0.0, 8.0);
  for (int trial = 0; trial < 50; ++trial) {
    const Eigen::Vector2d q(angle(rng), angle(rng));
    const double mp = mass(rng);
    const double h = 1e-6;
    for (int i = 0; i < 2; ++i) {
      Eigen::Vector2d qp = q, qm = q;
      qp(i) += h;
      qm(i) -= h;
      const double dV = (potentialEnergy(p, qp, mp) - potentialEnergy(p, qm, mp)) / (2 * h);
      EXPECT_NEAR(payload::planarTwoLinkGravity(p, q, mp)(i), dV, 1e-6);
    }
  }
}

TEST(PlanarTwoLink, MassMatrixGivesKineticEnergy) {
  const PlanarTwoLinkParameters p;
  std::mt19937 rng(11);
  std::uniform_real_distribution<double> angle(-3.0, 3.0), rate(-5.0, 5.0), mass(0.0, 8.0);
  for (int trial = 0; trial < 50; ++trial) {
    const Eigen::Vector2d q(angle(rng), angle(rng)), qd(rate(rng), rate(rng));
    const double mp = mass(rng);
    const Eigen::Matrix2d D = payload::planarTwoLinkMassMatrix(p, q, mp);
    EXPECT_NEAR(0.5 * qd.dot(D * qd), kineticEnergy(p, q, qd, mp), 1e-10);
  }
}

TEST(PlanarTwoLink, TipReachesThePapersEndpoints) {
  // Korayem & Nikoobin (2009): q0 = (60°, −120°) gives p0 = (1, 0); qf = (120°, −60°) gives pf = (0, 1.73).
  const PlanarTwoLinkParameters p;
  const double deg = M_PI / 180.0;
  const Eigen::Vector2d p0 = payload::planarTwoLinkTip(p, {60 * deg, -120 * deg});
  const Eigen::Vector2d pf = payload::planarTwoLinkTip(p, {120 * deg, -60 * deg});
  EXPECT_NEAR(p0.x(), 1.0, 1e-12);
  EXPECT_NEAR(p0.y(), 0.0, 1e-12);
  EXPECT_NEAR(pf.x(), 0.0, 1e-12);
  EXPECT_NEAR(pf.y(), std::sqrt(3.0), 1e-12);
}

TEST(PlanarTwoLink, GravitySweepSamplesTheRange) {
  const PlanarTwoLinkParameters p;
  const auto sweep = payload::planarTwoLinkGravitySweep(p, -60.0, 1.0, -90.0, 90.0, 181);
  ASSERT_EQ(sweep.q1Degrees.size(), 181u);
  EXPECT_DOUBLE_EQ(sweep.q1Degrees.front(), -90.0);
  EXPECT_DOUBLE_EQ(sweep.q1Degrees.back(), 90.0);
  // At q1 = 60°, q2 = −60° link 2 is horizontal: G2 = g (m2 lc2 + mp L2) = 9.81·2 N·m.
  EXPECT_NEAR(sweep.G2[150], 9.81 * 2.0, 1e-12);
  EXPECT_THROW(payload::planarTwoLinkGravitySweep(p, 0.0, 0.0, 0.0, 1.0, 1), std::invalid_argument);
}

}  // namespace
