#include "widgets/ArmGeometry.hpp"

#include "core/dynamics/DynamicsData.hpp"
#include "core/dynamics/Kinematics.hpp"
#include "core/ocp/OcpResult.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <random>

namespace payload::widgets {

ArmGeometry::ArmGeometry(std::shared_ptr<const RobotModel> model)
    : model_(std::move(model)),
      dynamics_(DynamicsModel::build(*model_)),
      data_(std::make_unique<DynamicsData<double>>(*dynamics_)) {}

ArmGeometry::~ArmGeometry() = default;

std::vector<Eigen::Vector3d> ArmGeometry::stickPoints(const Eigen::VectorXd& q) const {
  forwardKinematics<double>(*dynamics_, *data_, q);
  std::vector<Eigen::Vector3d> points{Eigen::Vector3d::Zero()};
  for (int i = 0; i < model_->dof(); ++i) points.push_back(bodyFrame(*data_, i).translation());
  points.push_back(data_->payloadPosition);
  return points;
}

std::vector<Eigen::Isometry3d> ArmGeometry::bodyFrames(const Eigen::VectorXd& q) const {
  forwardKinematics<double>(*dynamics_, *data_, q);
  std::vector<Eigen::Isometry3d> frames;
  for (int i = 0; i < model_->dof(); ++i) frames.push_back(bodyFrame(*data_, i));
  return frames;
}

const std::vector<std::vector<Eigen::Vector2d>>& ArmGeometry::workspaceOutline() const {
  if (outlineDone_) return outline_;
  outlineDone_ = true;
  // Polar envelope about the root: the farthest and nearest payload point per angle bin.
  constexpr int bins = 180;
  std::vector<double> rMax(bins, -1.0), rMin(bins, INFINITY);
  const int n = model_->dof();
  auto range = [&](int i) -> std::pair<double, double> {
    const Joint& j = model_->joints[static_cast<size_t>(i)];
    if (j.hasPositionLimits && j.type != JointType::Continuous) return {j.lower, j.upper};
    return {-std::numbers::pi, std::numbers::pi};
  };
  auto add = [&](const Eigen::VectorXd& q) {
    forwardKinematics<double>(*dynamics_, *data_, q);
    const Eigen::Vector3d& p = data_->payloadPosition;
    const double r = std::hypot(p.x(), p.z());
    const double a = std::atan2(p.z(), p.x());
    const int b =
        std::clamp(static_cast<int>((a + std::numbers::pi) / (2 * std::numbers::pi) * bins), 0, bins - 1);
    rMax[static_cast<size_t>(b)] = std::max(rMax[static_cast<size_t>(b)], r);
    rMin[static_cast<size_t>(b)] = std::min(rMin[static_cast<size_t>(b)], r);
  };
  Eigen::VectorXd q(n);
  if (n <= 2) {
    const int m = n == 1 ? 2000 : 300;
    for (int a = 0; a < m; ++a)
      for (int b = 0; b < (n == 2 ? m : 1); ++b) {
        q(0) = range(0).first + (range(0).second - range(0).first) * a / (m - 1);
        if (n == 2) q(1) = range(1).first + (range(1).second - range(1).first) * b / (m - 1);
        add(q);
      }
  } else {
    std::mt19937 random(7);
    std::uniform_real_distribution<double> u(0.0, 1.0);
    for (int s = 0; s < 60000; ++s) {
      for (int i = 0; i < n; ++i) q(i) = range(i).first + (range(i).second - range(i).first) * u(random);
      add(q);
    }
  }
  std::vector<Eigen::Vector2d> outer, inner;
  bool hole = true;
  for (int b = 0; b < bins; ++b) {
    if (rMax[static_cast<size_t>(b)] < 0) continue;
    const double a = -std::numbers::pi + (b + 0.5) * 2 * std::numbers::pi / bins;
    const Eigen::Vector2d dir(std::cos(a), std::sin(a));
    outer.push_back(rMax[static_cast<size_t>(b)] * dir);
    inner.push_back(rMin[static_cast<size_t>(b)] * dir);
    hole = hole && rMin[static_cast<size_t>(b)] > 0.02 * rMax[static_cast<size_t>(b)];
  }
  if (!outer.empty()) {
    outer.push_back(outer.front());
    outline_.push_back(outer);
    if (hole) {
      inner.push_back(inner.front());
      outline_.push_back(inner);
    }
  }
  return outline_;
}

Eigen::VectorXd configurationAt(const Trajectory& trajectory, double t) {
  const Eigen::Index m = trajectory.t.size();
  if (m == 0) return {};
  if (t <= trajectory.t(0)) return trajectory.q.col(0);
  if (t >= trajectory.t(m - 1)) return trajectory.q.col(m - 1);
  const auto* begin = trajectory.t.data();
  const Eigen::Index k = std::upper_bound(begin, begin + m, t) - begin;  // t(k−1) ≤ t < t(k)
  const double s = (t - trajectory.t(k - 1)) / (trajectory.t(k) - trajectory.t(k - 1));
  return (1.0 - s) * trajectory.q.col(k - 1) + s * trajectory.q.col(k);
}

}  // namespace payload::widgets
