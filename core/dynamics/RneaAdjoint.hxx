#pragma once

// Template body of RneaAdjoint.hpp's reverse sweep, on the scalar of the RNEA pass it
// reverses: double (RneaAdjoint.cpp), or ad::Dual<N> for forward over reverse
// (DerivativeEngine.cpp: the Hessian of the costate term). Internal to core/dynamics.
//
// Notation: x̄ = ∂ψ/∂x. For a triple product, c̄·(a × b) = a·(b × c̄) = b·(c̄ × a) gives
// ā += b × c̄ and b̄ += c̄ × a; for y = Rᵀx, x̄ += R ȳ and R̄ += x ȳᵀ; for y = R x, x̄ += Rᵀȳ
// and R̄ += ȳ xᵀ.

#include "core/dynamics/RneaAdjoint.hpp"
#include "core/dynamics/Planar.hxx"
#include "core/dynamics/SpatialOps.hpp"

#include <utility>

namespace payload::adjoint {

using spatial::cross;
using spatial::crossCV;
using spatial::crossVC;
using spatial::mul;
using spatial::mulCV;
using spatial::mulT;
using spatial::mulTCV;
using spatial::scale;
using spatial::scaleCV;

// a bᵀ (3×3).
template <class S>
inline Matrix3<S> outer(const Vector3<S>& a, const Vector3<S>& b) {
  Matrix3<S> m;
  for (int c = 0; c < 3; ++c)
    for (int r = 0; r < 3; ++r) m(r, c) = a(r) * b(c);
  return m;
}

// Σ_rc A_rc B_rc.
template <class S>
inline S frobenius(const Matrix3<S>& A, const Matrix3<S>& B) {
  S sum = A(0, 0) * B(0, 0);
  for (int c = 0; c < 3; ++c)
    for (int r = 0; r < 3; ++r)
      if (r != 0 || c != 0) sum += A(r, c) * B(r, c);
  return sum;
}

// The per-body quantities every sweep needs, after rnea at (q, q̇, q̈) filled `data` (whose
// joint transforms, sin q and cos q included, are at q; for a planar chain only the payload,
// Planar.hxx).
template <class S>
void prepare(const DynamicsModel& model, const DynamicsData<S>& data, RneaAdjointScratch<S>& adj, const VectorX<S>& qd, double mp,
             const Eigen::Vector3d& gravity) {
  using V3 = Vector3<S>;
  if (model.planar) {
    planar::prepare(model, data, adj, mp);
    return;
  }
  const int n = data.dof();
  for (int i = 0; i < n; ++i) {
    const auto k = static_cast<std::size_t>(i);
    const JointConstants& jc = model.chain.joints[k];
    const BodyConstants& b = adj.body[k] = data.body(model.chain, i, mp);
    const V3& w = data.omega[k];
    adj.wCrossH[k] = crossVC(w, b.h);
    adj.IoW[k] = mulCV(b.Io, w);
    const V3 wPrev = i > 0 ? data.omega[k - 1] : V3::Zero();
    const V3 alPrev = i > 0 ? data.alpha[k - 1] : V3::Zero();
    const V3 aPrev = i > 0 ? data.accel[k - 1] : V3(S(-gravity.x()), S(-gravity.y()), S(-gravity.z()));
    adj.wR[k] = mulT(data.Rrel[k], wPrev);
    adj.sqd[k] = scaleCV(jc.axis, qd(i));
    const V3 p = jc.prismatic ? data.prel[k] : V3(jc.p0.cast<S>());
    adj.wPrevCrossP[k] = cross(wPrev, p);
    adj.aO[k] = aPrev + cross(alPrev, p) + cross(wPrev, adj.wPrevCrossP[k]);
    if (jc.prismatic) {
      adj.dRdq[k].setZero();  // R constant
    } else {
      const S& c = data.cosq[k];  // of rnea's joint transforms at this q
      const S& s = data.sinq[k];
      for (int col = 0; col < 3; ++col)
        for (int r = 0; r < 3; ++r) adj.dRdq[k](r, col) = c * jc.A1(r, col) + s * jc.A2(r, col);
    }
  }
}

// The reverse sweep for one μ (constant), after rnea and prepare at (q, q̇, q̈); writes
// grad (2n): grad(i) = ∂ψ/∂q_i, grad(n + i) = ∂ψ/∂q̇_i.
template <class S, class Mu, class Grad>
void sweep(const DynamicsModel& model, const DynamicsData<S>& data, RneaAdjointScratch<S>& adj, const Mu& mu, Grad&& grad) {
  using V3 = Vector3<S>;
  if (model.planar) {
    planar::sweep(model, data, adj, mu, std::forward<Grad>(grad));
    return;
  }
  const int n = data.dof();
  const auto& joints = model.chain.joints;

  // 1. The backward pass reversed (root to tip): τ_i = axis·N_i (revolute) or axis·F_i
  //    (prismatic), then F_{i−1} += R_i F_i and N_{i−1} += R_i N_i + p_i × (R_i F_i), with
  //    F_i, N_i the accumulated (transmitted) values.
  for (int i = 0; i < n; ++i) {
    const auto k = static_cast<std::size_t>(i);
    const JointConstants& jc = joints[k];
    V3 Fbar = V3::Zero(), Nbar = V3::Zero();
    (jc.prismatic ? Fbar : Nbar) = scaleCV(jc.axis, S(mu(i)));
    adj.rotationBar[k].setZero();
    adj.positionBar[k].setZero();
    if (i > 0) {
      const Matrix3<S>& R = data.Rrel[k];
      const V3 p = jc.prismatic ? data.prel[k] : V3(jc.p0.cast<S>());
      const V3& FbarParent = adj.forceBar[k - 1];
      const V3& NbarParent = adj.momentBar[k - 1];
      const V3 f = mul(R, data.force[k]);                 // N, parent frame
      const V3 fbar = FbarParent + cross(NbarParent, p);  // F_{i−1} += f; N_{i−1} += p × f
      Fbar += mulT(R, fbar);
      Nbar += mulT(R, NbarParent);
      adj.rotationBar[k] += outer(fbar, data.force[k]) + outer(NbarParent, data.moment[k]);
      adj.positionBar[k] += cross(f, NbarParent);
    }
    adj.forceBar[k] = Fbar;
    adj.momentBar[k] = Nbar;
  }

  // 2. The forward pass reversed (tip to root). wbar, albar, abar arrive from body i + 1,
  //    where body i's ω, α, a were wPrev, alPrev, aPrev.
  V3 wbarNext = V3::Zero(), albarNext = V3::Zero(), abarNext = V3::Zero();
  for (int i = n - 1; i >= 0; --i) {
    const auto k = static_cast<std::size_t>(i);
    const JointConstants& jc = joints[k];
    const BodyConstants& b = adj.body[k];
    const V3& w = data.omega[k];
    const V3& Fbar = adj.forceBar[k];
    const V3& Nbar = adj.momentBar[k];
    V3 wbar = wbarNext, albar = albarNext, abar = abarNext;
    // F = m a + α × h + ω × (ω × h)
    abar += scale(Fbar, b.m);
    albar += crossCV(b.h, Fbar);
    const V3& u = adj.wCrossH[k];
    const V3 ubar = cross(Fbar, w);
    wbar += cross(u, Fbar) + crossCV(b.h, ubar);
    // N = Io α + ω × (Io ω) + h × a
    albar += mulTCV(b.Io, Nbar);
    const V3& v = adj.IoW[k];
    wbar += cross(v, Nbar) + mulTCV(b.Io, V3(cross(Nbar, w)));
    abar += crossVC(Nbar, b.h);

    // Joint terms, with wR = Rᵀ wPrev, sqd = axis·q̇_i.
    const Matrix3<S>& R = data.Rrel[k];
    const V3 wPrev = i > 0 ? data.omega[k - 1] : V3::Zero();
    const V3 alPrev = i > 0 ? data.alpha[k - 1] : V3::Zero();
    const V3& wR = adj.wR[k];
    const V3& sqd = adj.sqd[k];
    V3 wRbar, alRbar, aRbar;
    if (jc.prismatic) {
      // a = Rᵀ aO + 2 wR × sqd + axis q̈_i, ω = wR, α = Rᵀ alPrev
      aRbar = abar;
      alRbar = albar;
      wRbar = wbar + scale(cross(sqd, abar), 2.0);
      grad(n + i) = 2.0 * spatial::dot(jc.axis, V3(cross(abar, wR)));
    } else {
      // ω = wR + sqd, α = Rᵀ alPrev + wR × sqd + axis q̈_i, a = Rᵀ aO
      wRbar = wbar + cross(sqd, albar);
      alRbar = albar;
      aRbar = abar;
      grad(n + i) = spatial::dot(jc.axis, V3(wbar + cross(albar, wR)));
    }
    // aO = aPrev + alPrev × p + wPrev × (wPrev × p), the origin's acceleration (parent frame)
    const V3 p = jc.prismatic ? data.prel[k] : V3(jc.p0.cast<S>());
    const V3& z = adj.wPrevCrossP[k];
    const V3& aO = adj.aO[k];
    Matrix3<S>& Rbar = adj.rotationBar[k];
    Rbar += outer(wPrev, wRbar) + outer(alPrev, alRbar) + outer(aO, aRbar);
    V3 wPrevBar = mul(R, wRbar);
    V3 alPrevBar = mul(R, alRbar);
    const V3 aObar = mul(R, aRbar);
    alPrevBar += cross(p, aObar);
    V3 pbar = adj.positionBar[k] + cross(aObar, alPrev);
    wPrevBar += cross(z, aObar);
    const V3 zbar = cross(aObar, wPrev);
    wPrevBar += cross(p, zbar);
    pbar += cross(zbar, wPrev);

    // q_i: R(q) = A0 + sin q·A1 + (1 − cos q)·A2 (revolute); p(q) = p0 + q·pAxis (prismatic).
    grad(i) = jc.prismatic ? spatial::dot(jc.pAxis, pbar) : frobenius(Rbar, adj.dRdq[k]);
    wbarNext = wPrevBar;
    albarNext = alPrevBar;
    abarNext = aObar;  // aPrev enters aO with unit weight
  }
}

}  // namespace payload::adjoint
