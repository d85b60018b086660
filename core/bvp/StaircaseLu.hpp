#pragma once

// LU factorisation with partial pivoting of the collocation Jacobian when the boundary
// conditions are separated (CollocationSystem.hpp). Rows in the order
//   [Ga; A_0 B_0; A_1 B_1; …; A_{N−1} B_{N−1}; Gb],
// columns y_0, y_1, …, y_N (d each): Ga (p×d) acts on y_0, Gb (q×d, p + q = d) on y_N, and
// interval k's d rows on y_k (A_k) and y_{k+1} (B_k). The elimination runs panel by panel:
// the p rows carried from the previous panel stacked on A_k B_k, d columns eliminated with
// row pivoting inside the panel; the p rows left over carry on to the next one. These are
// the pivots banded LU with partial pivoting would choose (the candidates for a column are
// exactly the rows of its panel), but the zeros outside the blocks are never touched:
// O(N (p + d) d²) flops. Plain loops (Eigen fixed-size segments at the usual sizes,
// StaircaseLu.cpp), no allocation after the first factorisation of a size.

#include <Eigen/Core>

#include <vector>

namespace payload::bvp {

class StaircaseLu {
 public:
  // Sizes for N intervals, d unknowns per node, p conditions at t_0 (0 ≤ p ≤ d).
  void resize(int d, int p, int intervals);
  // The blocks (before factor()): Ga is p×d, Gb is (d − p)×d, A and B are d×d.
  void setBoundary(const Eigen::MatrixXd& Ga, const Eigen::MatrixXd& Gb);
  void setInterval(int k, const Eigen::MatrixXd& A, const Eigen::MatrixXd& B);
  void setInterval(int k, const double* A, const double* B);  // column-major d×d each
  // False when a pivot is exactly zero (the matrix is singular) or a value is not finite.
  bool factor();
  // x = M⁻¹ b, b in the row order above (size d·(N + 1)); x ordered y_0, …, y_N.
  void solve(const double* b, double* x) const;

 private:
  double& panel(int k, int row, int col) {
    return panels_[static_cast<size_t>(k) * panelSize_ + static_cast<size_t>(col) * m_ + row];
  }
  double panel(int k, int row, int col) const {
    return panels_[static_cast<size_t>(k) * panelSize_ + static_cast<size_t>(col) * m_ + row];
  }
  // Eliminates `columns` columns of the column-major m×cols block at a with row pivoting;
  // the sizes fixed at compile time when M > 0 (StaircaseLu.cpp), else taken at run time.
  template <int M, int Cols, int Columns>
  static bool eliminate(double* a, int m, int cols, int columns, int* pivots);
  // factor() and solve() for d = D, p = P fixed at compile time (D > 0), or any size (D = 0).
  template <int D, int P>
  bool factorSized();
  template <int D, int P>
  void solveSized(const double* b, double* x) const;

  int d_ = 0, p_ = 0, intervals_ = 0, m_ = 0;
  size_t panelSize_ = 0;
  std::vector<double> panels_;  // per interval: m × 2d, column-major (L below, U on top)
  std::vector<int> pivots_;     // per interval: d row interchanges inside its panel
  Eigen::MatrixXd Ga_, last_;   // Ga; the final d×d block [carried rows; Gb], factored
  std::vector<int> lastPivots_;
};

}  // namespace payload::bvp
