#pragma once

// Template body of Crba.hpp; included by the .cpp files that instantiate it.

#include "core/dynamics/Crba.hpp"
#include "core/dynamics/Planar.hxx"
#include "core/dynamics/SpatialOps.hpp"

#include <stdexcept>

namespace payload {

template <class Scalar>
void crba(const DynamicsModel& model, DynamicsData<Scalar>& data, const VectorX<Scalar>& q, double mp) {
  using namespace spatial;
  using V3 = Vector3<Scalar>;
  const int n = data.dof();
  if (q.size() != n) throw std::invalid_argument("crba: q must have one entry per joint");
  if (model.planar) {
    planar::crba(model, data, q, mp);
    return;
  }
  jointTransforms(model.chain, data, q);
  for (int i = 0; i < n; ++i) {
    const auto k = static_cast<std::size_t>(i);
    const BodyConstants b = data.body(model.chain, i, mp);
    data.compositeMass[k] = Scalar(b.m);
    data.compositeH[k] = b.h.cast<Scalar>();
    data.compositeJ[k] = b.Io.cast<Scalar>();
  }
  for (int i = n - 1; i >= 0; --i) {
    const auto k = static_cast<std::size_t>(i);
    const JointConstants& ji = model.chain.joints[k];
    const Scalar& M = data.compositeMass[k];
    const V3& H = data.compositeH[k];
    const Matrix3<Scalar>& J = data.compositeJ[k];
    // Momentum (angular K about origin i, linear L) of composite i moving with joint i's unit
    // motion: revolute ω = s: L = s × H, K = J s; prismatic v = s: L = M s, K = H × s.
    V3 K, L;
    if (ji.prismatic) {
      L = scaleCV(ji.axis, M);
      K = crossVC(H, ji.axis);
    } else {
      L = crossCV(ji.axis, H);
      K = mulVC(J, ji.axis);
    }
    data.D(i, i) = ji.prismatic ? dot(ji.axis, L) : dot(ji.axis, K);
    if (ji.armature != 0.0) data.D(i, i) += ji.armature;  // rotor inertia
    for (int j = i - 1; j >= 0; --j) {
      const auto c = static_cast<std::size_t>(j + 1);
      L = mul(data.Rrel[c], L);
      K = mul(data.Rrel[c], K) + cross(data.prel[c], L);
      const JointConstants& jj = model.chain.joints[static_cast<std::size_t>(j)];
      data.D(j, i) = jj.prismatic ? dot(jj.axis, L) : dot(jj.axis, K);
      data.D(i, j) = data.D(j, i);
    }
    if (i > 0) {
      // Composite i into the parent frame: H' = R H + M p,
      // J' = R J Rᵀ + M (|p|² I − p pᵀ) + 2 (p·h) I − p hᵀ − h pᵀ with h = R H.
      const Matrix3<Scalar>& R = data.Rrel[k];
      const V3& p = data.prel[k];
      const V3 h = mul(R, H);
      Matrix3<Scalar> RJRt = mul(mul(R, J), Matrix3<Scalar>(R.transpose()));
      const Scalar pp = p.x() * p.x() + p.y() * p.y() + p.z() * p.z();
      const Scalar ph = p.x() * h.x() + p.y() * h.y() + p.z() * h.z();
      for (int r = 0; r < 3; ++r)
        for (int cc = 0; cc < 3; ++cc) {
          Scalar e = RJRt(r, cc) - M * p(r) * p(cc) - p(r) * h(cc) - h(r) * p(cc);
          if (r == cc) e += M * pp + 2.0 * ph;
          data.compositeJ[k - 1](r, cc) += e;
        }
      data.compositeMass[k - 1] += M;
      data.compositeH[k - 1] += h + scaleVV(p, M);
    }
  }
}

}  // namespace payload
