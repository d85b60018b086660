#include "core/bvp/CollocationSystem.hpp"

#include "core/bvp/BvpProblem.hpp"

#include <algorithm>
#include <cmath>

// LAPACK: banded LU with partial pivoting and its solve (Fortran interface).
extern "C" {
void dgbtrf_(const int* m, const int* n, const int* kl, const int* ku, double* ab, const int* ldab, int* ipiv,
             int* info);
void dgbtrs_(const char* trans, const int* n, const int* kl, const int* ku, const int* nrhs, const double* ab,
             const int* ldab, const int* ipiv, double* b, const int* ldb, int* info, std::size_t transLength);
}

namespace payload::bvp {

CollocationSystem::CollocationSystem(BvpProblem& problem, const Eigen::VectorXd& t)
    : problem_(problem), t_(t), d_(problem.dimension()) {
  const int n = nodes();
  F_.resize(d_, n);
  Fmid_.resize(d_, n - 1);
  J_.assign(n, Eigen::MatrixXd(d_, d_));
  Jmid_.assign(n - 1, Eigen::MatrixXd(d_, d_));
  dgA_.resize(d_, d_);
  dgB_.resize(d_, d_);
  yBuffer_.resize(d_);
  fBuffer_.resize(d_);
  gBuffer_.resize(d_);
  matrix_.resize(d_ * n, d_ * n);
}

bool CollocationSystem::evaluate(const Eigen::MatrixXd& Y, Eigen::VectorXd& residual, bool jacobian) {
  const int n = nodes();
  residual.resize(d_ * n);
  for (int i = 0; i < n; ++i) {
    yBuffer_ = Y.col(i);
    problem_.evaluate(t_(i), yBuffer_, fBuffer_, jacobian ? &J_[i] : nullptr);
    F_.col(i) = fBuffer_;
  }
  problem_.boundary(Y.col(0), Y.col(n - 1), gBuffer_, jacobian ? &dgA_ : nullptr, jacobian ? &dgB_ : nullptr);
  residual.head(d_) = gBuffer_;
  for (int i = 0; i + 1 < n; ++i) {
    const double h = t_(i + 1) - t_(i);
    yBuffer_ = 0.5 * (Y.col(i) + Y.col(i + 1)) - (h / 8.0) * (F_.col(i + 1) - F_.col(i));
    problem_.evaluate(t_(i) + 0.5 * h, yBuffer_, fBuffer_, jacobian ? &Jmid_[i] : nullptr);
    Fmid_.col(i) = fBuffer_;
    residual.segment(d_ * (i + 1), d_) =
        Y.col(i + 1) - Y.col(i) - (h / 6.0) * (F_.col(i) + 4.0 * Fmid_.col(i) + F_.col(i + 1));
  }
  if (!residual.allFinite()) return false;
  if (jacobian) {
    if (!bandChecked_) {
      banded_ = separatedBoundaryConditions();
      bandChecked_ = true;
    }
    if (banded_) {
      factored_ = factorBanded();
      return true;
    }
    assemble();
    if (!matrix_.coeffs().allFinite()) {
      factored_ = false;
      return false;
    }
    if (!patternAnalysed_) {
      lu_.analyzePattern(matrix_);
      patternAnalysed_ = true;
    }
    lu_.factorize(matrix_);
    factored_ = lu_.info() == Eigen::Success;
  }
  return true;
}

bool CollocationSystem::separatedBoundaryConditions() {
  // Each boundary row must involve y_0 only or y_N only; the ones at t_0 go first.
  std::vector<int> left, right;
  for (int r = 0; r < d_; ++r) {
    const bool atStart = dgA_.row(r).cwiseAbs().maxCoeff() > 0.0;
    const bool atEnd = dgB_.row(r).cwiseAbs().maxCoeff() > 0.0;
    if (atStart && atEnd) return false;
    (atEnd ? right : left).push_back(r);
  }
  bcRowOrder_ = left;
  bcRowOrder_.insert(bcRowOrder_.end(), right.begin(), right.end());
  leftRows_ = static_cast<int>(left.size());
  kl_ = leftRows_ + d_ - 1;
  ku_ = 2 * d_ - 1 - leftRows_;
  ldab_ = 2 * kl_ + ku_ + 1;
  const int size = d_ * nodes();
  band_.assign(static_cast<size_t>(ldab_) * static_cast<size_t>(size), 0.0);
  pivots_.assign(static_cast<size_t>(size), 0);
  return true;
}

bool CollocationSystem::factorBanded() {
  const int n = nodes();
  const int size = d_ * n;
  std::fill(band_.begin(), band_.end(), 0.0);
  // Element (row, col) of the reordered matrix sits at band_[kl + ku + row − col + col·ldab].
  auto at = [&](int row, int col) -> double& {
    return band_[static_cast<size_t>(kl_ + ku_ + row - col) +
                 static_cast<size_t>(col) * static_cast<size_t>(ldab_)];
  };
  for (int k = 0; k < d_; ++k) {
    const int source = bcRowOrder_[static_cast<size_t>(k)];
    const bool atStart = k < leftRows_;
    const int row = atStart ? k : leftRows_ + d_ * (n - 1) + (k - leftRows_);
    const int col0 = atStart ? 0 : d_ * (n - 1);
    const Eigen::MatrixXd& block = atStart ? dgA_ : dgB_;
    for (int c = 0; c < d_; ++c) at(row, col0 + c) = block(source, c);
  }
  const Eigen::MatrixXd I = Eigen::MatrixXd::Identity(d_, d_);
  Eigen::MatrixXd left(d_, d_), right(d_, d_);
  for (int i = 0; i + 1 < n; ++i) {
    const double h = t_(i + 1) - t_(i);
    left.noalias() = -I - (h / 6.0) * (J_[i] + 2.0 * Jmid_[i] * (I + (h / 4.0) * J_[i]));
    right.noalias() = I - (h / 6.0) * (J_[i + 1] + 2.0 * Jmid_[i] * (I - (h / 4.0) * J_[i + 1]));
    const int row0 = leftRows_ + d_ * i;
    for (int c = 0; c < d_; ++c) {
      for (int r = 0; r < d_; ++r) {
        at(row0 + r, d_ * i + c) = left(r, c);
        at(row0 + r, d_ * (i + 1) + c) = right(r, c);
      }
    }
  }
  for (double v : band_) {
    if (!std::isfinite(v)) return false;
  }
  int info = 0;
  dgbtrf_(&size, &size, &kl_, &ku_, band_.data(), &ldab_, pivots_.data(), &info);
  return info == 0;
}

Eigen::VectorXd CollocationSystem::solve(const Eigen::VectorXd& b) const {
  if (!banded_) return lu_.solve(b);
  const int n = nodes();
  const int size = d_ * n;
  // Residual order [g; Φ_0; …] → banded row order [g at t_0; Φ_0; …; g at t_N].
  Eigen::VectorXd x(size);
  for (int k = 0; k < leftRows_; ++k) x(k) = b(bcRowOrder_[static_cast<size_t>(k)]);
  x.segment(leftRows_, d_ * (n - 1)) = b.segment(d_, d_ * (n - 1));
  for (int k = leftRows_; k < d_; ++k) x(d_ * (n - 1) + k) = b(bcRowOrder_[static_cast<size_t>(k)]);
  const char trans = 'N';
  const int one = 1;
  int info = 0;
  dgbtrs_(&trans, &size, &kl_, &ku_, &one, band_.data(), &ldab_, pivots_.data(), x.data(), &size, &info, 1);
  return x;
}

void CollocationSystem::assemble() {
  // Blocks of Φ_i (bvp4c's formulas; J_i = ∂f/∂y at node i, J_mid at the midpoint):
  //   ∂Φ_i/∂y_i     = −(I + h/6 · (J_i + 2 J_mid (I + h/4 · J_i)))
  //   ∂Φ_i/∂y_{i+1} =   I − h/6 · (J_{i+1} + 2 J_mid (I − h/4 · J_{i+1}))
  // Whole dense blocks are stored, zeros included, so the pattern is fixed on a mesh.
  const int n = nodes();
  std::vector<Eigen::Triplet<double>> entries;
  entries.reserve(static_cast<size_t>(2 * d_ * d_ * n));
  auto addBlock = [&](int row, int col, const Eigen::MatrixXd& block) {
    for (int c = 0; c < d_; ++c)
      for (int r = 0; r < d_; ++r) entries.emplace_back(row + r, col + c, block(r, c));
  };
  addBlock(0, 0, dgA_);
  addBlock(0, d_ * (n - 1), dgB_);
  const Eigen::MatrixXd I = Eigen::MatrixXd::Identity(d_, d_);
  Eigen::MatrixXd left(d_, d_), right(d_, d_);
  for (int i = 0; i + 1 < n; ++i) {
    const double h = t_(i + 1) - t_(i);
    left.noalias() = -I - (h / 6.0) * (J_[i] + 2.0 * Jmid_[i] * (I + (h / 4.0) * J_[i]));
    right.noalias() = I - (h / 6.0) * (J_[i + 1] + 2.0 * Jmid_[i] * (I - (h / 4.0) * J_[i + 1]));
    addBlock(d_ * (i + 1), d_ * i, left);
    addBlock(d_ * (i + 1), d_ * (i + 1), right);
  }
  matrix_.setFromTriplets(entries.begin(), entries.end());
}

}  // namespace payload::bvp
