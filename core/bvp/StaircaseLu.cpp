#include "core/bvp/StaircaseLu.hpp"

#include <algorithm>
#include <cmath>
#include <utility>

namespace payload::bvp {

void StaircaseLu::resize(int d, int p, int intervals) {
  d_ = d;
  p_ = p;
  intervals_ = intervals;
  m_ = p + d;
  panelSize_ = static_cast<size_t>(m_) * static_cast<size_t>(2 * d);
  panels_.assign(panelSize_ * static_cast<size_t>(intervals), 0.0);
  pivots_.assign(static_cast<size_t>(d) * static_cast<size_t>(intervals), 0);
  Ga_.setZero(p, d);
  last_.setZero(d, d);
  lastPivots_.assign(static_cast<size_t>(d), 0);
}

void StaircaseLu::setBoundary(const Eigen::MatrixXd& Ga, const Eigen::MatrixXd& Gb) {
  Ga_ = Ga;
  last_.bottomRows(d_ - p_) = Gb;
}

void StaircaseLu::setInterval(int k, const Eigen::MatrixXd& A, const Eigen::MatrixXd& B) {
  setInterval(k, A.data(), B.data());
}

void StaircaseLu::setInterval(int k, const double* A, const double* B) {
  for (int c = 0; c < d_; ++c) {
    for (int r = 0; r < d_; ++r) {
      panel(k, p_ + r, c) = A[static_cast<size_t>(c) * d_ + r];
      panel(k, p_ + r, d_ + c) = B[static_cast<size_t>(c) * d_ + r];
    }
  }
}

namespace {

// Column j of the elimination: pivot search in rows j..m−1, the row interchange over
// columns j..cols−1, the multipliers, and the update of columns j+1..cols−1 (a column whose
// row-j entry is 0 is left as it is). Rows j+1..m−1 of a column are `below` entries: with
// Below > 0 (fixed sizes, ColumnStep) an Eigen fixed-size segment, which Eigen vectorises,
// else a plain loop; the same operations either way.
template <int Below>
inline bool columnStep(double* a, int m, int cols, int j, int* pivots) {
  auto at = [&](int r, int c) -> double& { return a[static_cast<size_t>(c) * m + r]; };
  int pivot = j;
  double largest = std::abs(at(j, j));
  for (int r = j + 1; r < m; ++r) {
    const double v = std::abs(at(r, j));
    if (v > largest) {
      largest = v;
      pivot = r;
    }
  }
  if (!(largest > 0.0) || !std::isfinite(largest)) return false;
  pivots[j] = pivot;
  if (pivot != j) {
    for (int c = j; c < cols; ++c) std::swap(at(j, c), at(pivot, c));
  }
  const double inverse = 1.0 / at(j, j);
  double* lcol = &at(0, j);
  for (int r = j + 1; r < m; ++r) lcol[r] *= inverse;
  for (int c = j + 1; c < cols; ++c) {
    double* col = &at(0, c);
    const double x = col[j];
    if (x == 0.0) continue;
    if constexpr (Below > 0) {
      using Segment = Eigen::Matrix<double, Below, 1>;
      Eigen::Map<Segment>(col + j + 1) -= Eigen::Map<const Segment>(lcol + j + 1) * x;
    } else {
      for (int r = j + 1; r < m; ++r) col[r] -= lcol[r] * x;
    }
  }
  return true;
}

// Step j of the forward elimination on the right-hand side `work` (m rows) with the
// multipliers in column j of the factored m-row panel a; Below as in columnStep.
template <int Below>
inline void forwardStep(const double* a, int m, const int* pivots, double* work, int j) {
  if (pivots[j] != j) std::swap(work[j], work[pivots[j]]);
  const double v = work[j];
  const double* lcol = a + static_cast<size_t>(j) * m;
  if constexpr (Below > 0) {
    using Segment = Eigen::Matrix<double, Below, 1>;
    Eigen::Map<Segment>(work + j + 1) -= Eigen::Map<const Segment>(lcol + j + 1) * v;
  } else {
    for (int r = j + 1; r < m; ++r) work[r] -= lcol[r] * v;
  }
}

template <int M, int... J>
void forwardFixed(const double* a, const int* pivots, double* work, std::integer_sequence<int, J...>) {
  (forwardStep<M - J - 1>(a, M, pivots, work, J), ...);
}

template <int M, int Cols, int... J>
bool eliminateFixed(double* a, int* pivots, std::integer_sequence<int, J...>) {
  return (columnStep<(M - J - 1 > 0 ? M - J - 1 : 0)>(a, M, Cols, J, pivots) && ...);
}

}  // namespace

template <int M, int Cols, int Columns>
bool StaircaseLu::eliminate(double* a, int mRuntime, int colsRuntime, int columnsRuntime, int* pivots) {
  if constexpr (M > 0) {
    return eliminateFixed<M, Cols>(a, pivots, std::make_integer_sequence<int, Columns>{});
  } else {
    for (int j = 0; j < columnsRuntime; ++j)
      if (!columnStep<0>(a, mRuntime, colsRuntime, j, pivots)) return false;
    return true;
  }
}

// The sizes of the usual arms (d = 4n unknowns, p = 2n conditions at t_0, n = 1…6) as
// compile-time constants: the loops then have fixed trip counts, which the compiler unrolls
// (short runtime-length loops cost several times their flops). The same operations in the
// same order as the runtime-size instance (D = 0): the same numbers in the default build (an
// instruction set with fused multiply-adds, PAYLOAD_ARCH, may contract them differently).
#define PAYLOAD_STAIRCASE_SIZES(CALL) \
  if (2 * p_ == d_) {                 \
    switch (d_) {                     \
      case 4: return CALL(4, 2);      \
      case 8: return CALL(8, 4);      \
      case 12: return CALL(12, 6);    \
      case 16: return CALL(16, 8);    \
      case 20: return CALL(20, 10);   \
      case 24: return CALL(24, 12);   \
      default: break;                 \
    }                                 \
  }                                   \
  return CALL(0, 0)

bool StaircaseLu::factor() {
#define PAYLOAD_FACTOR(D, P) factorSized<D, P>()
  PAYLOAD_STAIRCASE_SIZES(PAYLOAD_FACTOR);
#undef PAYLOAD_FACTOR
}

void StaircaseLu::solve(const double* b, double* x) const {
#define PAYLOAD_SOLVE(D, P) solveSized<D, P>(b, x)
  PAYLOAD_STAIRCASE_SIZES(PAYLOAD_SOLVE);
#undef PAYLOAD_SOLVE
}

template <int D, int P>
bool StaircaseLu::factorSized() {
  const int d = D > 0 ? D : d_, p = D > 0 ? P : p_;
  constexpr int M = D > 0 ? D + P : 0;
  for (double v : panels_) {
    if (!std::isfinite(v)) return false;
  }
  if (!Ga_.allFinite() || !last_.bottomRows(d - p).allFinite()) return false;
  // Rows carried into panel k: for k = 0 the conditions at t_0 (on y_0 only).
  for (int c = 0; c < d; ++c) {
    for (int r = 0; r < p; ++r) {
      panel(0, r, c) = Ga_(r, c);
      panel(0, r, d + c) = 0.0;
    }
  }
  for (int k = 0; k < intervals_; ++k) {
    double* a = &panels_[static_cast<size_t>(k) * panelSize_];
    if (!eliminate<M, 2 * D, D>(a, m_, 2 * d, d, &pivots_[static_cast<size_t>(k) * d])) return false;
    // The p rows below the pivots now vanish on y_k; their y_{k+1} part is carried on.
    for (int c = 0; c < d; ++c) {
      for (int r = 0; r < p; ++r) {
        const double v = panel(k, d + r, d + c);
        if (k + 1 < intervals_) {
          panel(k + 1, r, c) = v;
          panel(k + 1, r, d + c) = 0.0;
        } else {
          last_(r, c) = v;
        }
      }
    }
  }
  if (intervals_ == 0) last_.topRows(p) = Ga_;
  return eliminate<D, D, D>(last_.data(), d, d, d, lastPivots_.data());
}

template <int D, int P>
void StaircaseLu::solveSized(const double* b, double* x) const {
  const int d = D > 0 ? D : d_, p = D > 0 ? P : p_, m = D > 0 ? D + P : m_;
  // Forward: the same interchanges and eliminations on b, panel by panel. z_k (the pivot
  // rows' right-hand side) is kept in x's slot for y_k until the back substitution.
  double w[256];  // m = p + d ≤ 2d = 256 for a 32-joint arm (d = 4n, InputLimits.hpp)
  std::vector<double> heap;
  double* work = w;
  if (m > static_cast<int>(sizeof w / sizeof w[0])) {
    heap.resize(static_cast<size_t>(m));
    work = heap.data();
  }
  for (int r = 0; r < p; ++r) work[r] = b[r];
  for (int k = 0; k < intervals_; ++k) {
    for (int r = 0; r < d; ++r) work[p + r] = b[p + static_cast<size_t>(k) * d + r];
    const int* pivots = &pivots_[static_cast<size_t>(k) * d];
    const double* a = &panels_[static_cast<size_t>(k) * (static_cast<size_t>(m) * 2 * d)];  // m × 2d
    if constexpr (D > 0) {
      forwardFixed<D + P>(a, pivots, work, std::make_integer_sequence<int, D>{});
    } else {
      for (int j = 0; j < d; ++j) forwardStep<0>(a, m, pivots, work, j);
    }
    for (int r = 0; r < d; ++r) x[static_cast<size_t>(k) * d + r] = work[r];
    for (int r = 0; r < p; ++r) work[r] = work[d + r];
  }
  // The final block: [carried rows; conditions at t_N] on y_N.
  double* xN = x + static_cast<size_t>(intervals_) * d;
  for (int r = 0; r < p; ++r) xN[r] = work[r];
  for (int r = p; r < d; ++r) xN[r] = b[p + static_cast<size_t>(intervals_) * d + (r - p)];
  for (int j = 0; j < d; ++j) {
    if (lastPivots_[static_cast<size_t>(j)] != j) std::swap(xN[j], xN[lastPivots_[static_cast<size_t>(j)]]);
    for (int r = j + 1; r < d; ++r) xN[r] -= last_(r, j) * xN[j];
  }
  for (int r = d - 1; r >= 0; --r) {
    double s = xN[r];
    for (int c = r + 1; c < d; ++c) s -= last_(r, c) * xN[c];
    xN[r] = s / last_(r, r);
  }
  // Back substitution: U_k11 y_k = z_k − U_k12 y_{k+1}.
  for (int k = intervals_ - 1; k >= 0; --k) {
    double* xk = x + static_cast<size_t>(k) * d;
    const double* xnext = xk + d;
    const double* a = &panels_[static_cast<size_t>(k) * (static_cast<size_t>(m) * 2 * d)];
    auto u = [&](int r, int c) { return a[static_cast<size_t>(c) * m + r]; };
    for (int r = d - 1; r >= 0; --r) {
      double s = xk[r];
      for (int c = 0; c < d; ++c) s -= u(r, d + c) * xnext[c];
      for (int c = r + 1; c < d; ++c) s -= u(r, c) * xk[c];
      xk[r] = s / u(r, r);
    }
  }
}

}  // namespace payload::bvp
