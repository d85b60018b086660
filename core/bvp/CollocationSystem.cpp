#include "core/bvp/CollocationSystem.hpp"

#include "core/bvp/BvpProblem.hpp"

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
