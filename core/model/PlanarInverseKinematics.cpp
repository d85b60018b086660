#include "core/model/PlanarInverseKinematics.hpp"

#include <Eigen/Dense>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <numbers>

namespace payload {

namespace {

constexpr double kTwoPi = 2.0 * std::numbers::pi;
constexpr double kParallel = 1e-9;  // |a × b| below: parallel axes
constexpr double kAccept = 1e-9;    // m, a solution's largest accepted tip error

Eigen::Vector2d rotate(const Eigen::Vector2d& x, double angle) {
  const double c = std::cos(angle), s = std::sin(angle);
  return {c * x.x() - s * x.y(), s * x.x() + c * x.y()};
}

double angleOf(const Eigen::Vector2d& x) { return std::atan2(x.y(), x.x()); }

std::string format(const char* pattern, double a, double b = 0.0, double c = 0.0, double d = 0.0) {
  char buffer[256];
  std::snprintf(buffer, sizeof buffer, pattern, a, b, c, d);
  return buffer;
}

// q_i (rad) shifted by whole turns into [lower, upper], the shift nearest `near`; false when
// no shift fits.
bool intoLimits(double& q, double lower, double upper, double near) {
  if (!std::isfinite(lower) || !std::isfinite(upper)) {
    q += kTwoPi * std::round((near - q) / kTwoPi);
    return true;
  }
  double best = std::numeric_limits<double>::quiet_NaN();
  const double first = q + kTwoPi * std::ceil((lower - 1e-12 - q) / kTwoPi);
  for (double c = first; c <= upper + 1e-12; c += kTwoPi)
    if (std::isnan(best) || std::abs(c - near) < std::abs(best - near)) best = c;
  if (std::isnan(best)) return false;
  q = std::clamp(best, lower, upper);
  return true;
}

std::string degreesOutside(int joint, double q, double lower, double upper) {
  const double k = 180.0 / std::numbers::pi;
  return format("q%.0f = %.1f° is outside its joint limits [%.1f°, %.1f°]", joint + 1.0, q * k, lower * k,
                upper * k);
}

PlanarIkResult twoLink(const PlanarArm& arm, const Eigen::Vector2d& target, Elbow elbow,
                       const Eigen::VectorXd& guess) {
  PlanarIkResult out;
  const Eigen::Vector2d& d1 = arm.links[0];
  const Eigen::Vector2d& d2 = arm.links[1];
  const double l1 = d1.norm(), l2 = d2.norm();
  if (l1 == 0.0 || l2 == 0.0) {
    out.why = "a link of the arm has zero length in its plane";
    return out;
  }
  const Eigen::Vector2d d = target - arm.shoulder;
  const double r = d.norm();
  // Law of cosines: |d1 + R(θ2) d2|² = l1² + l2² + 2 l1 l2 cos(θ2 + β).
  const double cosine = std::clamp((r * r - l1 * l1 - l2 * l2) / (2.0 * l1 * l2), -1.0, 1.0);
  const double beta = angleOf(d2) - angleOf(d1);
  struct Candidate {
    double theta1, theta2;
    Eigen::Vector2d elbow;
  };
  Candidate c[2];
  for (int k = 0; k < 2; ++k) {
    const double phi = (k == 0 ? 1.0 : -1.0) * std::acos(cosine);
    c[k].theta2 = phi - beta;
    const Eigen::Vector2d w = d1 + rotate(d2, c[k].theta2);
    c[k].theta1 = r > 0.0 ? angleOf(d) - angleOf(w) : (guess.size() ? arm.sense[0] * guess(0) : 0.0);
    c[k].elbow = arm.shoulder + rotate(d1, c[k].theta1);
  }
  // Up: the elbow higher in v than the other solution's; level elbows: on the left of the
  // shoulder → target line.
  auto cross = [&](const Candidate& x) {
    const Eigen::Vector2d e = x.elbow - arm.shoulder;
    return d.x() * e.y() - d.y() * e.x();
  };
  int up = c[0].elbow.y() > c[1].elbow.y() ? 0 : 1;
  if (std::abs(c[0].elbow.y() - c[1].elbow.y()) < 1e-12) up = cross(c[0]) >= cross(c[1]) ? 0 : 1;
  const Candidate& pick = c[elbow == Elbow::Up ? up : 1 - up];
  out.q.resize(2);
  const double theta[2] = {pick.theta1, pick.theta2};
  for (int i = 0; i < 2; ++i) {
    double q = theta[i] / arm.sense[static_cast<size_t>(i)];
    const double near = guess.size() == 2 ? guess(i) : 0.0;
    if (!intoLimits(q, arm.lower[static_cast<size_t>(i)], arm.upper[static_cast<size_t>(i)], near)) {
      out.why =
          degreesOutside(i, q, arm.lower[static_cast<size_t>(i)], arm.upper[static_cast<size_t>(i)]) +
          (elbow == Elbow::Up ? " with the elbow up; try elbow down" : " with the elbow down; try elbow up");
      return out;
    }
    out.q(i) = q;
  }
  out.residual = (arm.tip(out.q) - target).norm();
  out.ok = out.residual <= kAccept;
  if (!out.ok) out.why = format("the closed form missed the point by %.3g m", out.residual);
  return out;
}

// Damped least squares: Δq = Jᵀ (J Jᵀ + λ² I)⁻¹ e, each step at most 0.5 rad, clamped to
// the joint limits.
PlanarIkResult dampedLeastSquares(const PlanarArm& arm, const Eigen::Vector2d& target,
                                  const Eigen::VectorXd& guess, const PlanarIkOptions& options) {
  const int n = arm.dof();
  PlanarIkResult out;
  out.q = guess.size() == n ? guess : Eigen::VectorXd::Zero(n);
  for (int i = 0; i < n; ++i)
    out.q(i) = std::clamp(out.q(i), arm.lower[static_cast<size_t>(i)], arm.upper[static_cast<size_t>(i)]);
  Eigen::Matrix2Xd J(2, n);
  for (out.iterations = 0; out.iterations < options.maxIterations; ++out.iterations) {
    const Eigen::Vector2d tip = arm.tip(out.q);
    const Eigen::Vector2d e = target - tip;
    out.residual = e.norm();
    if (out.residual <= options.tolerance) break;
    for (int k = 0; k < n; ++k) {
      const Eigen::Vector2d armToTip = tip - arm.jointPoint(out.q, k);
      J.col(k) = arm.sense[static_cast<size_t>(k)] * Eigen::Vector2d(-armToTip.y(), armToTip.x());
    }
    const double lambda = std::min(options.damping, out.residual);
    const Eigen::Matrix2d A = J * J.transpose() + lambda * lambda * Eigen::Matrix2d::Identity();
    Eigen::VectorXd step = J.transpose() * A.ldlt().solve(e);
    const double size = step.cwiseAbs().maxCoeff();
    if (size > 0.5) step *= 0.5 / size;
    out.q += step;
    for (int i = 0; i < n; ++i)
      out.q(i) = std::clamp(out.q(i), arm.lower[static_cast<size_t>(i)], arm.upper[static_cast<size_t>(i)]);
  }
  out.residual = (arm.tip(out.q) - target).norm();
  out.ok = out.residual <= kAccept;
  if (!out.ok)
    out.why = format("no joint angles within the limits found in %.0f iterations (closest %.3g m away)",
                     static_cast<double>(out.iterations), out.residual);
  return out;
}

}  // namespace

Eigen::Vector2d PlanarArm::toPlane(const Eigen::Vector3d& world) const {
  return {u.dot(world), v.dot(world)};
}

Eigen::Vector2d PlanarArm::jointPoint(const Eigen::VectorXd& q, int i) const {
  Eigen::Vector2d p = shoulder;
  double theta = 0.0;  // rad, the turn of body k in the plane
  for (int k = 0; k < i && k < dof(); ++k) {
    theta += sense[static_cast<size_t>(k)] * q(k);
    p += rotate(links[static_cast<size_t>(k)], theta);
  }
  return p;
}

Eigen::Vector2d PlanarArm::tip(const Eigen::VectorXd& q) const { return jointPoint(q, dof()); }

std::optional<PlanarArm> planarArmOf(const RobotModel& model) {
  const int n = model.dof();
  if (n == 0) return std::nullopt;
  // World frames of the joints at q = 0 (each joint's motion is the identity there).
  std::vector<Eigen::Isometry3d> frames;
  Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
  for (const Joint& j : model.joints) {
    if (j.type == JointType::Prismatic) return std::nullopt;
    T = T * j.placement;
    frames.push_back(T);
  }
  PlanarArm arm;
  arm.axis = (frames[0].linear() * model.joints[0].axis).normalized();
  for (int i = 1; i < n; ++i) {
    const Eigen::Vector3d w =
        (frames[static_cast<size_t>(i)].linear() * model.joints[static_cast<size_t>(i)].axis).normalized();
    if (w.cross(arm.axis).norm() > kParallel) return std::nullopt;
  }
  if (std::abs(std::abs(arm.axis.y()) - 1.0) < kParallel) {
    arm.u = Eigen::Vector3d::UnitX();
    arm.v = Eigen::Vector3d::UnitZ();
    arm.xz = true;
  } else {
    Eigen::Vector3d x = Eigen::Vector3d::UnitX() - arm.axis.x() * arm.axis;
    if (x.norm() < 0.1) x = Eigen::Vector3d::UnitZ() - arm.axis.z() * arm.axis;
    arm.u = x.normalized();
    arm.v = arm.axis.cross(arm.u);
  }
  const Eigen::Vector3d normal = arm.u.cross(arm.v);
  std::vector<Eigen::Vector2d> points;
  for (const auto& f : frames) points.push_back(arm.toPlane(f.translation()));
  points.push_back(arm.toPlane(frames.back() * model.payloadOffset));
  arm.shoulder = points.front();
  double total = 0.0, longest = 0.0;
  for (int i = 0; i < n; ++i) {
    const Joint& j = model.joints[static_cast<size_t>(i)];
    arm.links.push_back(points[static_cast<size_t>(i) + 1] - points[static_cast<size_t>(i)]);
    const Eigen::Vector3d w = frames[static_cast<size_t>(i)].linear() * j.axis;
    arm.sense.push_back(w.dot(normal) > 0.0 ? 1.0 : -1.0);
    const bool limited = j.hasPositionLimits && j.type != JointType::Continuous;
    arm.lower.push_back(limited ? j.lower : -std::numeric_limits<double>::infinity());
    arm.upper.push_back(limited ? j.upper : std::numeric_limits<double>::infinity());
    const double l = arm.links.back().norm();
    total += l;
    longest = std::max(longest, l);
  }
  arm.maxReach = total;
  arm.minReach = std::max(0.0, 2.0 * longest - total);
  return arm;
}

PlanarIkResult planarInverseKinematics(const PlanarArm& arm, const Eigen::Vector2d& target, Elbow elbow,
                                       const Eigen::VectorXd& guess, const PlanarIkOptions& options) {
  if (!target.allFinite()) {
    PlanarIkResult out;
    out.why = "the point is not a finite number";
    return out;
  }
  const double r = (target - arm.shoulder).norm();
  if (r > arm.maxReach * (1.0 + 1e-12) + 1e-12 || r < arm.minReach * (1.0 - 1e-12) - 1e-12) {
    PlanarIkResult out;
    out.why = format("point is %.2f m from the shoulder; the arm reaches %.2f–%.2f m", r, arm.minReach,
                     arm.maxReach);
    return out;
  }
  if (arm.dof() == 2) return twoLink(arm, target, elbow, guess);
  return dampedLeastSquares(arm, target, guess, options);
}

}  // namespace payload
