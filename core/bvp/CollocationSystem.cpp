#include "core/bvp/CollocationSystem.hpp"

#include "core/bvp/BvpProblem.hpp"
#include "core/bvp/PointPool.hpp"

#include <algorithm>
#include <cmath>

namespace payload::bvp {

CollocationSystem::CollocationSystem(BvpProblem& problem, const Eigen::VectorXd& t,
                                     const Evaluators* evaluators)
    : problem_(problem), evaluators_(evaluators), t_(t), d_(problem.dimension()) {
  const int n = nodes();
  F_.resize(d_, n);
  Fmid_.resize(d_, n - 1);
  J_.assign(n, Eigen::MatrixXd(d_, d_));
  Jmid_.assign(n - 1, Eigen::MatrixXd(d_, d_));
  dgA_.resize(d_, d_);
  dgB_.resize(d_, d_);
  gBuffer_.resize(d_);
  matrix_.resize(d_ * n, d_ * n);
  blockLeft_.resize(d_, d_);
  blockRight_.resize(d_, d_);
}

bool CollocationSystem::evaluate(const Eigen::MatrixXd& Y, Eigen::VectorXd& residual, bool jacobian) {
  const int n = nodes();
  residual.resize(d_ * n);
  // Nodes [begin, end) and the intervals that start at them, on one problem object. The
  // last interval of a piece needs f at the next piece's first node: evaluated here again
  // (with its Jacobian into scratch when one is asked for, so that f comes from the same
  // code path as the owner's and the pieces give the serial numbers bit for bit).
  auto piece = [&](BvpProblem& on, int begin, int end) {
    Eigen::VectorXd y(d_), f(d_), fNext(d_);
    for (int i = begin; i < end; ++i) {
      y = Y.col(i);
      on.evaluate(t_(i), y, f, jacobian ? &J_[i] : nullptr);
      F_.col(i) = f;
    }
    if (end < n) {                    // only when the nodes are split among threads
      Eigen::MatrixXd Jnext(d_, d_);  // d×d, as J_ (problems may assume it); discarded
      y = Y.col(end);
      on.evaluate(t_(end), y, fNext, jacobian ? &Jnext : nullptr);
    }
    for (int i = begin; i < std::min(end, n - 1); ++i) {
      const double h = t_(i + 1) - t_(i);
      const Eigen::Map<const Eigen::VectorXd> fRight(i + 1 < end ? F_.col(i + 1).data() : fNext.data(), d_);
      y = 0.5 * (Y.col(i) + Y.col(i + 1)) - (h / 8.0) * (fRight - F_.col(i));
      on.evaluate(t_(i) + 0.5 * h, y, f, jacobian ? &Jmid_[i] : nullptr);
      Fmid_.col(i) = f;
      residual.segment(d_ * (i + 1), d_) =
          Y.col(i + 1) - Y.col(i) - (h / 6.0) * (F_.col(i) + 4.0 * f + fRight);
    }
  };
  if (evaluators_) {
    evaluators_->run(n, piece);
  } else {
    piece(problem_, 0, n);
  }
  problem_.boundary(Y.col(0), Y.col(n - 1), gBuffer_, jacobian ? &dgA_ : nullptr, jacobian ? &dgB_ : nullptr);
  residual.head(d_) = gBuffer_;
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
  staircase_.resize(d_, leftRows_, nodes() - 1);
  return true;
}

// The blocks of assemble() for interval i into blockLeft_ and blockRight_, expanded so that
// the two products are the only matrix products:
//   ∂Φ_i/∂y_i     = −I − h/6 J_i     − h/3 J_mid − h²/12 J_mid J_i
//   ∂Φ_i/∂y_{i+1} =  I − h/6 J_{i+1} − h/3 J_mid + h²/12 J_mid J_{i+1}
template <int D>
void CollocationSystem::intervalBlocks(int i, double h) {
  // D×D when the size is fixed (Eigen then unrolls and vectorises the products), else d_×d_.
  constexpr int S = D > 0 ? D : Eigen::Dynamic;
  using Block = Eigen::Matrix<double, S, S>;
  const int d = D > 0 ? D : d_;
  const Eigen::Map<const Block> Ji(J_[static_cast<size_t>(i)].data(), d, d);
  const Eigen::Map<const Block> Jnext(J_[static_cast<size_t>(i) + 1].data(), d, d);
  const Eigen::Map<const Block> Jm(Jmid_[static_cast<size_t>(i)].data(), d, d);
  Eigen::Map<Block> left(blockLeft_.data(), d, d);
  Eigen::Map<Block> right(blockRight_.data(), d, d);
  left.noalias() = Jm.lazyProduct(Ji);
  left *= -h * h / 12.0;
  left.noalias() -= (h / 6.0) * Ji + (h / 3.0) * Jm;
  left.diagonal().array() -= 1.0;
  right.noalias() = Jm.lazyProduct(Jnext);
  right *= h * h / 12.0;
  right.noalias() -= (h / 6.0) * Jnext + (h / 3.0) * Jm;
  right.diagonal().array() += 1.0;
}

bool CollocationSystem::factorBanded() {
  const int n = nodes();
  Eigen::MatrixXd& Ga = boundaryLeft_;
  Eigen::MatrixXd& Gb = boundaryRight_;
  Ga.resize(leftRows_, d_);
  Gb.resize(d_ - leftRows_, d_);
  for (int k = 0; k < d_; ++k) {
    const int source = bcRowOrder_[static_cast<size_t>(k)];
    if (k < leftRows_) {
      Ga.row(k) = dgA_.row(source);
    } else {
      Gb.row(k - leftRows_) = dgB_.row(source);
    }
  }
  staircase_.setBoundary(Ga, Gb);
  for (int i = 0; i + 1 < n; ++i) {
    const double h = t_(i + 1) - t_(i);
    switch (d_) {  // the usual arms' sizes (d = 4n, n = 1…6) fixed at compile time
      case 4: intervalBlocks<4>(i, h); break;
      case 8: intervalBlocks<8>(i, h); break;
      case 12: intervalBlocks<12>(i, h); break;
      case 16: intervalBlocks<16>(i, h); break;
      case 20: intervalBlocks<20>(i, h); break;
      case 24: intervalBlocks<24>(i, h); break;
      default: intervalBlocks<0>(i, h); break;
    }
    staircase_.setInterval(i, blockLeft_.data(), blockRight_.data());
  }
  return staircase_.factor();  // false on a value that is not finite, too
}

Eigen::VectorXd CollocationSystem::solve(const Eigen::VectorXd& b) const {
  if (!banded_) return lu_.solve(b);
  const int n = nodes();
  const int size = d_ * n;
  // Residual order [g; Φ_0; …] → banded row order [g at t_0; Φ_0; …; g at t_N].
  Eigen::VectorXd x(size);  // scratch: b in the staircase's row order
  for (int k = 0; k < leftRows_; ++k) x(k) = b(bcRowOrder_[static_cast<size_t>(k)]);
  x.segment(leftRows_, d_ * (n - 1)) = b.segment(d_, d_ * (n - 1));
  for (int k = leftRows_; k < d_; ++k) x(d_ * (n - 1) + k) = b(bcRowOrder_[static_cast<size_t>(k)]);
  Eigen::VectorXd solution(size);
  staircase_.solve(x.data(), solution.data());
  return solution;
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
