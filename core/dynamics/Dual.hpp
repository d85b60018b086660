#pragma once

// Forward-mode automatic differentiation scalars for the exact dynamics derivatives.
//   Dual<N>:  value and gradient over N directions (first order).
//   Dual2<N>: value, gradient and the packed upper triangle of the Hessian over N
//             directions (a truncated second-order Taylor polynomial).
// N is fixed at compile time, so these scalars never touch the heap; the dynamics
// algorithms are templates over the scalar and run unchanged on double, Dual and Dual2.

#include <Eigen/Core>

#include <cmath>

// The first-order operators are a few flops each, called millions of times per solve: the
// compiler must inline them (GCC 12 otherwise keeps some as calls, which cost more than
// the arithmetic; first derivatives measured 1.4 → 1.1 µs for the two-link arm, 6.3 → 5.2
// µs for the PUMA). The second-order ones are left to the compiler: forced, they bloat the
// code (4× the compile time) and run no faster.
#if defined(__GNUC__) || defined(__clang__)
#define PAYLOAD_AD_INLINE [[gnu::always_inline]] inline
#else
#define PAYLOAD_AD_INLINE inline
#endif

namespace payload::ad {

struct NoInit {};

template <int N>
struct Dual {
  static constexpr int kDirections = N;
  double v;
  double d[N];

  Dual() : v(0.0) {
    for (int k = 0; k < N; ++k) d[k] = 0.0;
  }
  Dual(double x) : v(x) {  // NOLINT(google-explicit-constructor): constants mix freely
    for (int k = 0; k < N; ++k) d[k] = 0.0;
  }
  explicit Dual(NoInit) : v(0.0) {}

  Dual& operator+=(const Dual& b) {
    v += b.v;
    for (int k = 0; k < N; ++k) d[k] += b.d[k];
    return *this;
  }
  Dual& operator-=(const Dual& b) {
    v -= b.v;
    for (int k = 0; k < N; ++k) d[k] -= b.d[k];
    return *this;
  }
  Dual& operator*=(double s) {
    v *= s;
    for (int k = 0; k < N; ++k) d[k] *= s;
    return *this;
  }
};

template <int N>
PAYLOAD_AD_INLINE Dual<N> operator+(const Dual<N>& a, const Dual<N>& b) {
  Dual<N> r{NoInit{}};
  r.v = a.v + b.v;
  for (int k = 0; k < N; ++k) r.d[k] = a.d[k] + b.d[k];
  return r;
}
template <int N>
PAYLOAD_AD_INLINE Dual<N> operator-(const Dual<N>& a, const Dual<N>& b) {
  Dual<N> r{NoInit{}};
  r.v = a.v - b.v;
  for (int k = 0; k < N; ++k) r.d[k] = a.d[k] - b.d[k];
  return r;
}
template <int N>
PAYLOAD_AD_INLINE Dual<N> operator-(const Dual<N>& a) {
  Dual<N> r{NoInit{}};
  r.v = -a.v;
  for (int k = 0; k < N; ++k) r.d[k] = -a.d[k];
  return r;
}
template <int N>
PAYLOAD_AD_INLINE Dual<N> operator*(const Dual<N>& a, const Dual<N>& b) {
  Dual<N> r{NoInit{}};
  r.v = a.v * b.v;
  for (int k = 0; k < N; ++k) r.d[k] = a.v * b.d[k] + b.v * a.d[k];
  return r;
}
template <int N>
PAYLOAD_AD_INLINE Dual<N> operator*(const Dual<N>& a, double s) {
  Dual<N> r{NoInit{}};
  r.v = a.v * s;
  for (int k = 0; k < N; ++k) r.d[k] = a.d[k] * s;
  return r;
}
template <int N>
PAYLOAD_AD_INLINE Dual<N> operator*(double s, const Dual<N>& a) {
  return a * s;
}
template <int N>
PAYLOAD_AD_INLINE Dual<N> operator+(const Dual<N>& a, double s) {
  Dual<N> r = a;
  r.v += s;
  return r;
}
template <int N>
PAYLOAD_AD_INLINE Dual<N> operator+(double s, const Dual<N>& a) {
  return a + s;
}
template <int N>
PAYLOAD_AD_INLINE Dual<N> operator-(const Dual<N>& a, double s) {
  Dual<N> r = a;
  r.v -= s;
  return r;
}
template <int N>
PAYLOAD_AD_INLINE Dual<N> operator-(double s, const Dual<N>& a) {
  Dual<N> r = -a;
  r.v += s;
  return r;
}
template <int N>
PAYLOAD_AD_INLINE Dual<N> sin(const Dual<N>& a) {
  const double c = std::cos(a.v);
  Dual<N> r = a * c;
  r.v = std::sin(a.v);
  return r;
}
template <int N>
PAYLOAD_AD_INLINE Dual<N> cos(const Dual<N>& a) {
  const double s = std::sin(a.v);
  Dual<N> r = a * (-s);
  r.v = std::cos(a.v);
  return r;
}

// Second order: h holds the upper triangle of the Hessian row by row, (0,0), (0,1), ...,
// (0,N-1), (1,1), ..., (N-1,N-1).
template <int N>
struct Dual2 {
  static constexpr int kDirections = N;
  static constexpr int kHessian = N * (N + 1) / 2;
  double v;
  double g[N];
  double h[kHessian];

  Dual2() : v(0.0) { zeroDerivatives(); }
  Dual2(double x) : v(x) { zeroDerivatives(); }  // NOLINT(google-explicit-constructor)
  explicit Dual2(NoInit) : v(0.0) {}

  void zeroDerivatives() {
    for (int k = 0; k < N; ++k) g[k] = 0.0;
    for (int k = 0; k < kHessian; ++k) h[k] = 0.0;
  }
  Dual2& operator+=(const Dual2& b) {
    v += b.v;
    for (int k = 0; k < N; ++k) g[k] += b.g[k];
    for (int k = 0; k < kHessian; ++k) h[k] += b.h[k];
    return *this;
  }
  Dual2& operator-=(const Dual2& b) {
    v -= b.v;
    for (int k = 0; k < N; ++k) g[k] -= b.g[k];
    for (int k = 0; k < kHessian; ++k) h[k] -= b.h[k];
    return *this;
  }
  Dual2& operator*=(double s) {
    v *= s;
    for (int k = 0; k < N; ++k) g[k] *= s;
    for (int k = 0; k < kHessian; ++k) h[k] *= s;
    return *this;
  }
};

template <int N>
inline Dual2<N> operator+(const Dual2<N>& a, const Dual2<N>& b) {
  Dual2<N> r{NoInit{}};
  r.v = a.v + b.v;
  for (int k = 0; k < N; ++k) r.g[k] = a.g[k] + b.g[k];
  for (int k = 0; k < Dual2<N>::kHessian; ++k) r.h[k] = a.h[k] + b.h[k];
  return r;
}
template <int N>
inline Dual2<N> operator-(const Dual2<N>& a, const Dual2<N>& b) {
  Dual2<N> r{NoInit{}};
  r.v = a.v - b.v;
  for (int k = 0; k < N; ++k) r.g[k] = a.g[k] - b.g[k];
  for (int k = 0; k < Dual2<N>::kHessian; ++k) r.h[k] = a.h[k] - b.h[k];
  return r;
}
template <int N>
inline Dual2<N> operator-(const Dual2<N>& a) {
  Dual2<N> r{NoInit{}};
  r.v = -a.v;
  for (int k = 0; k < N; ++k) r.g[k] = -a.g[k];
  for (int k = 0; k < Dual2<N>::kHessian; ++k) r.h[k] = -a.h[k];
  return r;
}
template <int N>
inline Dual2<N> operator*(const Dual2<N>& a, const Dual2<N>& b) {
  Dual2<N> r{NoInit{}};
  r.v = a.v * b.v;
  for (int k = 0; k < N; ++k) r.g[k] = a.v * b.g[k] + b.v * a.g[k];
  int idx = 0;
  for (int i = 0; i < N; ++i) {
    const double ai = a.g[i], bi = b.g[i];
    for (int j = i; j < N; ++j, ++idx) r.h[idx] = a.v * b.h[idx] + b.v * a.h[idx] + ai * b.g[j] + bi * a.g[j];
  }
  return r;
}
template <int N>
inline Dual2<N> operator*(const Dual2<N>& a, double s) {
  Dual2<N> r{NoInit{}};
  r.v = a.v * s;
  for (int k = 0; k < N; ++k) r.g[k] = a.g[k] * s;
  for (int k = 0; k < Dual2<N>::kHessian; ++k) r.h[k] = a.h[k] * s;
  return r;
}
template <int N>
inline Dual2<N> operator*(double s, const Dual2<N>& a) {
  return a * s;
}
template <int N>
inline Dual2<N> operator+(const Dual2<N>& a, double s) {
  Dual2<N> r = a;
  r.v += s;
  return r;
}
template <int N>
inline Dual2<N> operator+(double s, const Dual2<N>& a) {
  return a + s;
}
template <int N>
inline Dual2<N> operator-(const Dual2<N>& a, double s) {
  Dual2<N> r = a;
  r.v -= s;
  return r;
}
template <int N>
inline Dual2<N> operator-(double s, const Dual2<N>& a) {
  Dual2<N> r = -a;
  r.v += s;
  return r;
}

namespace detail {
// f(a) for a smooth scalar f with f(a.v) = f0, f'(a.v) = f1, f''(a.v) = f2.
template <int N>
inline Dual2<N> chain(const Dual2<N>& a, double f0, double f1, double f2) {
  Dual2<N> r{NoInit{}};
  r.v = f0;
  for (int k = 0; k < N; ++k) r.g[k] = f1 * a.g[k];
  int idx = 0;
  for (int i = 0; i < N; ++i) {
    const double gi = f2 * a.g[i];
    for (int j = i; j < N; ++j, ++idx) r.h[idx] = f1 * a.h[idx] + gi * a.g[j];
  }
  return r;
}
}  // namespace detail

template <int N>
inline Dual2<N> sin(const Dual2<N>& a) {
  const double s = std::sin(a.v), c = std::cos(a.v);
  return detail::chain(a, s, c, -s);
}
template <int N>
inline Dual2<N> cos(const Dual2<N>& a) {
  const double s = std::sin(a.v), c = std::cos(a.v);
  return detail::chain(a, c, -s, -c);
}

// The value part, for any of the scalars.
inline double value(double x) { return x; }
template <int N>
inline double value(const Dual<N>& x) {
  return x.v;
}
template <int N>
inline double value(const Dual2<N>& x) {
  return x.v;
}

}  // namespace payload::ad

namespace Eigen {
// Lets Eigen fixed-size vectors and matrices hold the AD scalars (storage and same-type
// coefficient-wise arithmetic; the algorithms do mixed double/AD products by hand).
template <int N>
struct NumTraits<payload::ad::Dual<N>> : GenericNumTraits<payload::ad::Dual<N>> {
  using Real = payload::ad::Dual<N>;
  using NonInteger = payload::ad::Dual<N>;
  using Nested = payload::ad::Dual<N>;
  using Literal = double;
  enum {
    IsComplex = 0,
    IsInteger = 0,
    IsSigned = 1,
    RequireInitialization = 1,
    ReadCost = 1,
    AddCost = N + 1,
    MulCost = 2 * N + 1
  };
};
template <int N>
struct NumTraits<payload::ad::Dual2<N>> : GenericNumTraits<payload::ad::Dual2<N>> {
  using Real = payload::ad::Dual2<N>;
  using NonInteger = payload::ad::Dual2<N>;
  using Nested = payload::ad::Dual2<N>;
  using Literal = double;
  enum {
    IsComplex = 0,
    IsInteger = 0,
    IsSigned = 1,
    RequireInitialization = 1,
    ReadCost = 1,
    AddCost = N * (N + 3) / 2 + 1,
    MulCost = 2 * N * (N + 1) + 1
  };
};
}  // namespace Eigen
