#pragma once

// Internal to core/dynamics: the Cholesky factorisation D = L Lᵀ of the n×n mass matrix
// (n ≤ 32 joints, InputLimits.hpp) by plain loops. For an arm's sizes this takes several
// times fewer instructions than Eigen's dynamic-size LLT, whose solves go through its
// blocked triangular-matrix kernels (the two-link search spent 8 % of its instructions
// there). Same numbers as Eigen::LLT to round-off, same failure rule: a pivot ≤ 0 fails
// (a NaN pivot does not, so a NaN state gives NaN accelerations, as before).

#include <Eigen/Core>

#include <cmath>

namespace payload {

class SmallCholesky {
 public:
  explicit SmallCholesky(int n) : n_(n), L_(n, n), inverseDiagonal_(n) {}

  // Factors the lower triangle of A (n×n). False when A is not positive definite.
  bool compute(const Eigen::MatrixXd& A) {
    const int n = n_;
    for (int j = 0; j < n; ++j) {
      double pivot = A(j, j);
      for (int k = 0; k < j; ++k) pivot -= L_(j, k) * L_(j, k);
      if (pivot <= 0.0) return false;
      const double Ljj = std::sqrt(pivot);
      L_(j, j) = Ljj;
      inverseDiagonal_(j) = 1.0 / Ljj;
      for (int i = j + 1; i < n; ++i) {
        double s = A(i, j);
        for (int k = 0; k < j; ++k) s -= L_(i, k) * L_(j, k);
        L_(i, j) = s * inverseDiagonal_(j);
      }
    }
    return true;
  }

  // b ← D⁻¹ b: L y = b forward, then Lᵀ x = y backward.
  void solveInPlace(double* b) const {
    const int n = n_;
    for (int i = 0; i < n; ++i) {
      double s = b[i];
      for (int k = 0; k < i; ++k) s -= L_(i, k) * b[k];
      b[i] = s * inverseDiagonal_(i);
    }
    for (int i = n - 1; i >= 0; --i) {
      double s = b[i];
      for (int k = i + 1; k < n; ++k) s -= L_(k, i) * b[k];
      b[i] = s * inverseDiagonal_(i);
    }
  }
  void solveInPlace(Eigen::VectorXd& b) const { solveInPlace(b.data()); }
  // Each column of B (n × m, column-major).
  void solveInPlace(Eigen::MatrixXd& B) const {
    for (Eigen::Index c = 0; c < B.cols(); ++c) solveInPlace(B.col(c).data());
  }
  // Z ← D⁻¹.
  void inverse(Eigen::MatrixXd& Z) const {
    Z.setIdentity(n_, n_);
    solveInPlace(Z);
  }

 private:
  int n_;
  Eigen::MatrixXd L_;  // lower triangle used
  Eigen::VectorXd inverseDiagonal_;
};

}  // namespace payload
