#pragma once

// Residual control and mesh adaptation of the collocation solver (bvp4c's scheme).

#include <Eigen/Core>

namespace payload::bvp {

class BvpProblem;
struct Evaluators;

// Per interval, the size of the residual r(t) = S'(t) − f(t, S(t)) of the cubic
// interpolant S, scaled componentwise by max(|f|, absTol/relTol), as the L2 norm over the
// interval by five-point Lobatto quadrature (r vanishes at the two end points, which
// leaves the points (1 ± √(3/7))/2 with weight 49/180 and the midpoint with 16/45):
//   res_i = sqrt(h_i · Σ_k w_k ‖r(τ_k) / scale(τ_k)‖²).
// The solution is accepted when max_i res_i < relTol. Returns false on non-finite values.
// fMid (d × intervals), when not null, holds f(t_mid, S(t_mid)) from the collocation
// equations at the same y (S(t_mid) is the condensed midpoint there): it is used instead
// of evaluating f again at the midpoints. With evaluators, f is evaluated on their problems
// (problem itself is then unused), in parallel when they have a pool.
bool intervalResiduals(BvpProblem& problem, const Eigen::VectorXd& t, const Eigen::MatrixXd& y,
                       const Eigen::MatrixXd& f, double relTol, double absTol, Eigen::VectorXd& residuals,
                       const Eigen::MatrixXd* fMid = nullptr, const Evaluators* evaluators = nullptr);

// A new mesh from the residuals: an interval whose residual is above relTol is split in
// 1 + ⌈√(res/relTol) − 1⌉ equal pieces (at most 5; bvp4c adds one or two points); where
// three neighbouring intervals are all below relTol/20 they become two (unless `merge` is
// false). New values come from the cubic interpolant.
void refineMesh(const Eigen::VectorXd& t, const Eigen::MatrixXd& y, const Eigen::MatrixXd& f,
                const Eigen::VectorXd& residuals, double relTol, Eigen::VectorXd& newT,
                Eigen::MatrixXd& newY, bool merge = true);

}  // namespace payload::bvp
