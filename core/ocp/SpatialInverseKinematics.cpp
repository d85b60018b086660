#include "core/ocp/SpatialInverseKinematics.hpp"

#include "core/dynamics/DynamicsData.hpp"
#include "core/dynamics/Kinematics.hpp"

#include <Eigen/Dense>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <stdexcept>

namespace payload {

namespace {

constexpr double kLambdaMin = 1e-12;  // m: below, the step is Gauss–Newton's to round-off
constexpr double kLambdaMax = 1e3;    // m: above, no step shortens e (a local minimum of |e|)

std::string format(const char* pattern, double a, double b = 0.0) {
  char buffer[256];
  std::snprintf(buffer, sizeof buffer, pattern, a, b);
  return buffer;
}

}  // namespace

SpatialIkResult spatialInverseKinematics(const RobotModel& model, const Eigen::Vector3d& target,
                                         const Eigen::VectorXd& start, const SpatialIkOptions& options) {
  const int n = model.dof();
  if (start.size() != n)
    throw std::invalid_argument("spatialInverseKinematics: start needs one entry per joint");
  SpatialIkResult out;
  if (!target.allFinite() || !start.allFinite()) {
    out.why = "the point or the start configuration is not a finite number";
    out.q = start;
    return out;
  }
  Eigen::VectorXd lower(n), upper(n);
  for (int i = 0; i < n; ++i) {
    const Joint& j = model.joints[static_cast<std::size_t>(i)];
    const bool limited = options.jointLimits && j.hasPositionLimits && j.type != JointType::Continuous;
    lower(i) = limited ? j.lower : -std::numeric_limits<double>::infinity();
    upper(i) = limited ? j.upper : std::numeric_limits<double>::infinity();
  }
  auto project = [&](Eigen::VectorXd& q) { q = q.cwiseMax(lower).cwiseMin(upper); };

  const DynamicsModel dynamics(model);
  DynamicsData<double> data(dynamics);
  Eigen::Matrix3Xd J(3, n);
  auto positionAt = [&](const Eigen::VectorXd& q) -> Eigen::Vector3d {
    forwardKinematics(dynamics, data, q);
    return data.payloadPosition;  // m, world
  };

  out.q = start;
  project(out.q);
  Eigen::Vector3d e = target - positionAt(out.q);  // m
  double error = e.norm();
  double lambda = options.damping;  // m
  bool stuck = false;
  for (out.iterations = 0; out.iterations < options.maxIterations; ++out.iterations) {
    if (error <= options.tolerance) break;
    if (options.cancel && options.cancel->load()) {
      out.residual = error;
      out.why = "cancelled";
      return out;
    }
    payloadJacobian(dynamics, data, out.q, J);  // ṗ = J q̇, m per rad (or m per m)
    const Eigen::Matrix3d A = J * J.transpose() + lambda * lambda * Eigen::Matrix3d::Identity();
    Eigen::VectorXd step = J.transpose() * A.ldlt().solve(e);
    const double size = step.cwiseAbs().maxCoeff();
    if (!(size > 0.0)) {  // zero (or NaN) gradient: a singular configuration far from the point
      stuck = true;
      break;
    }
    if (size > options.maxStep) step *= options.maxStep / size;
    Eigen::VectorXd trial = out.q + step;
    project(trial);
    const Eigen::Vector3d eTrial = target - positionAt(trial);
    const double errorTrial = eTrial.norm();
    if (errorTrial < error) {  // accept, and trust the linear model more
      out.q = trial;
      e = eTrial;
      error = errorTrial;
      lambda = std::max(kLambdaMin, 0.5 * lambda);
    } else {  // reject, and damp harder (a shorter, more gradient-like step)
      lambda *= 4.0;
      if (lambda > kLambdaMax) {
        stuck = true;
        break;
      }
    }
  }
  out.residual = error;
  out.ok = error <= options.tolerance;
  if (!out.ok) {
    const std::string head =
        std::string("no joint position") + (options.jointLimits ? " within the joint ranges" : "");
    if (stuck)
      out.why =
          head + format(
                     " moves the payload point closer than %.3g m to it (a local minimum of the distance; "
                     "the point is likely out of reach)",
                     error);
    else
      out.why = head + format(" found in %.0f steps (closest %.3g m away)",
                              static_cast<double>(out.iterations), error);
  }
  return out;
}

}  // namespace payload
