#include "core/direct/LimitReplay.hpp"

#include "core/bvp/BvpProblem.hpp"
#include "core/bvp/ShootingIntegrator.hpp"
#include "core/direct/LimitTrajectory.hpp"
#include "core/dynamics/ForwardDynamics.hpp"

#include <Eigen/SVD>

#include <algorithm>
#include <cmath>
#include <exception>
#include <memory>

namespace payload::direct {

namespace {

// ẋ = [q̇; q̈(q, q̇, U(t))] on one mesh interval, U the interval's quadratic: the arm alone.
// A BvpProblem only to use the CVODES segment integrator; boundary() is not used.
class ArmUnderTorque : public bvp::BvpProblem {
 public:
  ArmUnderTorque(std::shared_ptr<const RobotModel> model, const HsInterpolant& motion, double mp)
      : model_(std::move(model)), motion_(motion), mp_(mp), ws_(*model_), n_(model_->dof()) {
    d_.resize(n_);
  }
  int dimension() const override { return 2 * n_; }
  void setInterval(int k) { k_ = k; }
  void evaluate(double t, const Eigen::VectorXd& x, Eigen::VectorXd& f, Eigen::MatrixXd* J) override {
    const double sigma = std::clamp((t - motion_.node(k_)) / motion_.width(k_), 0.0, 1.0);
    motion_.evaluate(k_, sigma, sample_);
    const int n = n_;
    f.resize(2 * n);
    f.head(n) = x.tail(n);
    if (J) {
      forwardDynamicsDerivatives(ws_, x.head(n), x.tail(n), sample_.U, mp_, d_);
      f.tail(n) = d_.qdd;
      J->setZero(2 * n, 2 * n);
      J->block(0, n, n, n).setIdentity();
      J->block(n, 0, n, n) = d_.dqdd_dq;
      J->block(n, n, n, n) = d_.dqdd_dqd;
    } else {
      forwardDynamics(ws_, x.head(n), x.tail(n), sample_.U, mp_, qdd_);
      f.tail(n) = qdd_;
    }
  }
  void boundary(const Eigen::VectorXd&, const Eigen::VectorXd&, Eigen::VectorXd& g, Eigen::MatrixXd* A,
                Eigen::MatrixXd* B) override {
    g.setZero(2 * n_);
    if (A) A->setZero(2 * n_, 2 * n_);
    if (B) B->setZero(2 * n_, 2 * n_);
  }

 private:
  std::shared_ptr<const RobotModel> model_;
  const HsInterpolant& motion_;
  double mp_;
  DynamicsWorkspace ws_;
  int n_;
  int k_ = 0;
  HsInterpolant::Sample sample_;
  ForwardDynamicsDerivatives d_;
  Eigen::VectorXd qdd_;
};

// max(|q − q̃|) and max(|q̇ − q̇̃|) at t; with `perJoint`, max(|q_i − q̃_i|, |q̇_i − q̇̃_i|)
// folded into it joint by joint.
void deviation(const HsInterpolant& motion, int k, double t, const Eigen::VectorXd& x, double& dq,
               double& dqd, Eigen::VectorXd* perJoint = nullptr) {
  HsInterpolant::Sample s;
  motion.evaluate(k, std::clamp((t - motion.node(k)) / motion.width(k), 0.0, 1.0), s);
  const long n = s.q.size();
  dq = (x.head(n) - s.q).cwiseAbs().maxCoeff();
  dqd = (x.tail(n) - s.qd).cwiseAbs().maxCoeff();
  if (perJoint)
    for (long i = 0; i < n; ++i)
      (*perJoint)(i) = std::max({(*perJoint)(i), std::abs(x(i) - s.q(i)), std::abs(x(n + i) - s.qd(i))});
}

}  // namespace

LimitReplayResult replayLimit(const OptimalControlProblem& problem, const LimitResult& limit,
                              const LimitReplayOptions& options) {
  LimitReplayResult out;
  const int n = problem.dof();
  if (!problem.model || limit.intervals < 1 || limit.q.cols() != 2 * limit.intervals + 1 ||
      !(problem.tf > 0.0)) {
    out.message = "nothing to replay: the limit has no mesh";
    return out;
  }
  try {
    std::shared_ptr<const RobotModel> model = limitModel(problem);
    const HsInterpolant motion = limitMotion(problem, limit);
    ArmUnderTorque arm(model, motion, limit.mpLimit);
    bvp::SegmentSettings settings;
    settings.relTol = options.relTol;
    settings.absTol = Eigen::VectorXd::Constant(2 * n, options.absTol);
    settings.maxSteps = 200000;
    settings.cancel = options.cancel;
    settings.maxOutputGap = problem.tf / std::max(1, options.checkPoints);
    bvp::SegmentIntegrator integrator(arm, settings);
    const int N = motion.intervals();
    Eigen::VectorXd x(2 * n), xEnd;
    x << problem.q0, problem.qd0;
    out.maxDeviationQ = out.maxDeviationQd = 0.0;
    out.jointDeviation = Eigen::VectorXd::Zero(n);
    for (int k = 0; k < N; ++k) {  // from X(0), open loop, restarted at each node
      arm.setInterval(k);
      bvp::SegmentRecord record;
      const bvp::SegmentOutcome o =
          integrator.integrate(motion.node(k), motion.node(k) + motion.width(k), x, xEnd, nullptr, &record);
      if (o != bvp::SegmentOutcome::Ok) {
        out.message = "the replay did not reach tf: " + integrator.message();
        out.steps = integrator.totalSteps();
        return out;
      }
      for (size_t i = 0; i < record.t.size(); ++i) {
        double dq = 0.0, dqd = 0.0;
        deviation(motion, k, record.t[i], record.y[i], dq, dqd, &out.jointDeviation);
        if (std::isnan(out.departureTime) && std::max(dq, dqd) > kOpenLoopTolerance) out.departureTime = record.t[i];
        out.maxDeviationQ = std::max(out.maxDeviationQ, dq);
        out.maxDeviationQd = std::max(out.maxDeviationQd, dqd);
      }
      out.checkedPoints += static_cast<int>(record.t.size());
      x = xEnd;
    }
    out.terminalMaxAbs = std::max((x.head(n) - problem.qf).cwiseAbs().maxCoeff(),
                                  (x.tail(n) - problem.qdf).cwiseAbs().maxCoeff());
    out.steps = integrator.totalSteps();  // the replay's own, not the local replays' below
    const bool wantPhi = options.amplification &&
                         (!options.amplificationOnlyWhenDeparting || out.maxDeviation() > kOpenLoopTolerance);
    if (options.local || wantPhi) {  // each interval from the transcription's state at its start
      out.localDeviation.resize(N);
      Eigen::MatrixXd Phi, PhiTotal = Eigen::MatrixXd::Identity(2 * n, 2 * n);
      bool phiOk = true;
      for (int k = 0; k < N; ++k) {
        arm.setInterval(k);
        Eigen::VectorXd x0(2 * n);
        x0 << limit.q.col(2 * k), limit.qd.col(2 * k);
        if (integrator.integrate(motion.node(k), motion.node(k) + motion.width(k), x0, xEnd,
                                 wantPhi ? &Phi : nullptr) != bvp::SegmentOutcome::Ok) {
          out.localDeviation(k) = INFINITY;
          phiOk = false;
          continue;
        }
        if (wantPhi) PhiTotal = Phi * PhiTotal;  // Φ(t_k+1, 0) = Φ_k Φ(t_k, 0)
        double dq = 0.0, dqd = 0.0;
        deviation(motion, k, motion.node(k) + motion.width(k), xEnd, dq, dqd);
        out.localDeviation(k) = std::max(dq, dqd);
      }
      if (wantPhi && phiOk && PhiTotal.allFinite())
        out.amplification = Eigen::JacobiSVD<Eigen::MatrixXd>(PhiTotal).singularValues()(0);
      if (!options.local) out.localDeviation.resize(0);
    }
    out.ok = std::isfinite(out.maxDeviation()) && std::isfinite(out.terminalMaxAbs);
    if (!out.ok) out.message = "non-finite replay";
  } catch (const std::exception& error) {
    out.ok = false;
    out.message = std::string("the replay failed: ") + error.what();
  }
  return out;
}

}  // namespace payload::direct
