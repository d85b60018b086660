#pragma once

// Template body of Rnea.hpp; included by the .cpp files that instantiate it.

#include "core/dynamics/Rnea.hpp"
#include "core/dynamics/Planar.hxx"
#include "core/dynamics/SpatialOps.hpp"

#include <stdexcept>

namespace payload {

template <class Scalar>
void rnea(const DynamicsModel& model, DynamicsData<Scalar>& data, const VectorX<Scalar>& q,
          const VectorX<Scalar>& qd, const VectorX<Scalar>& qdd, double mp, const Eigen::Vector3d& gravity) {
  using namespace spatial;
  using V3 = Vector3<Scalar>;
  const int n = data.dof();
  if (q.size() != n || qd.size() != n || qdd.size() != n)
    throw std::invalid_argument("rnea: q, qd and qdd must have one entry per joint");
  if (model.planar) {
    planar::rnea(model, data, q, qd, qdd, mp, gravity);
    return;
  }

  // Forward pass: motion of each body origin, body frame. Gravity enters as an upward
  // acceleration of the root (m/s²).
  V3 wPrev = V3::Zero(), alPrev = V3::Zero();
  V3 aPrev(Scalar(-gravity.x()), Scalar(-gravity.y()), Scalar(-gravity.z()));
  jointTransforms(model.chain, data, q);
  for (int i = 0; i < n; ++i) {
    const auto k = static_cast<std::size_t>(i);
    const JointConstants& jc = model.chain.joints[k];
    const Matrix3<Scalar>& R = data.Rrel[k];
    const V3& p = data.prel[k];
    // Acceleration of this body's origin as a point of the parent, parent frame.
    // (p is constant for a revolute joint: keep it in double, it halves those products' cost.)
    const V3 aO = jc.prismatic ? V3(aPrev + cross(alPrev, p) + cross(wPrev, cross(wPrev, p)))
                               : V3(aPrev + crossVC(alPrev, jc.p0) + cross(wPrev, crossVC(wPrev, jc.p0)));
    V3 w = mulT(R, wPrev);
    V3 al = mulT(R, alPrev);
    V3 a = mulT(R, aO);
    const V3 sqd = scaleCV(jc.axis, qd(i));  // joint velocity, body frame
    if (jc.prismatic) {
      a += scale(cross(w, sqd), 2.0) + scaleCV(jc.axis, qdd(i));
    } else {
      al += cross(w, sqd) + scaleCV(jc.axis, qdd(i));
      w += sqd;
    }
    data.omega[k] = w;
    data.alpha[k] = al;
    data.accel[k] = a;
    // Newton–Euler about the body origin: F = m a + α × h + ω × (ω × h),
    // N = Io α + ω × (Io ω) + h × a.
    const BodyConstants b = data.body(model.chain, i, mp);
    data.force[k] = scale(a, b.m) + crossVC(al, b.h) + cross(w, crossVC(w, b.h));
    data.moment[k] = mulCV(b.Io, al) + cross(w, mulCV(b.Io, w)) + crossCV(b.h, a);
    wPrev = w;
    alPrev = al;
    aPrev = a;
  }

  // Backward pass: what each joint transmits to its body, projected on the joint axis.
  for (int i = n - 1; i >= 0; --i) {
    const auto k = static_cast<std::size_t>(i);
    const JointConstants& jc = model.chain.joints[k];
    data.tau(i) = jc.prismatic ? dot(jc.axis, data.force[k]) : dot(jc.axis, data.moment[k]);
    if (jc.armature != 0.0) data.tau(i) += jc.armature * qdd(i);  // rotor inertia
    if (i > 0) {
      const V3 f = mul(data.Rrel[k], data.force[k]);
      data.force[k - 1] += f;
      data.moment[k - 1] +=
          mul(data.Rrel[k], data.moment[k]) + (jc.prismatic ? cross(data.prel[k], f) : crossCV(jc.p0, f));
    }
  }
}

}  // namespace payload
