#pragma once

// The two-point boundary value problem that Pontryagin's minimum principle makes of the
// optimal-control problem (Eq. 19–25), as a BvpProblem in y = [X1; X2; ν1; ν2] (4n).
//
// The costates are solved for in the scaled form ν = λ/ρ, ρ = the largest diagonal
// entry of R: dividing every weight by ρ leaves the extremals unchanged and keeps ν of
// order |D U| instead of |R D U| (1e-3 on the paper's case), which the residual
// and Newton scalings need. Everything reported outside is in λ = ρ ν.

#include "core/bvp/BvpProblem.hpp"
#include "core/ocp/OptimalControlProblem.hpp"

#include <memory>

namespace payload {

class DynamicsWorkspace;
struct CostateTerms;
struct DynamicsModel;

// The control at one state/costate: Eq. 23/33 with the bounds of Eq. 24.
struct ControlValue {
  Eigen::VectorXd U;          // N·m
  Eigen::VectorXd Uplus;      // N·m
  Eigen::VectorXd Uminus;     // N·m
  Eigen::VectorXd unclipped;  // −R⁻¹ Zᵀ λ2, N·m (the switching function against U±)
  Eigen::VectorXi saturated;  // +1 on U+, −1 on U−, 0 between
};

class HamiltonianSystem : public bvp::BvpProblem {
 public:
  explicit HamiltonianSystem(const OptimalControlProblem& problem);
  // The same on a DynamicsModel already built for problem.model (gravity × gravityScale).
  HamiltonianSystem(const OptimalControlProblem& problem, std::shared_ptr<const DynamicsModel> dynamics);
  ~HamiltonianSystem() override;

  int dimension() const override { return 4 * n_; }
  // f(y) (Eq. 19, 20; for the exact formulation with the active bound's derivative) and ∂f/∂y.
  void evaluate(double t, const Eigen::VectorXd& y, Eigen::VectorXd& f, Eigen::MatrixXd* J) override;
  // Eq. 25: X(0) = X0, X(tf) = Xf.
  void boundary(const Eigen::VectorXd& ya, const Eigen::VectorXd& yb, Eigen::VectorXd& g,
                Eigen::MatrixXd* dg_dya, Eigen::MatrixXd* dg_dyb) override;

  // The same system with its own dynamics workspace on the same DynamicsModel (for a second
  // evaluating thread).
  std::unique_ptr<bvp::BvpProblem> clone() const override;

  const OptimalControlProblem& problem() const { return problem_; }
  // ρ: λ = ρ ν.
  double costateScale() const { return rho_; }

  // The control at y (scaled costates).
  ControlValue control(const Eigen::VectorXd& y);
  // H (Eq. 12) at y, in the problem's units (J/s).
  double hamiltonian(const Eigen::VectorXd& y);
  // m, world frame: the payload point at configuration q.
  Eigen::Vector3d payloadPosition(const Eigen::VectorXd& q);

 private:
  void computeControl(const Eigen::VectorXd& q, const Eigen::VectorXd& qd, const Eigen::VectorXd& nu2);

  OptimalControlProblem problem_;
  // problem_.model with its gravity × problem_.gravityScale, shared with every clone.
  std::shared_ptr<const DynamicsModel> dynamics_;
  int n_;
  double rho_;
  Eigen::MatrixXd W1s_, W2s_, Rs_, RsInverse_;  // weights / ρ
  bool W1diagonal_ = false, W2diagonal_ = false, RsDiagonal_ = false;  // W x by the diagonal
  Eigen::VectorXd K1_, K2_;
  Eigen::VectorXd effort_;  // N·m: |U| ≤ effort when constraints.torque, else +∞
  std::unique_ptr<DynamicsWorkspace> workspace_;
  std::unique_ptr<CostateTerms> terms_;
  // Scratch.
  Eigen::VectorXd q_, qd_, nu1_, nu2_, a_, U_, Uplus_, Uminus_, Zn_, dHdU_;
  Eigen::MatrixXd dU_, dHdU_dy_;
  Eigen::VectorXi saturated_;
  Eigen::VectorXi onEffort_;  // 1 where the active bound is the constant effort, not U±(X2)
};

}  // namespace payload
