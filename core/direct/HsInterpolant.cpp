#include "core/direct/HsInterpolant.hpp"

#include <algorithm>
#include <stdexcept>
#include <utility>

namespace payload::direct {

HsInterpolant::HsInterpolant(Eigen::VectorXd t, Eigen::MatrixXd q, Eigen::MatrixXd qd, Eigen::MatrixXd U,
                             Eigen::MatrixXd qdd)
    : t_(std::move(t)), q_(std::move(q)), qd_(std::move(qd)), U_(std::move(U)), qdd_(std::move(qdd)) {
  const long points = t_.size();
  if (points < 3 || points % 2 == 0 || q_.cols() != points || qd_.cols() != points || U_.cols() != points ||
      qdd_.cols() != points)
    throw std::invalid_argument(
        "Hermite-Simpson interpolant: 2N+1 collocation points of q, qd, U, qdd needed");
}

int HsInterpolant::intervalAt(double t) const {
  const int N = intervals();
  // The last node ≤ t among t_0 … t_{N−1}.
  int lo = 0, hi = N - 1;
  while (lo < hi) {
    const int mid = (lo + hi + 1) / 2;
    if (node(mid) <= t)
      lo = mid;
    else
      hi = mid - 1;
  }
  return lo;
}

void HsInterpolant::evaluate(int k, double s, Sample& out) const {
  const int a = 2 * k, m = 2 * k + 1, b = 2 * k + 2;
  const double h = width(k);
  // Cubic Hermite basis on [0, 1] and its σ-derivative.
  const double s2 = s * s, s3 = s2 * s;
  const double h00 = 2 * s3 - 3 * s2 + 1, h10 = s3 - 2 * s2 + s, h01 = -2 * s3 + 3 * s2, h11 = s3 - s2;
  const double d00 = 6 * s2 - 6 * s, d10 = 3 * s2 - 4 * s + 1, d01 = -6 * s2 + 6 * s, d11 = 3 * s2 - 2 * s;
  out.q = h00 * q_.col(a) + h * h10 * qd_.col(a) + h01 * q_.col(b) + h * h11 * qd_.col(b);
  out.dq = (d00 * q_.col(a) + d01 * q_.col(b)) / h + d10 * qd_.col(a) + d11 * qd_.col(b);
  out.qd = h00 * qd_.col(a) + h * h10 * qdd_.col(a) + h01 * qd_.col(b) + h * h11 * qdd_.col(b);
  out.dqd = (d00 * qd_.col(a) + d01 * qd_.col(b)) / h + d10 * qdd_.col(a) + d11 * qdd_.col(b);
  // Lagrange quadratic through σ = 0, ½, 1.
  const double la = 2.0 * (s - 0.5) * (s - 1.0), lm = -4.0 * s * (s - 1.0), lb = 2.0 * s * (s - 0.5);
  out.U = la * U_.col(a) + lm * U_.col(m) + lb * U_.col(b);
}

void HsInterpolant::evaluateAt(double t, Sample& out) const {
  const int k = intervalAt(t);
  evaluate(k, std::clamp((t - node(k)) / width(k), 0.0, 1.0), out);
}

}  // namespace payload::direct
