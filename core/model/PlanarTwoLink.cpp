#include "core/model/PlanarTwoLink.hpp"

#include <cmath>
#include <numbers>
#include <stdexcept>

namespace payload {

namespace {
constexpr double kRadPerDeg = std::numbers::pi / 180.0;
}

Eigen::Matrix2d planarTwoLinkMassMatrix(const PlanarTwoLinkParameters& p, const Eigen::Vector2d& q,
                                        double mp) {
  // Link 2 with the tip mass: mass m2 + mp, first moment m2·lc2 + mp·L2 about joint 2,
  // inertia about joint 2 I2 + m2·lc2² + mp·L2².
  const double c2 = std::cos(q(1));
  const double a = p.I1 + p.m1 * p.lc1 * p.lc1 + (p.m2 + mp) * p.L1 * p.L1;
  const double b = p.I2 + p.m2 * p.lc2 * p.lc2 + mp * p.L2 * p.L2;
  const double h = (p.m2 * p.lc2 + mp * p.L2) * p.L1;
  Eigen::Matrix2d D;
  D(0, 0) = a + b + 2.0 * h * c2;
  D(0, 1) = b + h * c2;
  D(1, 0) = D(0, 1);
  D(1, 1) = b;
  return D;
}

Eigen::Vector2d planarTwoLinkCoriolis(const PlanarTwoLinkParameters& p, const Eigen::Vector2d& q,
                                      const Eigen::Vector2d& qd, double mp) {
  const double h = (p.m2 * p.lc2 + mp * p.L2) * p.L1 * std::sin(q(1));
  return {-h * (2.0 * qd(0) * qd(1) + qd(1) * qd(1)), h * qd(0) * qd(0)};
}

Eigen::Vector2d planarTwoLinkGravity(const PlanarTwoLinkParameters& p, const Eigen::Vector2d& q, double mp) {
  const double c1 = std::cos(q(0));
  const double c12 = std::cos(q(0) + q(1));
  const double g2 = p.g * (p.m2 * p.lc2 + mp * p.L2) * c12;
  const double g1 = p.g * (p.m1 * p.lc1 + (p.m2 + mp) * p.L1) * c1 + g2;
  return {g1, g2};
}

Eigen::Vector2d planarTwoLinkTip(const PlanarTwoLinkParameters& p, const Eigen::Vector2d& q) {
  return {p.L1 * std::cos(q(0)) + p.L2 * std::cos(q(0) + q(1)),
          p.L1 * std::sin(q(0)) + p.L2 * std::sin(q(0) + q(1))};
}

GravitySweep planarTwoLinkGravitySweep(const PlanarTwoLinkParameters& p, double q2Degrees, double mp,
                                       double q1FromDegrees, double q1ToDegrees, int samples) {
  if (samples < 2) throw std::invalid_argument("gravity sweep: samples must be at least 2");
  GravitySweep sweep;
  sweep.q1Degrees.reserve(samples);
  sweep.G1.reserve(samples);
  sweep.G2.reserve(samples);
  for (int k = 0; k < samples; ++k) {
    const double q1 = q1FromDegrees + (q1ToDegrees - q1FromDegrees) * k / (samples - 1);
    const Eigen::Vector2d G = planarTwoLinkGravity(p, {q1 * kRadPerDeg, q2Degrees * kRadPerDeg}, mp);
    sweep.q1Degrees.push_back(q1);
    sweep.G1.push_back(G(0));
    sweep.G2.push_back(G(1));
  }
  return sweep;
}

}  // namespace payload
