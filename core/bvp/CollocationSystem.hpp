#pragma once

// The collocation equations of the three-point Lobatto IIIa (Simpson) scheme on one mesh,
// with their sparse Jacobian. Unknowns are the node values only (the midpoints are
// condensed analytically, as in bvp4c):
//   y_mid,i = (y_i + y_{i+1})/2 − h_i/8 · (f_{i+1} − f_i)
//   Φ_i     = y_{i+1} − y_i − h_i/6 · (f_i + 4 f(t_mid,i, y_mid,i) + f_{i+1}) = 0
// stacked after the d boundary conditions: r = [g(y_0, y_N); Φ_0; …; Φ_{N−1}].
//
// When every boundary condition involves only one end (separated conditions, as in the
// optimal-control problems), the rows are reordered [g at t_0; Φ_0; …; Φ_{N−1}; g at t_N]
// and the matrix is a staircase of blocks, factored by StaircaseLu (the pivots of banded LU
// with partial pivoting, without touching the zeros) in O(N d³).
// Otherwise the general sparse LU is used.

#include <Eigen/Core>
#include <Eigen/SparseCore>
#include <Eigen/SparseLU>

#include "core/bvp/StaircaseLu.hpp"

#include <vector>

namespace payload::bvp {

class BvpProblem;
struct Evaluators;

class CollocationSystem {
 public:
  // With evaluators, f is evaluated on their problems (in parallel when they have a pool);
  // problem is then used for the boundary conditions only.
  CollocationSystem(BvpProblem& problem, const Eigen::VectorXd& t, const Evaluators* evaluators = nullptr);

  int dimension() const { return d_; }
  int nodes() const { return static_cast<int>(t_.size()); }
  const Eigen::VectorXd& mesh() const { return t_; }

  // r(Y) into residual (d·nodes); with jacobian, also assembles and factors ∂r/∂Y.
  // Returns false when a value is not finite.
  bool evaluate(const Eigen::MatrixXd& Y, Eigen::VectorXd& residual, bool jacobian);
  // True when the last factorisation succeeded.
  bool factored() const { return factored_; }
  // Solves (∂r/∂Y) x = b with the last factorisation.
  Eigen::VectorXd solve(const Eigen::VectorXd& b) const;
  // True when the banded factorisation is in use.
  bool banded() const { return banded_; }

  // Node slopes f(t_i, y_i) of the last evaluate().
  const Eigen::MatrixXd& slopes() const { return F_; }
  // Slopes f(t_mid,i, y_mid,i) at the condensed midpoints of the last evaluate().
  const Eigen::MatrixXd& midpointSlopes() const { return Fmid_; }

 private:
  void assemble();
  bool factorBanded();
  bool separatedBoundaryConditions();

  BvpProblem& problem_;
  const Evaluators* evaluators_;
  Eigen::VectorXd t_;
  int d_;
  Eigen::MatrixXd F_, Fmid_;
  std::vector<Eigen::MatrixXd> J_, Jmid_;
  Eigen::MatrixXd dgA_, dgB_;
  Eigen::VectorXd gBuffer_;
  Eigen::SparseMatrix<double> matrix_;
  Eigen::SparseLU<Eigen::SparseMatrix<double>, Eigen::COLAMDOrdering<int>> lu_;
  bool patternAnalysed_ = false;
  bool factored_ = false;
  // Banded path: bcRowOrder_ lists the boundary rows, those at t_0 first (p of them).
  bool banded_ = false;
  bool bandChecked_ = false;
  int leftRows_ = 0;
  std::vector<int> bcRowOrder_;
  StaircaseLu staircase_;
  Eigen::MatrixXd boundaryLeft_, boundaryRight_, blockLeft_, blockRight_;  // scratch
  template <int D>
  void intervalBlocks(int i, double h);  // interval i's two blocks into blockLeft_, blockRight_
};

}  // namespace payload::bvp
