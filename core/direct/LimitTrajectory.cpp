#include "core/direct/LimitTrajectory.hpp"

#include "core/bvp/BvpSolution.hpp"
#include "core/dynamics/ForwardDynamics.hpp"
#include "core/ocp/HamiltonianSystem.hpp"

#include <algorithm>
#include <cmath>
#include <memory>
#include <stdexcept>
#include <vector>

namespace payload::direct {

namespace {

// λ at time t from its values at the interval midpoints tm_k: linear between them, linear
// extrapolation before the first and after the last.
Eigen::VectorXd costateAt(const Eigen::MatrixXd& lambda, const Eigen::VectorXd& tm, double t) {
  const int N = static_cast<int>(lambda.cols());
  if (N == 1) return lambda.col(0);
  const int k =
      std::clamp(static_cast<int>(std::upper_bound(tm.data(), tm.data() + N, t) - tm.data()) - 1, 0, N - 2);
  const double w = (t - tm(k)) / (tm(k + 1) - tm(k));
  return (1.0 - w) * lambda.col(k) + w * lambda.col(k + 1);
}

}  // namespace

std::shared_ptr<const RobotModel> limitModel(const OptimalControlProblem& problem) {
  if (!problem.model) throw std::invalid_argument("limit trajectory: the problem has no model");
  if (problem.gravityScale == 1.0) return problem.model;
  auto scaled = std::make_shared<RobotModel>(*problem.model);
  scaled->gravity *= problem.gravityScale;  // m/s², as the transcription used
  return scaled;
}

HsInterpolant limitMotion(const OptimalControlProblem& problem, const LimitResult& limit) {
  const int N = limit.intervals;
  if (N < 1 || limit.q.cols() != 2 * N + 1 || limit.t.size() != 2 * N + 1)
    throw std::invalid_argument("limit trajectory: the limit holds no mesh");
  const std::shared_ptr<const RobotModel> model = limitModel(problem);
  DynamicsWorkspace ws(*model);
  Eigen::MatrixXd qdd(problem.dof(), 2 * N + 1);
  Eigen::VectorXd a(problem.dof());
  for (int j = 0; j <= 2 * N; ++j) {
    forwardDynamics(ws, limit.q.col(j), limit.qd.col(j), limit.U.col(j), limit.mpLimit,
                    a);  // Eq. 5–6
    qdd.col(j) = a;
  }
  return HsInterpolant(limit.t, limit.q, limit.qd, limit.U, qdd);
}

Eigen::VectorXd limitSampleTimes(const LimitResult& limit, int uniform) {
  const int N = limit.intervals;
  if (N < 1 || limit.t.size() != 2 * N + 1) return {};
  const double tf = limit.t(2 * N);
  std::vector<double> t;
  for (int s = 0; s < std::max(2, uniform); ++s) t.push_back(tf * s / (std::max(2, uniform) - 1.0));
  for (int k = 0; k < N; ++k) {
    const double a = limit.t(2 * k), h = limit.t(2 * k + 2) - a;
    for (int q = 0; q < kSamplesPerInterval; ++q) t.push_back(a + h * q / kSamplesPerInterval);
  }
  std::sort(t.begin(), t.end());
  // Times closer than 1e-12 tf are one.
  std::vector<double> unique;
  for (double v : t)
    if (unique.empty() || v - unique.back() > 1e-12 * tf) unique.push_back(v);
  unique.back() = tf;
  return Eigen::Map<const Eigen::VectorXd>(unique.data(), static_cast<long>(unique.size()));
}

Trajectory sampleLimitTrajectory(const OptimalControlProblem& problem, const LimitResult& limit,
                                 int samples) {
  if (limit.intervals < 1 || samples < 2) return {};
  return sampleLimitTrajectory(problem, limit, Eigen::VectorXd::LinSpaced(samples, 0.0, problem.tf));
}

Trajectory sampleLimitTrajectory(const OptimalControlProblem& problem, const LimitResult& limit,
                                 const Eigen::VectorXd& times) {
  Trajectory out;
  const int N = limit.intervals;
  const int n = problem.dof();
  const int samples = static_cast<int>(times.size());
  if (N < 1 || samples < 2 || limit.q.cols() != 2 * N + 1) return out;
  const std::shared_ptr<const RobotModel> model = limitModel(problem);
  DynamicsWorkspace ws(*model);
  const double mp = limit.mpLimit;
  const Eigen::VectorXd K1 = problem.K1(), K2 = problem.K2();
  const HsInterpolant motion = limitMotion(problem, limit);
  const bool haveCostates = limit.lambda.rows() == 2 * n && limit.lambda.cols() == N;
  Eigen::VectorXd midpoints(N);
  for (int k = 0; k < N; ++k) midpoints(k) = limit.t(2 * k + 1);

  out.t = times;
  for (Eigen::MatrixXd* m : {&out.q, &out.qd, &out.U, &out.Uplus, &out.Uminus, &out.switching})
    m->resize(n, samples);
  out.switching.setConstant(NAN);
  out.lambda.resize(2 * n, samples);
  out.saturated.resize(n, samples);
  out.payload.resize(3, samples);
  out.H.resize(samples);
  HamiltonianSystem system(problem);
  HsInterpolant::Sample v;
  Eigen::VectorXd a(n);
  for (int s = 0; s < samples; ++s) {
    const double t = out.t(s);
    motion.evaluateAt(t, v);
    out.q.col(s) = v.q;
    out.qd.col(s) = v.qd;
    out.U.col(s) = v.U;
    for (int i = 0; i < n; ++i) {  // Eq. 24: U± = ±K1 − K2 q̇
      out.Uplus(i, s) = K1(i) - K2(i) * v.qd(i);
      out.Uminus(i, s) = -K1(i) - K2(i) * v.qd(i);
      const double tol = 1e-6 * K1(i);
      out.saturated(i, s) = v.U(i) >= out.Uplus(i, s) - tol ? 1 : v.U(i) <= out.Uminus(i, s) + tol ? -1 : 0;
    }
    out.payload.col(s) = system.payloadPosition(v.q);
    if (haveCostates) {
      out.lambda.col(s) = costateAt(limit.lambda, midpoints, t);
      forwardDynamics(ws, v.q, v.qd, v.U, mp, a);
      out.H(s) = out.lambda.col(s).head(n).dot(v.qd) + out.lambda.col(s).tail(n).dot(a);
    } else {
      out.lambda.col(s).setConstant(NAN);
      out.H(s) = NAN;
    }
  }
  return out;
}

}  // namespace payload::direct
