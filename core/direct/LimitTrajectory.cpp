#include "core/direct/LimitTrajectory.hpp"

#include "core/bvp/BvpSolution.hpp"
#include "core/dynamics/ForwardDynamics.hpp"
#include "core/ocp/HamiltonianSystem.hpp"

#include <algorithm>
#include <cmath>
#include <memory>
#include <stdexcept>

namespace payload::direct {

namespace {

// λ at time t from its values at the midpoints (k + ½)·h: linear between them, linear
// extrapolation before the first and after the last.
Eigen::VectorXd costateAt(const Eigen::MatrixXd& lambda, double h, double t) {
  const int N = static_cast<int>(lambda.cols());
  if (N == 1) return lambda.col(0);
  const double u = t / h - 0.5;  // midpoint index coordinate
  const int k = std::clamp(static_cast<int>(std::floor(u)), 0, N - 2);
  const double w = u - k;
  return (1.0 - w) * lambda.col(k) + w * lambda.col(k + 1);
}

}  // namespace

Trajectory sampleLimitTrajectory(const OptimalControlProblem& problem, const LimitResult& limit,
                                 int samples) {
  Trajectory out;
  const int N = limit.intervals;
  const int n = problem.dof();
  if (N < 1 || samples < 2 || limit.q.cols() != 2 * N + 1) return out;
  if (!problem.model) throw std::invalid_argument("limit trajectory: the problem has no model");
  std::shared_ptr<const RobotModel> model = problem.model;
  if (problem.gravityScale != 1.0) {
    auto scaled = std::make_shared<RobotModel>(*problem.model);
    scaled->gravity *= problem.gravityScale;  // m/s², as the transcription used
    model = scaled;
  }
  DynamicsWorkspace ws(*model);
  const double tf = problem.tf;  // s
  const double h = tf / N;       // s, interval width
  const double mp = limit.mpLimit;
  const Eigen::VectorXd K1 = problem.K1(), K2 = problem.K2();

  // q̈ at the nodes (slopes of the q̇ interpolant), rad/s².
  Eigen::MatrixXd qdd(n, N + 1);
  Eigen::VectorXd a(n);
  for (int k = 0; k <= N; ++k) {
    forwardDynamics(*model, ws, limit.q.col(2 * k), limit.qd.col(2 * k), limit.U.col(2 * k), mp, a);
    qdd.col(k) = a;
  }
  const bool haveCostates = limit.lambda.rows() == 2 * n && limit.lambda.cols() == N;

  out.t = Eigen::VectorXd::LinSpaced(samples, 0.0, tf);
  for (Eigen::MatrixXd* m : {&out.q, &out.qd, &out.U, &out.Uplus, &out.Uminus, &out.switching})
    m->resize(n, samples);
  out.switching.setConstant(NAN);
  out.lambda.resize(2 * n, samples);
  out.saturated.resize(n, samples);
  out.payload.resize(3, samples);
  out.H.resize(samples);
  HamiltonianSystem system(problem);
  Eigen::VectorXd qv(n), qdv(n);
  for (int s = 0; s < samples; ++s) {
    const double t = out.t(s);
    const int k = std::clamp(static_cast<int>(std::floor(t / h)), 0, N - 1);
    const double sigma = std::clamp((t - k * h) / h, 0.0, 1.0);
    const int pa = 2 * k, pm = 2 * k + 1, pb = 2 * k + 2;
    bvp::hermite(h, sigma, limit.q.col(pa), limit.q.col(pb), limit.qd.col(pa), limit.qd.col(pb), qv);
    bvp::hermite(h, sigma, limit.qd.col(pa), limit.qd.col(pb), qdd.col(k), qdd.col(k + 1), qdv);
    // Quadratic (Lagrange) through U at σ = 0, ½, 1.
    const double la = 2.0 * (sigma - 0.5) * (sigma - 1.0);
    const double lm = -4.0 * sigma * (sigma - 1.0);
    const double lb = 2.0 * sigma * (sigma - 0.5);
    out.q.col(s) = qv;
    out.qd.col(s) = qdv;
    out.U.col(s) = la * limit.U.col(pa) + lm * limit.U.col(pm) + lb * limit.U.col(pb);
    for (int i = 0; i < n; ++i) {  // Eq. 24: U± = ±K1 − K2 q̇
      out.Uplus(i, s) = K1(i) - K2(i) * qdv(i);
      out.Uminus(i, s) = -K1(i) - K2(i) * qdv(i);
      // The bounds hold at the collocation points; in an interval where a motor switches
      // between U+ and U− the quadratic overshoots them, so it is clipped (Eq. 11).
      out.U(i, s) = std::clamp(out.U(i, s), out.Uminus(i, s), out.Uplus(i, s));
      const double tol = 1e-6 * K1(i);
      out.saturated(i, s) = out.U(i, s) >= out.Uplus(i, s) - tol    ? 1
                            : out.U(i, s) <= out.Uminus(i, s) + tol ? -1
                                                                    : 0;
    }
    out.payload.col(s) = system.payloadPosition(qv);
    if (haveCostates) {
      out.lambda.col(s) = costateAt(limit.lambda, h, t);
      forwardDynamics(*model, ws, qv, qdv, out.U.col(s), mp, a);
      out.H(s) = out.lambda.col(s).head(n).dot(qdv) + out.lambda.col(s).tail(n).dot(a);
    } else {
      out.lambda.col(s).setConstant(NAN);
      out.H(s) = NAN;
    }
  }
  return out;
}

}  // namespace payload::direct
