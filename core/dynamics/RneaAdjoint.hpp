#pragma once

// The gradient of ψ = μᵀ τ(q, q̇, q̈) with respect to X = [q; q̇] at fixed q̈ and μ, by one
// reverse (adjoint) sweep through the Newton–Euler recursion (Rnea.hxx, double only): the
// cost of about three RNEA passes whatever the number of joints, where forward-mode AD
// costs 2n directions. It is what the costate equations need at every evaluation that asks
// for no Jacobian: (∂q̈/∂X)ᵀ λ2 = −(∂τ/∂X)ᵀ D⁻¹ λ2 = −∇ψ with μ = D⁻¹ λ2 (Eq. 20).

#include "core/dynamics/DynamicsData.hpp"

#include <vector>

namespace payload {

// Adjoint scratch space for one chain (sized once, reused: no allocation per call), for the
// scalar of the RNEA pass the sweep reverses: double, or a forward-mode Dual when the sweep
// itself is differentiated (forward over reverse: the Hessian of the costate term).
template <class Scalar>
struct RneaAdjointScratch {
  explicit RneaAdjointScratch(int n)
      : forceBar(static_cast<std::size_t>(n)),
        momentBar(static_cast<std::size_t>(n)),
        positionBar(static_cast<std::size_t>(n)),
        rotationBar(static_cast<std::size_t>(n)),
        unit(Eigen::VectorXd::Zero(n)),
        body(static_cast<std::size_t>(n)),
        wCrossH(static_cast<std::size_t>(n)),
        IoW(static_cast<std::size_t>(n)),
        wR(static_cast<std::size_t>(n)),
        sqd(static_cast<std::size_t>(n)),
        wPrevCrossP(static_cast<std::size_t>(n)),
        aO(static_cast<std::size_t>(n)),
        dRdq(static_cast<std::size_t>(n)),
        planarForceBar(static_cast<std::size_t>(n)),
        planarMomentBar(static_cast<std::size_t>(n)),
        planarAngleBar(static_cast<std::size_t>(n)) {}
  std::vector<Vector3<Scalar>> forceBar, momentBar;  // adjoints of the transmitted F_i, N_i
  std::vector<Vector3<Scalar>> positionBar;          // of p_i (body origin in the parent)
  std::vector<Matrix3<Scalar>> rotationBar;          // of R_i (parent ← body)
  Eigen::VectorXd unit;                              // e_i for rneaJacobianReverse
  // What every sweep after one RNEA pass shares, per body (computed once per pass): its
  // inertia with the payload, ω × h, Io ω, wR = Rᵀ ω_parent, axis·q̇, ω_parent × p, the
  // origin's acceleration aO (parent frame) and dR/dq.
  std::vector<BodyConstants> body;
  std::vector<Vector3<Scalar>> wCrossH, IoW, wR, sqd, wPrevCrossP, aO;
  std::vector<Matrix3<Scalar>> dRdq;
  // The planar kernel's (Planar.hxx): the payload (kg) of the last prepare, adjoints of the
  // transmitted force and moment, and of each joint's angle σ q.
  double planarMp = 0.0;
  std::vector<Vector2<Scalar>> planarForceBar;
  std::vector<Scalar> planarMomentBar, planarAngleBar;
};
using RneaAdjointData = RneaAdjointScratch<double>;

// grad (2n) = [∂ψ/∂q; ∂ψ/∂q̇], ψ = μᵀ τ for the chain with payload mp (kg) under `gravity`
// (m/s², world); returns ψ. Runs rnea on `data` first (its quantities are the sweep's).
double rneaGradient(const DynamicsModel& model, DynamicsData<double>& data, RneaAdjointData& adjoint,
                    const Eigen::VectorXd& q, const Eigen::VectorXd& qd, const Eigen::VectorXd& qdd,
                    double mp, const Eigen::Vector3d& gravity, const Eigen::VectorXd& mu,
                    Eigen::VectorXd& grad);

// The whole ∂τ/∂[q; q̇] (n × 2n) at fixed q̈: one RNEA pass, then one reverse sweep per row
// (row i is the gradient of τ_i). The same numbers as forward-mode AD, to round-off.
void rneaJacobianReverse(const DynamicsModel& model, DynamicsData<double>& data, RneaAdjointData& adjoint,
                         const Eigen::VectorXd& q, const Eigen::VectorXd& qd, const Eigen::VectorXd& qdd,
                         double mp, const Eigen::Vector3d& gravity, Eigen::MatrixXd& dtau_dX);

}  // namespace payload
