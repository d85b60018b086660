#pragma once

// Closed-form dynamics of a planar two-link arm in a vertical plane with a point payload
// at the tip of link 2: the textbook Lagrangian model D(q) q̈ + C(q, q̇) + G(q) = U
// (the seed paper's Eq. 1) for the arm of its Table 1. Used to show the chain from core
// to a plot, and later as an independent expectation for the general URDF dynamics.

#include <Eigen/Core>

#include <vector>

namespace payload {

struct PlanarTwoLinkParameters {
  double L1 = 1.0;    // m, length of link 1
  double L2 = 1.0;    // m, length of link 2
  double lc1 = 0.5;   // m, joint 1 to centre of mass of link 1
  double lc2 = 0.5;   // m, joint 2 to centre of mass of link 2
  double m1 = 2.0;    // kg
  double m2 = 2.0;    // kg
  double I1 = 0.166;  // kg·m², about the centre of mass of link 1
  double I2 = 0.166;  // kg·m², about the centre of mass of link 2
  double g = 9.81;    // m/s², along world −Z
};

// q1 from the world X axis towards +Z, q2 relative to link 1 (rad); mp in kg.
Eigen::Matrix2d planarTwoLinkMassMatrix(const PlanarTwoLinkParameters& p, const Eigen::Vector2d& q,
                                        double mp);
Eigen::Vector2d planarTwoLinkCoriolis(const PlanarTwoLinkParameters& p, const Eigen::Vector2d& q,
                                      const Eigen::Vector2d& qd, double mp);
Eigen::Vector2d planarTwoLinkGravity(const PlanarTwoLinkParameters& p, const Eigen::Vector2d& q, double mp);

// Tip (payload point) position in the arm's X–Z plane, m.
Eigen::Vector2d planarTwoLinkTip(const PlanarTwoLinkParameters& p, const Eigen::Vector2d& q);

// Gravity torque G(q) over a sweep of q1 at fixed q2: the skeleton's first plot.
struct GravitySweep {
  std::vector<double> q1Degrees;  // deg
  std::vector<double> G1;         // N·m, joint 1
  std::vector<double> G2;         // N·m, joint 2
};
GravitySweep planarTwoLinkGravitySweep(const PlanarTwoLinkParameters& p, double q2Degrees, double mp,
                                       double q1FromDegrees, double q1ToDegrees, int samples);

}  // namespace payload
