#pragma once

// Internal to core/dynamics: exact derivatives of RNEA by forward-mode AD (Dual.hpp) with
// a derivative count fixed at compile time for the arm's dof, chosen once per workspace.

#include "core/dynamics/DynamicsModel.hpp"

#include <Eigen/Core>

#include <memory>

namespace payload {

class DerivativeEngine {
 public:
  virtual ~DerivativeEngine() = default;

  // ∂τ/∂[q; q̇] (n×2n, into the preallocated dtau_dX) of τ = RNEA(q, q̇, a) at fixed a, with
  // the payload mp (kg) under `gravity` (m/s², world).
  virtual void rneaJacobian(const DynamicsModel& model, const Eigen::VectorXd& q, const Eigen::VectorXd& qd,
                            const Eigen::VectorXd& a, double mp, const Eigen::Vector3d& gravity,
                            Eigen::MatrixXd& dtau_dX) = 0;

  // Hessian (2n×2n, into the preallocated H) over X = [q; q̇] at X0 = [q; qd] of
  // ψ(X) = μᵀ RNEA(q, q̇, a0 + A (X − X0)) with A (n×2n) and μ fixed, under model.gravity.
  virtual void costateHessian(const DynamicsModel& model, const Eigen::VectorXd& q, const Eigen::VectorXd& qd,
                              const Eigen::VectorXd& a0, const Eigen::MatrixXd& A, const Eigen::VectorXd& mu,
                              double mp, Eigen::MatrixXd& H) = 0;

  // The same Hessian by forward mode over the reverse sweep (RneaAdjoint.hxx): with
  // X = X0 + ε and a = a0 + A ε in Dual<2n>, the sweep's gradient ∂ψ/∂X (at fixed a) has
  // derivative G = ∂²ψ/∂X² + ∂²ψ/∂X∂a · A along the path, and H = G + Aᵀ ∂(D μ)/∂X, since
  // ∂ψ/∂a = D(q) μ (τ is linear in a). dDmu_dX (n×2n) is that derivative, RNEA(q, 0, μ)
  // without gravity differentiated. A first-order pass instead of a second-order one:
  // about half the instructions on the two-link arm.
  virtual void costateHessianReverse(const DynamicsModel& model, const Eigen::VectorXd& q,
                                     const Eigen::VectorXd& qd, const Eigen::VectorXd& a0,
                                     const Eigen::MatrixXd& A, const Eigen::VectorXd& mu, double mp,
                                     const Eigen::MatrixXd& dDmu_dX, Eigen::MatrixXd& H) = 0;

  // Throws ModelError for chains of more than kMaxChainJoints (core/base/InputLimits.hpp).
  static std::unique_ptr<DerivativeEngine> create(const DynamicsModel& model);
};

}  // namespace payload
