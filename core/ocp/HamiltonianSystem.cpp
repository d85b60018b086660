#include "core/ocp/HamiltonianSystem.hpp"

#include "core/ocp/JointLimits.hpp"

#include "core/dynamics/DynamicsWorkspace.hpp"
#include "core/dynamics/ForwardDynamics.hpp"
#include "core/dynamics/Kinematics.hpp"

#include <Eigen/LU>

#include <algorithm>
#include <utility>

namespace payload {

namespace {

bool isDiagonal(const Eigen::MatrixXd& W) {
  return (W - Eigen::MatrixXd(W.diagonal().asDiagonal())).cwiseAbs().maxCoeff() == 0.0;
}

// out = W x, by the diagonal alone when W is diagonal (the usual penalty), without a
// temporary.
inline void weigh(const Eigen::MatrixXd& W, bool diagonal, const Eigen::VectorXd& x, double* out) {
  const Eigen::Index n = x.size();
  if (diagonal) {
    for (Eigen::Index i = 0; i < n; ++i) out[i] = W(i, i) * x(i);
  } else {
    Eigen::Map<Eigen::VectorXd>(out, n).noalias() = W * x;
  }
}

// The arm of `problem` as the dynamics read it, under the problem's scaled gravity.
std::shared_ptr<const DynamicsModel> dynamicsModelOf(const OptimalControlProblem& problem) {
  if (problem.gravityScale == 1.0) return DynamicsModel::build(*problem.model);
  RobotModel scaled = *problem.model;
  scaled.gravity *= problem.gravityScale;
  return DynamicsModel::build(scaled);
}

}  // namespace

HamiltonianSystem::HamiltonianSystem(const OptimalControlProblem& problem)
    : HamiltonianSystem(problem, dynamicsModelOf(problem)) {}

HamiltonianSystem::HamiltonianSystem(const OptimalControlProblem& problem,
                                     std::shared_ptr<const DynamicsModel> dynamics)
    : problem_(problem), dynamics_(std::move(dynamics)), n_(problem.dof()) {
  rho_ = problem_.R.diagonal().maxCoeff();
  if (!(rho_ > 0.0)) rho_ = 1.0;
  W1s_ = problem_.W1 / rho_;
  W2s_ = problem_.W2 / rho_;
  Rs_ = problem_.R / rho_;
  RsInverse_ = Rs_.inverse();
  W1diagonal_ = isDiagonal(W1s_);
  W2diagonal_ = isDiagonal(W2s_);
  RsDiagonal_ = isDiagonal(RsInverse_);
  K1_ = problem_.K1();
  K2_ = problem_.K2();
  effort_ = effortBound(problem_) * problem_.torqueScale;  // loosened with the motors in a continuation
  workspace_ = std::make_unique<DynamicsWorkspace>(dynamics_);
  terms_ = std::make_unique<CostateTerms>(n_);
  for (Eigen::VectorXd* v : {&q_, &qd_, &nu1_, &nu2_, &a_, &U_, &Uplus_, &Uminus_, &Zn_, &dHdU_})
    v->resize(n_);
  dU_.resize(n_, 4 * n_);
  dHdU_dy_.resize(n_, 4 * n_);
  saturated_.resize(n_);
  onEffort_.setZero(n_);
}

HamiltonianSystem::~HamiltonianSystem() = default;

std::unique_ptr<bvp::BvpProblem> HamiltonianSystem::clone() const {
  return std::make_unique<HamiltonianSystem>(problem_, dynamics_);
}

void HamiltonianSystem::computeControl(const Eigen::VectorXd& q, const Eigen::VectorXd& qd,
                                       const Eigen::VectorXd& nu2) {
  // Eq. 24: U± = ±K1 − K2 X2; with constraints.torque also |U| ≤ effort, so the bounds are
  // [max(U−, −effort), min(U+, effort)] and a constant bound has ∂U/∂X2 = 0.
  for (int i = 0; i < n_; ++i) {
    Uplus_(i) = K1_(i) - K2_(i) * qd(i);
    Uminus_(i) = -K1_(i) - K2_(i) * qd(i);
  }
  const bool effortBounded = problem_.constraints.torque;
  if (effortBounded) {
    for (int i = 0; i < n_; ++i) {
      Uplus_(i) = std::min(Uplus_(i), effort_(i));
      Uminus_(i) = std::max(Uminus_(i), -effort_(i));
    }
  }
  // Eq. 21/23: the unconstrained minimiser −R⁻¹ Zᵀ λ2 (Z = D⁻¹ symmetric), clipped to the
  // bounds; Z λ2 by one solve with D's factor, which the costate terms then reuse.
  solveMassMatrix(*workspace_, q, problem_.mp, nu2, Zn_);
  weigh(RsInverse_, RsDiagonal_, Zn_, a_.data());
  for (int i = 0; i < n_; ++i) a_(i) = -a_(i);
  for (int i = 0; i < n_; ++i) {
    if (a_(i) > Uplus_(i)) {
      U_(i) = Uplus_(i);
      saturated_(i) = 1;
      onEffort_(i) = effortBounded && K1_(i) - K2_(i) * qd(i) > effort_(i) ? 1 : 0;
    } else if (a_(i) < Uminus_(i)) {
      U_(i) = Uminus_(i);
      saturated_(i) = -1;
      onEffort_(i) = effortBounded && -K1_(i) - K2_(i) * qd(i) < -effort_(i) ? 1 : 0;
    } else {
      U_(i) = a_(i);
      saturated_(i) = 0;
      onEffort_(i) = 0;
    }
  }
}

void HamiltonianSystem::evaluate(double, const Eigen::VectorXd& y, Eigen::VectorXd& f, Eigen::MatrixXd* J) {
  const int n = n_;
  for (int i = 0; i < n; ++i) {  // sized n at construction
    q_(i) = y(i);
    qd_(i) = y(n + i);
    nu1_(i) = y(2 * n + i);
    nu2_(i) = y(3 * n + i);
  }
  computeControl(q_, qd_, nu2_);
  CostateTerms& c = *terms_;
  if (J) {
    costateTerms(*workspace_, q_, qd_, U_, nu2_, problem_.mp, c, true);
  } else {
    // No Jacobian asked for: q̈ and the Eq. 20 gradient only, by one reverse sweep.
    costateGradient(*workspace_, q_, qd_, U_, nu2_, problem_.mp, c.qdd, c.g);
  }

  // Eq. 19: Ẋ1 = X2, Ẋ2 = N + Z U.
  f.resize(4 * n);
  for (int i = 0; i < n; ++i) {
    f(i) = qd_(i);
    f(n + i) = c.qdd(i);
  }
  // Eq. 20 (and 32): λ̇1 = −W1 X1 − (∂(N + Z U)/∂X1)ᵀ λ2,  λ̇2 = −W2 X2 − λ1 − (∂N/∂X2)ᵀ λ2.
  weigh(W1s_, W1diagonal_, q_, f.data() + 2 * n);
  weigh(W2s_, W2diagonal_, qd_, f.data() + 3 * n);
  for (int i = 0; i < n; ++i) {
    f(2 * n + i) = -(f(2 * n + i) + c.g(i));
    f(3 * n + i) = -(f(3 * n + i) + (nu1_(i) + c.g(n + i)));
  }
  // Exact formulation: on a saturated component U_i = U±_i(X2), so −dH/dX2 gains
  // −(∂H/∂U_i)(∂U±_i/∂X2) = +K2_i (R U + Zᵀ λ2)_i.
  const bool exact = problem_.costates == CostateFormulation::Exact;
  if (exact) {
    dHdU_.noalias() = Rs_ * U_;
    dHdU_ += Zn_;
    for (int i = 0; i < n; ++i) {
      if (saturated_(i) != 0 && onEffort_(i) == 0) f(3 * n + i) += K2_(i) * dHdU_(i);
    }
  }
  if (!J) return;

  // dU/dy (n × 4n): on a bound only ∂U±_i/∂X2_i = −K2_i; between the bounds
  // d(−R⁻¹ Z λ2) = −R⁻¹ (∂(Zλ2)/∂q dq + Z dλ2). At a kink: the side the value falls on.
  // Plain loops over the n-sized blocks (n is a handful: Eigen's dynamic-size products cost
  // more in dispatch than in flops here); sums in ascending index, as Eigen's small products.
  const Eigen::MatrixXd& Ri = RsInverse_;
  dU_.setZero();
  for (int i = 0; i < n; ++i) {
    if (saturated_(i) != 0) {
      if (onEffort_(i) == 0) dU_(i, n + i) = -K2_(i);  // on the effort bound U is constant
      continue;
    }
    for (int col = 0; col < n; ++col) {
      double sq = 0.0, sl = 0.0;
      for (int k = 0; k < n; ++k) {
        sq += Ri(i, k) * c.dZlambda_dq(k, col);
        sl += Ri(i, k) * c.Z(k, col);
      }
      dU_(i, col) = -sq;
      dU_(i, 3 * n + col) = -sl;
    }
  }
  Eigen::MatrixXd& jac = *J;
  jac.setZero(4 * n, 4 * n);
  for (int i = 0; i < n; ++i) jac(i, n + i) = 1.0;  // Ẋ1 = X2
  for (int r = 0; r < n; ++r) {
    for (int col = 0; col < n; ++col) {
      // Ẋ2 = q̈(q, q̇, U(y)).
      jac(n + r, col) = c.dqdd_dq(r, col);
      jac(n + r, n + col) = c.dqdd_dqd(r, col);
      // λ̇1 = −W1 q − g_q(q, q̇, U, λ2), ∂g_q/∂U = (∂(Zλ2)/∂q)ᵀ, ∂g_q/∂λ2 = (∂q̈/∂q)ᵀ.
      jac(2 * n + r, col) = -W1s_(r, col) - c.dg_dX(r, col);
      jac(2 * n + r, n + col) = -c.dg_dX(r, n + col);
      jac(2 * n + r, 3 * n + col) = -c.dqdd_dq(col, r);
      // λ̇2 = −W2 q̇ − λ1 − g_q̇(q, q̇, λ2); g_q̇ does not depend on U.
      jac(3 * n + r, col) = -c.dg_dX(n + r, col);
      jac(3 * n + r, n + col) = -W2s_(r, col) - c.dg_dX(n + r, n + col);
      jac(3 * n + r, 3 * n + col) = -c.dqdd_dqd(col, r);
    }
    jac(3 * n + r, 2 * n + r) = -1.0;
  }
  // The control's share: rows of Ẋ2 += Z dU/dy, rows of λ̇1 −= (∂(Zλ2)/∂q)ᵀ dU/dy.
  for (int col = 0; col < 4 * n; ++col) {
    for (int r = 0; r < n; ++r) {
      double sz = 0.0, sd = 0.0;
      for (int k = 0; k < n; ++k) {
        sz += c.Z(r, k) * dU_(k, col);
        sd += c.dZlambda_dq(k, r) * dU_(k, col);
      }
      jac(n + r, col) += sz;
      jac(2 * n + r, col) -= sd;
    }
  }
  if (exact) {
    // d/dy of K2_i (R U + Z λ2)_i on saturated rows.
    dHdU_dy_.noalias() = Rs_ * dU_;
    dHdU_dy_.block(0, 0, n, n) += c.dZlambda_dq;
    dHdU_dy_.block(0, 3 * n, n, n) += c.Z;
    for (int i = 0; i < n; ++i) {
      if (saturated_(i) != 0 && onEffort_(i) == 0) jac.row(3 * n + i) += K2_(i) * dHdU_dy_.row(i);
    }
  }
}

void HamiltonianSystem::boundary(const Eigen::VectorXd& ya, const Eigen::VectorXd& yb, Eigen::VectorXd& g,
                                 Eigen::MatrixXd* dg_dya, Eigen::MatrixXd* dg_dyb) {
  const int n = n_;
  g.resize(4 * n);
  g.segment(0, n) = ya.segment(0, n) - problem_.q0;
  g.segment(n, n) = ya.segment(n, n) - problem_.qd0;
  g.segment(2 * n, n) = yb.segment(0, n) - problem_.qf;
  g.segment(3 * n, n) = yb.segment(n, n) - problem_.qdf;
  if (dg_dya) {
    dg_dya->setZero(4 * n, 4 * n);
    dg_dya->block(0, 0, 2 * n, 2 * n).setIdentity();
  }
  if (dg_dyb) {
    dg_dyb->setZero(4 * n, 4 * n);
    dg_dyb->block(2 * n, 0, 2 * n, 2 * n).setIdentity();
  }
}

ControlValue HamiltonianSystem::control(const Eigen::VectorXd& y) {
  const int n = n_;
  q_ = y.segment(0, n);
  qd_ = y.segment(n, n);
  nu2_ = y.segment(3 * n, n);
  computeControl(q_, qd_, nu2_);
  return {U_, Uplus_, Uminus_, a_, saturated_};
}

double HamiltonianSystem::hamiltonian(const Eigen::VectorXd& y) {
  const int n = n_;
  q_ = y.segment(0, n);
  qd_ = y.segment(n, n);
  nu1_ = y.segment(2 * n, n);
  nu2_ = y.segment(3 * n, n);
  computeControl(q_, qd_, nu2_);
  Eigen::VectorXd qdd(n);
  forwardDynamics(*workspace_, q_, qd_, U_, problem_.mp, qdd);
  // Eq. 12: H = L + λᵀ F, in scaled units, times ρ.
  const double L = 0.5 * q_.dot(W1s_ * q_) + 0.5 * qd_.dot(W2s_ * qd_) + 0.5 * U_.dot(Rs_ * U_);
  return rho_ * (L + nu1_.dot(qd_) + nu2_.dot(qdd));
}

Eigen::Vector3d HamiltonianSystem::payloadPosition(const Eigen::VectorXd& q) {
  forwardKinematics(*dynamics_, workspace_->data(), q);
  return workspace_->data().payloadPosition;
}

}  // namespace payload
