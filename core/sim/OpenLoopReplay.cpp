#include "core/sim/OpenLoopReplay.hpp"

#include "core/bvp/BvpProblem.hpp"
#include "core/bvp/ShootingIntegrator.hpp"
#include "core/dynamics/DynamicsWorkspace.hpp"
#include "core/dynamics/ForwardDynamics.hpp"
#include "core/ocp/HamiltonianSystem.hpp"
#include "core/ocp/OcpResult.hpp"

#include <Eigen/SVD>

#include <cmath>
#include <exception>
#include <memory>

namespace payload::sim {

namespace {

// ẋ = [q̇; q̈(q, q̇, U(t))] with U(t) the BVP solution's control: the arm alone, open loop.
// Written as a BvpProblem only to reuse the CVODES segment integrator (its Jacobian
// callback and rootfinding); boundary() is not used.
class ArmReplay : public bvp::BvpProblem {
 public:
  ArmReplay(const OcpResult& result, std::shared_ptr<const RobotModel> model)
      : result_(result),
        model_(std::move(model)),
        system_(result.problem),
        workspace_(*model_),
        n_(result.dof()) {
    derivatives_.resize(n_);
    q_.resize(n_);
    qd_.resize(n_);
    qdd_.resize(n_);
  }

  int dimension() const override { return 2 * n_; }

  // The applied torque, N·m: Eq. 23–24 on the BVP solution at t.
  Eigen::VectorXd torque(double t) { return system_.control(result_.bvp.sample(t)).U; }

  void evaluate(double t, const Eigen::VectorXd& x, Eigen::VectorXd& f, Eigen::MatrixXd* J) override {
    const int n = n_;
    const Eigen::VectorXd U = torque(t);
    q_ = x.head(n);
    qd_ = x.tail(n);
    f.resize(2 * n);
    f.head(n) = qd_;
    if (J) {
      forwardDynamicsDerivatives(workspace_, q_, qd_, U, result_.problem.mp, derivatives_);
      f.tail(n) = derivatives_.qdd;
      J->setZero(2 * n, 2 * n);
      J->block(0, n, n, n).setIdentity();
      J->block(n, 0, n, n) = derivatives_.dqdd_dq;
      J->block(n, n, n, n) = derivatives_.dqdd_dqd;
    } else {
      forwardDynamics(workspace_, q_, qd_, U, result_.problem.mp, qdd_);
      f.tail(n) = qdd_;
    }
  }

  void boundary(const Eigen::VectorXd&, const Eigen::VectorXd&, Eigen::VectorXd& g, Eigen::MatrixXd* A,
                Eigen::MatrixXd* B) override {
    g.setZero(2 * n_);
    if (A) A->setZero(2 * n_, 2 * n_);
    if (B) B->setZero(2 * n_, 2 * n_);
  }

  // The switches of U(t): −R⁻¹Zᵀλ2 − U+ and −R⁻¹Zᵀλ2 − U− on the BVP solution.
  void switching(double t, Eigen::VectorXd& g) {
    const ControlValue c = system_.control(result_.bvp.sample(t));
    g.resize(2 * n_);
    g.head(n_) = c.unclipped - c.Uplus;
    g.tail(n_) = c.unclipped - c.Uminus;
  }

 private:
  const OcpResult& result_;
  std::shared_ptr<const RobotModel> model_;
  HamiltonianSystem system_;
  DynamicsWorkspace workspace_;
  int n_;
  ForwardDynamicsDerivatives derivatives_;
  Eigen::VectorXd q_, qd_, qdd_;
};

}  // namespace

ReplayResult replayOpenLoop(const OcpResult& result, const ReplayOptions& options) {
  ReplayResult out;
  const OptimalControlProblem& p = result.problem;
  const int n = p.dof();
  if (!p.model || n < 1 || result.bvp.nodes() < 2 || result.bvp.dimension() != 4 * n || !(p.tf > 0.0)) {
    out.message = "nothing to replay: the result has no solution";
    return out;
  }
  try {
    // The model the Hamiltonian system used (gravity scaled in a gravity continuation).
    std::shared_ptr<const RobotModel> model = p.model;
    if (p.gravityScale != 1.0) {
      auto scaled = std::make_shared<RobotModel>(*p.model);
      scaled->gravity *= p.gravityScale;
      model = scaled;
    }
    ArmReplay arm(result, model);
    bvp::SegmentSettings settings;
    settings.relTol = options.relTol;
    settings.absTol = Eigen::VectorXd::Constant(2 * n, options.absTol);
    settings.maxSteps = options.maxSteps;
    settings.cancel = options.cancel;
    settings.maxSwitches = 1000;
    settings.maxOutputGap = p.tf / std::max(1, options.outputPoints);
    settings.switchingCount = 2 * n;
    settings.switching = [&arm](double t, const Eigen::VectorXd&, Eigen::VectorXd& g) {
      arm.switching(t, g);
    };
    bvp::SegmentIntegrator integrator(arm, settings);
    const double t0 = result.bvp.t(0), tf = result.bvp.t(result.bvp.nodes() - 1);
    Eigen::VectorXd x0(2 * n), xf;
    x0 << p.q0, p.qd0;
    bvp::SegmentRecord record;
    const bvp::SegmentOutcome outcome = integrator.integrate(t0, tf, x0, xf, nullptr, &record);
    out.steps = integrator.totalSteps();
    out.switches = integrator.totalSwitches();
    if (outcome != bvp::SegmentOutcome::Ok) {
      out.message = "the replay did not reach tf: " + integrator.message();
      return out;
    }
    const int points = static_cast<int>(record.t.size()) + 1;
    out.t.resize(points);
    out.x.resize(2 * n, points);
    out.t(0) = t0;
    out.x.col(0) = x0;
    for (int i = 1; i < points; ++i) {
      out.t(i) = record.t[i - 1];
      out.x.col(i) = record.y[i - 1];
    }
    out.maxDeviationQ = 0.0;
    out.maxDeviationQd = 0.0;
    for (int i = 0; i < points; ++i) {
      const Eigen::VectorXd y = result.bvp.sample(out.t(i));
      out.maxDeviationQ =
          std::max(out.maxDeviationQ, (out.x.col(i).head(n) - y.head(n)).cwiseAbs().maxCoeff());
      out.maxDeviationQd =
          std::max(out.maxDeviationQd, (out.x.col(i).tail(n) - y.segment(n, n)).cwiseAbs().maxCoeff());
    }
    const bool follows = std::max(out.maxDeviationQ, out.maxDeviationQd) <= kOpenLoopTolerance;
    if (options.amplificationSegments > 0 && (!follows || !options.amplificationOnlyWhenDeparting)) {
      // Φ(tf, 0) about the BVP trajectory
      const int segments = options.amplificationSegments;
      Eigen::MatrixXd Phi, PhiTotal = Eigen::MatrixXd::Identity(2 * n, 2 * n);
      bool phiOk = true;
      for (int k = 0; k < segments && phiOk; ++k) {
        const double a = t0 + (tf - t0) * k / segments, b = t0 + (tf - t0) * (k + 1) / segments;  // s
        const Eigen::VectorXd y = result.bvp.sample(a);
        Eigen::VectorXd xa(2 * n), xb;
        xa << y.head(n), y.segment(n, n);
        phiOk = integrator.integrate(a, b, xa, xb, &Phi) == bvp::SegmentOutcome::Ok;
        if (phiOk) PhiTotal = Phi * PhiTotal;  // Φ(b, 0) = Φ(b, a) Φ(a, 0)
      }
      if (phiOk && PhiTotal.allFinite())
        out.amplification = Eigen::JacobiSVD<Eigen::MatrixXd>(PhiTotal).singularValues()(0);
    }
    // Eq. 26 and the largest component of X(tf) − Xf.
    out.terminalError = terminalError(p, xf);
    out.terminalMaxAbs =
        std::max((xf.head(n) - p.qf).cwiseAbs().maxCoeff(), (xf.tail(n) - p.qdf).cwiseAbs().maxCoeff());
    out.ok = std::isfinite(out.terminalError) && std::isfinite(out.maxDeviation());
    if (!out.ok) out.message = "non-finite replay";
  } catch (const std::exception& error) {
    out.message = std::string("the replay failed: ") + error.what();
    out.ok = false;
  }
  return out;
}

}  // namespace payload::sim
