#pragma once

// Small 3-vector helpers written coefficient by coefficient, so one template serves double
// and the AD scalars and constant (double) model data multiplies without promotion.
// Internal to core/dynamics.

#include "core/dynamics/DynamicsData.hpp"

#include <type_traits>

namespace payload::spatial {

template <class S>
inline Vector3<S> cross(const Vector3<S>& a, const Vector3<S>& b) {
  return Vector3<S>(a.y() * b.z() - a.z() * b.y(), a.z() * b.x() - a.x() * b.z(),
                    a.x() * b.y() - a.y() * b.x());
}
// Mixed products take the constant (double) operand by name: C = constant, V = variable.
template <class S>
inline Vector3<S> crossCV(const Eigen::Vector3d& a, const Vector3<S>& b) {
  return Vector3<S>(a.y() * b.z() - a.z() * b.y(), a.z() * b.x() - a.x() * b.z(),
                    a.x() * b.y() - a.y() * b.x());
}
template <class S>
inline Vector3<S> crossVC(const Vector3<S>& a, const Eigen::Vector3d& b) {
  return Vector3<S>(a.y() * b.z() - a.z() * b.y(), a.z() * b.x() - a.x() * b.z(),
                    a.x() * b.y() - a.y() * b.x());
}
template <class S>
inline S dot(const Eigen::Vector3d& a, const Vector3<S>& b) {
  return a.x() * b.x() + a.y() * b.y() + a.z() * b.z();
}
template <class S>
inline Vector3<S> scaleCV(const Eigen::Vector3d& a, const S& s) {
  return Vector3<S>(s * a.x(), s * a.y(), s * a.z());
}
template <class S>
inline Vector3<S> scale(const Vector3<S>& a, double s) {
  return Vector3<S>(a.x() * s, a.y() * s, a.z() * s);
}
template <class S>
inline Vector3<S> scaleVV(const Vector3<S>& a, const S& s) {
  return Vector3<S>(a.x() * s, a.y() * s, a.z() * s);
}
// R v and Rᵀ v.
template <class S>
inline Vector3<S> mul(const Matrix3<S>& R, const Vector3<S>& v) {
  return Vector3<S>(R(0, 0) * v.x() + R(0, 1) * v.y() + R(0, 2) * v.z(),
                    R(1, 0) * v.x() + R(1, 1) * v.y() + R(1, 2) * v.z(),
                    R(2, 0) * v.x() + R(2, 1) * v.y() + R(2, 2) * v.z());
}
template <class S>
inline Vector3<S> mulT(const Matrix3<S>& R, const Vector3<S>& v) {
  return Vector3<S>(R(0, 0) * v.x() + R(1, 0) * v.y() + R(2, 0) * v.z(),
                    R(0, 1) * v.x() + R(1, 1) * v.y() + R(2, 1) * v.z(),
                    R(0, 2) * v.x() + R(1, 2) * v.y() + R(2, 2) * v.z());
}
template <class S>
inline Vector3<S> mulCV(const Eigen::Matrix3d& M, const Vector3<S>& v) {
  return Vector3<S>(M(0, 0) * v.x() + M(0, 1) * v.y() + M(0, 2) * v.z(),
                    M(1, 0) * v.x() + M(1, 1) * v.y() + M(1, 2) * v.z(),
                    M(2, 0) * v.x() + M(2, 1) * v.y() + M(2, 2) * v.z());
}
// Mᵀ v for a constant M.
template <class S>
inline Vector3<S> mulTCV(const Eigen::Matrix3d& M, const Vector3<S>& v) {
  return Vector3<S>(M(0, 0) * v.x() + M(1, 0) * v.y() + M(2, 0) * v.z(),
                    M(0, 1) * v.x() + M(1, 1) * v.y() + M(2, 1) * v.z(),
                    M(0, 2) * v.x() + M(1, 2) * v.y() + M(2, 2) * v.z());
}
template <class S>
inline Vector3<S> mulVC(const Matrix3<S>& R, const Eigen::Vector3d& v) {
  return Vector3<S>(R(0, 0) * v.x() + R(0, 1) * v.y() + R(0, 2) * v.z(),
                    R(1, 0) * v.x() + R(1, 1) * v.y() + R(1, 2) * v.z(),
                    R(2, 0) * v.x() + R(2, 1) * v.y() + R(2, 2) * v.z());
}
// A · B for 3×3.
template <class S>
inline Matrix3<S> mul(const Matrix3<S>& A, const Matrix3<S>& B) {
  Matrix3<S> C;
  for (int r = 0; r < 3; ++r)
    for (int c = 0; c < 3; ++c) C(r, c) = A(r, 0) * B(0, c) + A(r, 1) * B(1, c) + A(r, 2) * B(2, c);
  return C;
}

// Transform of joint i at position q: rotation parent ← body and body origin in the parent
// frame (see JointConstants); for a revolute joint also sin q and cos q (the adjoint sweep's
// dR/dq uses them), for a prismatic one 0 and 1.
template <class S>
inline void jointTransform(const JointConstants& jc, const S& q, Matrix3<S>& R, Vector3<S>& p, S& sinq,
                           S& cosq) {
  using std::cos;
  using std::sin;
  if (jc.prismatic) {
    for (int r = 0; r < 3; ++r)
      for (int c = 0; c < 3; ++c) R(r, c) = S(jc.A0(r, c));
    for (int r = 0; r < 3; ++r) p(r) = q * jc.pAxis(r) + jc.p0(r);
    sinq = S(0.0);
    cosq = S(1.0);
  } else {
    sinq = sin(q);
    cosq = cos(q);
    const S v = 1.0 - cosq;
    for (int r = 0; r < 3; ++r)
      for (int c = 0; c < 3; ++c) R(r, c) = sinq * jc.A1(r, c) + v * jc.A2(r, c) + jc.A0(r, c);
    for (int r = 0; r < 3; ++r) p(r) = S(jc.p0(r));
  }
}

// Every joint's transform at q into data.Rrel, data.prel, data.sinq and data.cosq. For double, skipped when
// they already hold q's (q compared with ==, so the values are those a fresh evaluation gives, but for the
// sign of a zero: −0.0 == +0.0); an AD scalar's q carries derivatives, and is always evaluated afresh.
// The key covers q only: a DynamicsData serves one DynamicsModel, which never changes (DynamicsData.hpp).
template <class S>
inline void jointTransforms(const ChainConstants& chain, DynamicsData<S>& data, const VectorX<S>& q) {
  if constexpr (std::is_same_v<S, double>) {
    if (data.transformsAt.size() == q.size() && data.transformsAt == q) return;
  }
  for (int i = 0; i < data.dof(); ++i) {
    const auto k = static_cast<std::size_t>(i);
    jointTransform(chain.joints[k], q(i), data.Rrel[k], data.prel[k], data.sinq[k], data.cosq[k]);
  }
  if constexpr (std::is_same_v<S, double>) data.transformsAt = q;
}

}  // namespace payload::spatial
