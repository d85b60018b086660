#pragma once

// The arm's equations of motion for the optimal-control layer, in double, with exact
// derivatives (forward-mode AD through RNEA; no finite differences):
//   D(q) q̈ + C(q, q̇) + G(q) = U                                  (Eq. 1)
//   q̈ = N(X1, X2) + Z(X1) U,  Z = D⁻¹,  N = −D⁻¹ (C + G)          (Eq. 5–6)
// with X1 = q (rad or m), X2 = q̇, U joint torques (N·m) or forces (N), and a payload point
// mass mp (kg) on the tip body. Every call reuses the workspace and the caller's output
// objects: once they have the right size, nothing is allocated.

#include "core/dynamics/DynamicsWorkspace.hpp"

#include <Eigen/Core>

namespace payload {

// D(q), n×n.
void massMatrix(DynamicsWorkspace& ws, const Eigen::VectorXd& q, double mp,
                Eigen::MatrixXd& D);
// C(q, q̇) + G(q), N·m.
void biasForces(DynamicsWorkspace& ws, const Eigen::VectorXd& q,
                const Eigen::VectorXd& qd, double mp, Eigen::VectorXd& CG);
// τ = D q̈ + C + G by RNEA, N·m.
void inverseDynamics(DynamicsWorkspace& ws, const Eigen::VectorXd& q,
                     const Eigen::VectorXd& qd, const Eigen::VectorXd& qdd, double mp, Eigen::VectorXd& tau);

// q̈ = D⁻¹ (U − C − G) (Eq. 5–6), rad/s².
void forwardDynamics(DynamicsWorkspace& ws, const Eigen::VectorXd& q,
                     const Eigen::VectorXd& qd, const Eigen::VectorXd& U, double mp, Eigen::VectorXd& qdd);
// N(X1, X2) = −D⁻¹ (C + G) and Z(X1) = D⁻¹ (Eq. 6).
void forwardDynamicsNZ(DynamicsWorkspace& ws, const Eigen::VectorXd& q,
                       const Eigen::VectorXd& qd, double mp, Eigen::VectorXd& N, Eigen::MatrixXd& Z);

// x = D(q)⁻¹ b, e.g. Z λ2 of Eq. 21 (Z = D⁻¹) without forming Z. D(q) is factored once and
// reused by the next call at the same q and mp.
void solveMassMatrix(DynamicsWorkspace& ws, const Eigen::VectorXd& q, double mp,
                     const Eigen::VectorXd& b, Eigen::VectorXd& x);

struct ForwardDynamicsDerivatives {
  Eigen::VectorXd qdd;       // q̈ = N + Z U
  Eigen::MatrixXd dqdd_dq;   // ∂q̈/∂q (n×n) at fixed U
  Eigen::MatrixXd dqdd_dqd;  // ∂q̈/∂q̇ (n×n)
  Eigen::MatrixXd Z;         // ∂q̈/∂U = D⁻¹ (n×n)
  void resize(int n);
};
void forwardDynamicsDerivatives(DynamicsWorkspace& ws, const Eigen::VectorXd& q,
                                const Eigen::VectorXd& qd, const Eigen::VectorXd& U, double mp,
                                ForwardDynamicsDerivatives& out);

// The terms of φ(q, q̇, U, λ2) = λ2ᵀ q̈(q, q̇, U) the costate equations and their Newton
// Jacobian need (λ2 ∈ Rⁿ is the costate of X2; X = [q; q̇]).
struct CostateTerms {
  Eigen::VectorXd qdd;          // q̈ = N + Z U                      (Eq. 5–6)
  Eigen::MatrixXd dqdd_dq;      // ∂q̈/∂q  (n×n), at fixed U
  Eigen::MatrixXd dqdd_dqd;     // ∂q̈/∂q̇ (n×n)
  Eigen::MatrixXd Z;            // ∂q̈/∂U = D⁻¹ (n×n)
  Eigen::VectorXd g;            // 2n: ∂φ/∂X = [dqdd_dqᵀ λ2 ; dqdd_dqdᵀ λ2]  (the Eq. 20 terms)
  Eigen::MatrixXd dg_dX;        // 2n×2n: ∂²φ/∂X² (symmetric)
  Eigen::MatrixXd dZlambda_dq;  // n×n: ∂(Z λ2)_i/∂q_j (= ∂²φ/∂q∂U); ∂(Z λ2)/∂q̇ = 0
  CostateTerms() = default;
  explicit CostateTerms(int n) { resize(n); }
  void resize(int n);
};

// Fills every member of `out`; with secondOrder = false only qdd, dqdd_dq, dqdd_dqd, Z and g
// (dg_dX and dZlambda_dq are left as they were). Throws std::invalid_argument on wrong
// vector sizes and ModelError when D(q) is not positive definite.
void costateTerms(DynamicsWorkspace& ws, const Eigen::VectorXd& q,
                  const Eigen::VectorXd& qd, const Eigen::VectorXd& U, const Eigen::VectorXd& lambda2,
                  double mp, CostateTerms& out, bool secondOrder = true);

// Only q̈ and g = (∂q̈/∂X)ᵀ λ2 (2n), what the state and costate equations need when no
// Jacobian is asked for: g by one reverse sweep (RneaAdjoint.hpp) instead of forward-mode
// AD. The same numbers as costateTerms' qdd and g, to round-off.
void costateGradient(DynamicsWorkspace& ws, const Eigen::VectorXd& q,
                     const Eigen::VectorXd& qd, const Eigen::VectorXd& U, const Eigen::VectorXd& lambda2,
                     double mp, Eigen::VectorXd& qdd, Eigen::VectorXd& g);

}  // namespace payload
