#pragma once

// The maximum-payload problem transcribed by Hermite–Simpson collocation (separated form),
// as an IPOPT TNLP. Private to core/direct: only .cpp files include it (IpTNLP.hpp is heavy).
//
//   maximise mp  over  z_j = [q_j; q̇_j; U_j] at the nodes and midpoints j = 0 … 2N, and mp
//   subject to, on every interval k (points a = 2k, m = 2k+1, b = 2k+2, width h = h_k: the
//   mesh t_0 = 0 < t_1 < … < t_N = tf, uniform unless the node times are given),
//     x_m − ½ (x_a + x_b) − h/8 (f_a − f_b) = 0              (Hermite interpolation)
//     x_b − x_a − h/6 (f_a + 4 f_m + f_b) = 0                 (Simpson quadrature)
//   with x = [q; q̇] and f = [q̇; q̈(q, q̇, U, mp)] (Eq. 3–6);
//     −K1 ≤ U_j + K2 q̇_j ≤ K1 at every point, i.e. U− ≤ U ≤ U+  (Eq. 11, 24);
//     x_0 = X(0), x_2N = X(tf) as fixed variables                (Eq. 25).
// Jacobian exact: ∂q̈/∂(q, q̇, U) from core's forward-mode derivatives, and ∂q̈/∂mp =
// −D⁻¹ (τ(q, q̇, q̈; mp = 1) − τ(q, q̇, q̈; mp = 0)), exact because the payload is a point
// mass and RNEA's τ is affine in mp at fixed (q, q̇, q̈). Lagrangian Hessian (exactHessian):
// per collocation point, the second derivatives of μᵀq̈ (μ the point's combination of the
// q̇-defect multipliers) over (q, q̇, U) exact from costateTerms (dg_dX, dZlambda_dq;
// ∂²/∂U² = 0), and its mp row (∂²(μᵀq̈)/∂mp∂(q, q̇, U, mp)) by a central difference in mp of
// those exact first derivatives; otherwise IPOPT's limited-memory quasi-Newton update.
//
// Objective::RunningCost is the same transcription of the fixed-payload problem of the
// indirect method instead: mp fixed at problem.mp (its bounds), and the objective the
// paper's running cost (Eq. 7–9; the terminal terms vanish, X(tf) being fixed) by Simpson's
// rule, in the indirect method's scaled units J/ρ (ρ = max diag R, HamiltonianSystem.hpp):
//   J/ρ = Σ_k h/6 (L_a + 4 L_m + L_b),  L = ½ qᵀW1 q + ½ q̇ᵀW2 q̇ + ½ UᵀR U, weights / ρ.
// Its Hessian adds the constant blocks w_j·diag(W1, W2, R)/ρ (w_j the Simpson weight of
// point j); the mp row is not formed (mp is fixed).

#include "core/dynamics/ForwardDynamics.hpp"
#include "core/ocp/OptimalControlProblem.hpp"

#include <IpTNLP.hpp>

#include <Eigen/Core>

#include <atomic>
#include <functional>
#include <memory>
#include <vector>

namespace payload::direct {

// IPOPT's multipliers in its own order and signs (Lagrangian f + λᵀg − z_Lᵀ(x − x_L) +
// z_Uᵀ(x − x_U)): a solution's, or a start for warm_start_init_point.
struct NlpMultipliers {
  Eigen::VectorXd zL, zU;  // variables()
  Eigen::VectorXd lambda;  // constraints(): 4n per interval, then n per point
  bool empty() const { return lambda.size() == 0; }
};

class HermiteSimpsonNlp : public Ipopt::TNLP {
 public:
  enum class Objective {
    MaximisePayload,  // minimise −mp, mp ≥ 0 free
    RunningCost,      // minimise J/ρ (Eq. 7–9) at mp = problem.mp
  };

  // `guess` holds the start: (2N+1) columns of [q; q̇; U] at t_j = j·h/2, and mpGuess (kg).
  HermiteSimpsonNlp(const OptimalControlProblem& problem, int intervals, Eigen::MatrixXd guess,
                    double mpGuess, const std::atomic<bool>* cancel,
                    std::function<void(int, double)> onIteration, bool exactHessian = true,
                    Objective objective = Objective::MaximisePayload);
  // The same on the mesh `nodes` (N+1 increasing times from 0 to tf, s); `guess` at
  // pointTimes().
  HermiteSimpsonNlp(const OptimalControlProblem& problem, const Eigen::VectorXd& nodes, Eigen::MatrixXd guess,
                    double mpGuess, const std::atomic<bool>* cancel,
                    std::function<void(int, double)> onIteration, bool exactHessian = true,
                    Objective objective = Objective::MaximisePayload);

  // MaximisePayload only: minimise −mp + ε ∫ Σ_i (U_i/K1_i)² dt (Simpson's rule) instead of
  // −mp, ε in kg/s. The term picks, among the motions that carry (nearly) the most, the one of
  // least normalised effort, so joints the payload does not depend on get smooth torques
  // instead of arbitrary ones; it lowers mp_limit by at most ε ∫ Σ (U*/K1)² dt at the
  // unregularised optimum U*.
  void setTorqueRegularisation(double epsilon) { torqueWeight_ = epsilon; }
  // ε ∫ Σ (U/K1)² dt at the solution, kg.
  double torqueRegularisationValue() const;

  // MaximisePayload only: stop once mp has settled, i.e. over the last `window` iterations
  // the objective (−mp plus the effort term) spread by at most max(spread_kg, spreadRel·mp)
  // (kg) while the largest
  // unscaled defect is at most `defectTol` and the barrier parameter μ at most `muMax`. At a
  // bang-bang limit IPOPT's own test (tol on the scaled KKT error) can crawl for a hundred
  // iterations that move mp by thousandths of the payload accuracy (docs/performance.md).
  // IPOPT then returns User_Requested_Stop with the settled iterate; stoppedSettled() tells it
  // from a cancellation. spread_kg ≤ 0: IPOPT's own test only.
  void setSettledStop(double spread_kg, double spreadRel, int window, double defectTol, double muMax = 1e-7);
  bool stoppedSettled() const { return settled_; }

  int intervals() const { return N_; }
  const Eigen::VectorXd& nodes() const { return nodes_; }  // s, N+1
  // The collocation points t_2k = t_k (nodes), t_2k+1 = t_k + h_k/2, s.
  Eigen::VectorXd pointTimes() const;
  // Multipliers for IPOPT's warm start (warm_start_init_point): given to IPOPT when it asks.
  void setStartMultipliers(NlpMultipliers start);
  bool hasStartMultipliers() const { return haveStartMultipliers_; }
  // After finalize_solution: IPOPT's multipliers at the solution (empty if it gave none).
  const NlpMultipliers& solutionMultipliers() const { return solutionMultipliers_; }

  int points() const { return 2 * N_ + 1; }
  int variables() const { return points() * 3 * n_ + 1; }
  int constraints() const { return N_ * 4 * n_ + points() * n_; }

  // The solution after finalize_solution: (2N+1) columns of [q; q̇; U], and mp (kg).
  const Eigen::MatrixXd& solutionPoints() const { return solution_; }
  double solutionMp() const { return solutionMp_; }
  double largestDefect() const { return largestDefect_; }
  // IPOPT's multipliers ν of the Simpson defects (Lagrangian −mp + νᵀg), 2n × N: rows [q; q̇]
  // of interval k. The costate estimate of the direct problem at t_k + h/2 is λ = −ν
  // (LimitTrajectory.hpp).
  const Eigen::MatrixXd& simpsonMultipliers() const { return simpsonMultipliers_; }
  // The multipliers of the Hermite (midpoint) defects, 2n × N, same layout.
  const Eigen::MatrixXd& hermiteMultipliers() const { return hermiteMultipliers_; }
  Objective objective() const { return objective_; }
  // ρ: the running cost is J/ρ.
  double costScale() const { return rho_; }
  // The objective at x (after evaluate(x) or not: it needs x only).
  double objectiveValue(const double* x) const;
  Ipopt::SolverReturn status() const { return status_; }
  int iterations() const { return iterations_; }

  bool get_nlp_info(Ipopt::Index& n, Ipopt::Index& m, Ipopt::Index& nnz_jac_g, Ipopt::Index& nnz_h_lag,
                    IndexStyleEnum& index_style) override;
  bool get_bounds_info(Ipopt::Index n, Ipopt::Number* x_l, Ipopt::Number* x_u, Ipopt::Index m,
                       Ipopt::Number* g_l, Ipopt::Number* g_u) override;
  bool get_starting_point(Ipopt::Index n, bool init_x, Ipopt::Number* x, bool init_z, Ipopt::Number* z_L,
                          Ipopt::Number* z_U, Ipopt::Index m, bool init_lambda,
                          Ipopt::Number* lambda) override;
  bool eval_f(Ipopt::Index n, const Ipopt::Number* x, bool new_x, Ipopt::Number& obj_value) override;
  bool eval_grad_f(Ipopt::Index n, const Ipopt::Number* x, bool new_x, Ipopt::Number* grad_f) override;
  bool eval_g(Ipopt::Index n, const Ipopt::Number* x, bool new_x, Ipopt::Index m, Ipopt::Number* g) override;
  bool eval_jac_g(Ipopt::Index n, const Ipopt::Number* x, bool new_x, Ipopt::Index m, Ipopt::Index nele_jac,
                  Ipopt::Index* iRow, Ipopt::Index* jCol, Ipopt::Number* values) override;
  bool eval_h(Ipopt::Index n, const Ipopt::Number* x, bool new_x, Ipopt::Number obj_factor, Ipopt::Index m,
              const Ipopt::Number* lambda, bool new_lambda, Ipopt::Index nele_hess, Ipopt::Index* iRow,
              Ipopt::Index* jCol, Ipopt::Number* values) override;
  bool intermediate_callback(Ipopt::AlgorithmMode mode, Ipopt::Index iter, Ipopt::Number obj_value,
                             Ipopt::Number inf_pr, Ipopt::Number inf_du, Ipopt::Number mu,
                             Ipopt::Number d_norm, Ipopt::Number regularization_size, Ipopt::Number alpha_du,
                             Ipopt::Number alpha_pr, Ipopt::Index ls_trials, const Ipopt::IpoptData* ip_data,
                             Ipopt::IpoptCalculatedQuantities* ip_cq) override;
  void finalize_solution(Ipopt::SolverReturn status, Ipopt::Index n, const Ipopt::Number* x,
                         const Ipopt::Number* z_L, const Ipopt::Number* z_U, Ipopt::Index m,
                         const Ipopt::Number* g, const Ipopt::Number* lambda, Ipopt::Number obj_value,
                         const Ipopt::IpoptData* ip_data, Ipopt::IpoptCalculatedQuantities* ip_cq) override;

  // Exposed for the tests: the defects g(x) and the Jacobian triplets at x.
  void evaluate(const double* x);
  void constraintValues(double* g) const;
  // Calls emit(row, col, value) for every structural nonzero, in a fixed order.
  void jacobianEntries(const std::function<void(int, int, double)>& emit) const;
  // The Lagrangian Hessian's lower triangle, objFactor·∇²f + Σ λ_i ∇²g_i (∇²f = 0 for
  // MaximisePayload), for the multipliers `lambda` at x; emit(row, col, value) in a fixed
  // order, duplicates summed.
  void hessianEntries(const double* x, const double* lambda,
                      const std::function<void(int, int, double)>& emit, double objFactor = 0.0);

 private:
  int mpIndex() const { return points() * 3 * n_; }
  int var(int point, int block, int i) const { return (point * 3 + block) * n_ + i; }  // block 0 q, 1 q̇, 2 U
  // s: Simpson weight of collocation point j (h_0/6 at t = 0, h_{N−1}/6 at tf, (h_{k−1} +
  // h_k)/6 at inner node k, 4h_k/6 at the midpoint of interval k).
  double simpsonWeight(int point) const;
  // ∂(μᵀq̈)/∂[q, q̇, U, mp] at point values (3n + 1), exact.
  void firstDerivatives(const Eigen::VectorXd& q, const Eigen::VectorXd& qd, const Eigen::VectorXd& U,
                        const Eigen::VectorXd& mu, double mp, Eigen::VectorXd& out);

  std::shared_ptr<const RobotModel> model_;
  OptimalControlProblem problem_;
  int n_;
  int N_;
  Eigen::VectorXd nodes_;  // s, the mesh
  std::vector<double> h_;  // s, interval widths
  Eigen::VectorXd K1_, K2_;
  Eigen::MatrixXd guess_;
  double mpGuess_;
  const std::atomic<bool>* cancel_;
  std::function<void(int, double)> onIteration_;
  double settleSpread_ = 0.0;      // kg; 0: off
  double settleRel_ = 0.0;         // of |mp|
  int settleWindow_ = 0;           // iterations
  double settleDefect_ = 0.0;      // rad, rad/s (unscaled defects)
  double settleMu_ = 1e-7;         // IPOPT's barrier parameter
  std::vector<double> recentObjective_;  // the last settleWindow_ + 1 objective values
  bool settled_ = false;

  DynamicsWorkspace ws_;
  ForwardDynamicsDerivatives d_;
  Eigen::VectorXd q_, qd_, U_, tau0_, tau1_;
  // Per point: q̈ (n), ∂q̈/∂[q, q̇, U] (n × 3n), ∂q̈/∂mp (n).
  Eigen::MatrixXd qdd_, dqdd_dmp_;
  std::vector<Eigen::MatrixXd> J_;
  Eigen::VectorXd x_;  // the point the caches belong to
  bool haveX_ = false;
  bool exactHessian_;
  double torqueWeight_ = 0.0;  // ε, kg/s
  Objective objective_;
  double rho_ = 1.0;
  Eigen::MatrixXd W1s_, W2s_, Rs_;  // weights / ρ
  CostateTerms ct_;
  Eigen::VectorXd mu_, gPlus_, gMinus_;

  Eigen::MatrixXd solution_;
  NlpMultipliers startMultipliers_, solutionMultipliers_;
  bool haveStartMultipliers_ = false;
  Eigen::MatrixXd simpsonMultipliers_;
  Eigen::MatrixXd hermiteMultipliers_;
  double solutionMp_ = 0.0;
  double largestDefect_ = 0.0;
  Ipopt::SolverReturn status_ = Ipopt::INTERNAL_ERROR;
  int iterations_ = 0;
};

}  // namespace payload::direct
