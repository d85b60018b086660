#include "core/bvp/BvpSolution.hpp"

#include <algorithm>

namespace payload::bvp {

const char* statusName(BvpStatus status) {
  switch (status) {
    case BvpStatus::Converged:
      return "converged";
    case BvpStatus::SingularJacobian:
      return "singular_jacobian";
    case BvpStatus::NewtonStalled:
      return "newton_stalled";
    case BvpStatus::NodeCap:
      return "node_cap";
    case BvpStatus::IterationCap:
      return "iteration_cap";
    case BvpStatus::TimeCap:
      return "time_cap";
    case BvpStatus::Cancelled:
      return "cancelled";
    case BvpStatus::NonFinite:
      return "non_finite";
    case BvpStatus::BadInput:
      return "bad_input";
  }
  return "unknown";
}

const char* statusDescription(BvpStatus status) {
  switch (status) {
    case BvpStatus::Converged:
      return "converged";
    case BvpStatus::SingularJacobian:
      return "not converged: the Newton matrix is singular";
    case BvpStatus::NewtonStalled:
      return "not converged: Newton's method stalled";
    case BvpStatus::NodeCap:
      return "not converged: the mesh reached its node cap";
    case BvpStatus::IterationCap:
      return "not converged: the iteration cap was reached";
    case BvpStatus::TimeCap:
      return "not converged: the time cap was reached";
    case BvpStatus::Cancelled:
      return "cancelled";
    case BvpStatus::NonFinite:
      return "not converged: non-finite values appeared";
    case BvpStatus::BadInput:
      return "bad input";
  }
  return "unknown";
}

void hermite(double h, double s, const Eigen::Ref<const Eigen::VectorXd>& y0,
             const Eigen::Ref<const Eigen::VectorXd>& y1, const Eigen::Ref<const Eigen::VectorXd>& f0,
             const Eigen::Ref<const Eigen::VectorXd>& f1, Eigen::Ref<Eigen::VectorXd> value,
             Eigen::VectorXd* derivative) {
  const double s2 = s * s, s3 = s2 * s;
  const double h00 = 2 * s3 - 3 * s2 + 1, h10 = s3 - 2 * s2 + s, h01 = -2 * s3 + 3 * s2, h11 = s3 - s2;
  value = h00 * y0 + (h10 * h) * f0 + h01 * y1 + (h11 * h) * f1;
  if (derivative) {
    const double d00 = (6 * s2 - 6 * s) / h, d10 = 3 * s2 - 4 * s + 1, d01 = (-6 * s2 + 6 * s) / h,
                 d11 = 3 * s2 - 2 * s;
    *derivative = d00 * y0 + d10 * f0 + d01 * y1 + d11 * f1;
  }
}

int findInterval(const Eigen::VectorXd& mesh, double time) {
  const int n = static_cast<int>(mesh.size());
  if (n < 2) return 0;
  const double* begin = mesh.data();
  const double* it = std::upper_bound(begin, begin + n, time);
  const int i = static_cast<int>(it - begin) - 1;
  return std::clamp(i, 0, n - 2);
}

Eigen::VectorXd BvpSolution::sample(double time) const {
  Eigen::VectorXd value(dimension());
  if (nodes() == 0) return value;
  if (nodes() == 1) return y.col(0);
  const int i = findInterval(t, time);
  const double h = t(i + 1) - t(i);
  const double s = std::clamp((time - t(i)) / h, 0.0, 1.0);
  hermite(h, s, y.col(i), y.col(i + 1), yp.col(i), yp.col(i + 1), value);
  return value;
}

Eigen::VectorXd BvpSolution::sampleDerivative(double time) const {
  Eigen::VectorXd value(dimension()), derivative(dimension());
  if (nodes() < 2) return Eigen::VectorXd::Zero(dimension());
  const int i = findInterval(t, time);
  const double h = t(i + 1) - t(i);
  const double s = std::clamp((time - t(i)) / h, 0.0, 1.0);
  hermite(h, s, y.col(i), y.col(i + 1), yp.col(i), yp.col(i + 1), value, &derivative);
  return derivative;
}

}  // namespace payload::bvp
