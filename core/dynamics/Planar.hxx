#pragma once

// The planar kernel (PlanarChain.hpp): RNEA, CRBA and RNEA's reverse sweep for a chain of
// revolute joints about parallel axes, on any scalar (double, ad::Dual<N>, ad::Dual2<N>).
// Rnea.hxx, Crba.hxx and RneaAdjoint.hxx call these when DynamicsModel::planar is set.
// Vectors are in the body's plane basis; angular quantities and moments are the components
// along the common normal n. perp(v) = n × v = (−v_y, v_x); Rot(θ) = [c −s; s c] is the
// rotation parent ← body with θ = σ q. Internal to core/dynamics.

#include "core/dynamics/DynamicsData.hpp"
#include "core/dynamics/RneaAdjoint.hpp"

#include <cmath>
#include <type_traits>
#include <utility>

namespace payload::planar {

template <class S>
using V2 = Vector2<S>;

// cos and sin of σ_i q_i into data.plane; for double skipped when they are already q's (as
// spatial::jointTransforms).
template <class S>
inline void jointAngles(const DynamicsModel& model, DynamicsData<S>& data, const VectorX<S>& q) {
  using std::cos;
  using std::sin;
  PlanarState<S>& st = data.plane;
  if constexpr (std::is_same_v<S, double>) {
    if (st.at.size() == q.size() && st.at == q) return;
  }
  for (int i = 0; i < data.dof(); ++i) {
    const auto k = static_cast<std::size_t>(i);
    const S theta = q(i) * model.planar->joints[k].sigma;
    st.c[k] = cos(theta);
    st.s[k] = sin(theta);
  }
  if constexpr (std::is_same_v<S, double>) st.at = q;
}

// τ = RNEA(q, q̇, q̈) for the planar chain; the same recursion as Rnea.hxx in the plane.
// N > 0: the number of joints fixed at compile time (the loops unroll); N = 0: any.
template <int N, class S>
void rneaSized(const DynamicsModel& model, DynamicsData<S>& data, const VectorX<S>& q, const VectorX<S>& qd, const VectorX<S>& qdd, double mp,
               const Eigen::Vector3d& gravity) {
  const PlanarChain& pc = *model.planar;
  PlanarState<S>& st = data.plane;
  const int n = N > 0 ? N : data.dof();
  jointAngles(model, data, q);
  const Eigen::Vector2d g = pc.toPlane(gravity);  // m/s²
  // Forward pass. Gravity enters as an upward acceleration of the root.
  S wPrev(0.0), alPrev(0.0);                     // rad/s, rad/s²
  V2<S> aPrev(S(-g.x()), S(-g.y()));             // m/s²
  for (int i = 0; i < n; ++i) {
    const auto k = static_cast<std::size_t>(i);
    const PlanarJoint& j = pc.joints[k];
    const S& c = st.c[k];
    const S& s = st.s[k];
    // Origin's acceleration as a point of the parent: aO = a' + α' perp(p) − ω'² p (parent basis).
    const S w2 = wPrev * wPrev;
    const S aOx = aPrev.x() - alPrev * j.p.y() - w2 * j.p.x();
    const S aOy = aPrev.y() + alPrev * j.p.x() - w2 * j.p.y();
    const V2<S> a(c * aOx + s * aOy, c * aOy - s * aOx);  // Rotᵀ aO
    const S w = wPrev + qd(i) * j.sigma;
    const S al = alPrev + qdd(i) * j.sigma;
    st.omega[k] = w;
    st.accel[k] = a;
    // Newton–Euler about the origin: F = m a + α perp(h) − ω² h, N = Izz α + h × a.
    const PlanarBody b = pc.body(i, mp);
    const S ww = w * w;
    st.force[k] = V2<S>(a.x() * b.m - al * b.h.y() - ww * b.h.x(), a.y() * b.m + al * b.h.x() - ww * b.h.y());
    st.moment[k] = al * b.Izz + a.y() * b.h.x() - a.x() * b.h.y();
    wPrev = w;
    alPrev = al;
    aPrev = a;
  }
  // Backward pass: τ_i = σ_i N_i; F_{i−1} += Rot F_i, N_{i−1} += N_i + p_i × (Rot F_i).
  for (int i = n - 1; i >= 0; --i) {
    const auto k = static_cast<std::size_t>(i);
    const PlanarJoint& j = pc.joints[k];
    data.tau(i) = st.moment[k] * j.sigma;
    if (j.armature != 0.0) data.tau(i) = data.tau(i) + qdd(i) * j.armature;  // rotor inertia
    if (i > 0) {
      const S& c = st.c[k];
      const S& s = st.s[k];
      const V2<S>& F = st.force[k];
      const V2<S> f(c * F.x() - s * F.y(), s * F.x() + c * F.y());  // N, parent basis
      st.forceInParent[k] = f;
      st.force[k - 1] = V2<S>(st.force[k - 1].x() + f.x(), st.force[k - 1].y() + f.y());
      st.moment[k - 1] = st.moment[k - 1] + st.moment[k] + (j.p.x() * f.y() - j.p.y() * f.x());
    }
  }
}

// D(q) by composite bodies (Crba.hxx in the plane): composite i has mass M, first moment H
// and moment of inertia J about origin i.
template <int N, class S>
void crbaSized(const DynamicsModel& model, DynamicsData<S>& data, const VectorX<S>& q, double mp) {
  const PlanarChain& pc = *model.planar;
  PlanarState<S>& st = data.plane;
  const int n = N > 0 ? N : data.dof();
  jointAngles(model, data, q);
  for (int i = 0; i < n; ++i) {
    const auto k = static_cast<std::size_t>(i);
    const PlanarBody b = pc.body(i, mp);
    st.compositeMass[k] = S(b.m);
    st.compositeH[k] = V2<S>(S(b.h.x()), S(b.h.y()));
    st.compositeJ[k] = S(b.Izz);
  }
  for (int i = n - 1; i >= 0; --i) {
    const auto k = static_cast<std::size_t>(i);
    const PlanarJoint& ji = pc.joints[k];
    const S& M = st.compositeMass[k];
    const V2<S>& H = st.compositeH[k];
    const S& J = st.compositeJ[k];
    // Momentum of composite i under joint i's unit rate ω = σ_i: L = σ perp(H), K = σ J.
    S Lx = H.y() * (-ji.sigma);
    S Ly = H.x() * ji.sigma;
    S K = J * ji.sigma;
    data.D(i, i) = K * ji.sigma;
    if (ji.armature != 0.0) data.D(i, i) = data.D(i, i) + ji.armature;  // rotor inertia
    for (int j = i - 1; j >= 0; --j) {
      const auto c = static_cast<std::size_t>(j + 1);
      const PlanarJoint& jc = pc.joints[c];
      const S lx = st.c[c] * Lx - st.s[c] * Ly;
      const S ly = st.s[c] * Lx + st.c[c] * Ly;
      Lx = lx;
      Ly = ly;
      K = K + (jc.p.x() * Ly - jc.p.y() * Lx);  // about origin j: K + p × L
      data.D(j, i) = K * pc.joints[static_cast<std::size_t>(j)].sigma;
      data.D(i, j) = data.D(j, i);
    }
    if (i > 0) {
      // Into the parent: h = Rot H, J' = J + M|p|² + 2 p·h, H' = h + M p.
      const Eigen::Vector2d& p = ji.p;
      const S hx = st.c[k] * H.x() - st.s[k] * H.y();
      const S hy = st.s[k] * H.x() + st.c[k] * H.y();
      st.compositeJ[k - 1] = st.compositeJ[k - 1] + J + M * p.squaredNorm() + 2.0 * (hx * p.x() + hy * p.y());
      st.compositeMass[k - 1] = st.compositeMass[k - 1] + M;
      st.compositeH[k - 1] = V2<S>(st.compositeH[k - 1].x() + hx + M * p.x(), st.compositeH[k - 1].y() + hy + M * p.y());
    }
  }
}

// The payload the sweeps after one rnea pass use (they form the bodies as they go: a few flops).
template <class S>
void prepare(const DynamicsModel& /*model*/, const DynamicsData<S>& /*data*/, RneaAdjointScratch<S>& adj, double mp) {
  adj.planarMp = mp;
}

// The reverse sweep of rnea for one μ (RneaAdjoint.hxx's sweep in the plane): grad(i) =
// ∂ψ/∂q_i, grad(n + i) = ∂ψ/∂q̇_i of ψ = μᵀτ at fixed q̈, after rnea and prepare.
// x̄ = ∂ψ/∂x; θ̄_i collects joint i's angle: ∂(Rot v)/∂θ = perp(Rot v), ∂(Rotᵀ v)/∂θ = −perp(Rotᵀ v).
template <int N, class S, class Mu, class Grad>
void sweepSized(const DynamicsModel& model, const DynamicsData<S>& data, RneaAdjointScratch<S>& adj, const Mu& mu, Grad&& grad) {
  const PlanarChain& pc = *model.planar;
  const PlanarState<S>& st = data.plane;
  const int n = N > 0 ? N : data.dof();
  // 1. The backward pass reversed (root to tip): τ_i = σ N_i; f_i = Rot F_i enters F_{i−1}
  //    and, through p_i × f_i, N_{i−1}; N_i enters N_{i−1}.
  for (int i = 0; i < n; ++i) {
    const auto k = static_cast<std::size_t>(i);
    const PlanarJoint& j = pc.joints[k];
    S Nbar(mu(i) * j.sigma);
    V2<S> Fbar(S(0.0), S(0.0));
    S thetaBar(0.0);
    if (i > 0) {
      const S& NbarParent = adj.planarMomentBar[k - 1];
      const V2<S>& FbarParent = adj.planarForceBar[k - 1];
      Nbar = Nbar + NbarParent;
      const S fbx = FbarParent.x() - NbarParent * j.p.y();  // F̄' + N̄' perp(p)
      const S fby = FbarParent.y() + NbarParent * j.p.x();
      const S& c = st.c[k];
      const S& s = st.s[k];
      Fbar = V2<S>(c * fbx + s * fby, c * fby - s * fbx);  // Rotᵀ f̄
      const V2<S>& f = st.forceInParent[k];
      thetaBar = fby * f.x() - fbx * f.y();  // f̄ · perp(f)
    }
    adj.planarMomentBar[k] = Nbar;
    adj.planarForceBar[k] = Fbar;
    adj.planarAngleBar[k] = thetaBar;
  }
  // 2. The forward pass reversed (tip to root); ω̄ and ā arrive from body i + 1. (α_i is the
  //    sum of σ_k q̈_k, independent of X: its adjoint is not needed.)
  S wbarNext(0.0);
  V2<S> abarNext(S(0.0), S(0.0));
  for (int i = n - 1; i >= 0; --i) {
    const auto k = static_cast<std::size_t>(i);
    const PlanarJoint& j = pc.joints[k];
    const PlanarBody b = pc.body(i, adj.planarMp);
    const V2<S>& Fbar = adj.planarForceBar[k];
    const S& Nbar = adj.planarMomentBar[k];
    const S& w = st.omega[k];
    const V2<S>& a = st.accel[k];
    // F = m a + α perp(h) − ω² h, N = Izz α + h × a.
    const V2<S> abar(abarNext.x() + Fbar.x() * b.m - Nbar * b.h.y(), abarNext.y() + Fbar.y() * b.m + Nbar * b.h.x());
    const S wbar = wbarNext - 2.0 * (w * (Fbar.x() * b.h.x() + Fbar.y() * b.h.y()));
    // ω = ω' + σ q̇, a = Rotᵀ aO.
    grad(n + i) = wbar * j.sigma;
    const S& c = st.c[k];
    const S& s = st.s[k];
    const S thetaBar = adj.planarAngleBar[k] - (abar.y() * a.x() - abar.x() * a.y());  // − ā · perp(a)
    grad(i) = thetaBar * j.sigma;
    // aO = a' + α' perp(p) − ω'² p, with āO = Rot ā.
    const V2<S> aObar(c * abar.x() - s * abar.y(), s * abar.x() + c * abar.y());
    const S wPrev = i > 0 ? st.omega[k - 1] : S(0.0);
    abarNext = aObar;
    wbarNext = wbar - 2.0 * (wPrev * (aObar.x() * j.p.x() + aObar.y() * j.p.y()));
  }
}

// The entry points: two and three joints (the usual planar arms) at compile-time sizes.
template <class S>
void rnea(const DynamicsModel& model, DynamicsData<S>& data, const VectorX<S>& q, const VectorX<S>& qd, const VectorX<S>& qdd, double mp,
          const Eigen::Vector3d& gravity) {
  switch (data.dof()) {
    case 2: return rneaSized<2>(model, data, q, qd, qdd, mp, gravity);
    case 3: return rneaSized<3>(model, data, q, qd, qdd, mp, gravity);
    default: return rneaSized<0>(model, data, q, qd, qdd, mp, gravity);
  }
}

template <class S>
void crba(const DynamicsModel& model, DynamicsData<S>& data, const VectorX<S>& q, double mp) {
  switch (data.dof()) {
    case 2: return crbaSized<2>(model, data, q, mp);
    case 3: return crbaSized<3>(model, data, q, mp);
    default: return crbaSized<0>(model, data, q, mp);
  }
}

template <class S, class Mu, class Grad>
void sweep(const DynamicsModel& model, const DynamicsData<S>& data, RneaAdjointScratch<S>& adj, const Mu& mu, Grad&& grad) {
  switch (data.dof()) {
    case 2: return sweepSized<2>(model, data, adj, mu, std::forward<Grad>(grad));
    case 3: return sweepSized<3>(model, data, adj, mu, std::forward<Grad>(grad));
    default: return sweepSized<0>(model, data, adj, mu, std::forward<Grad>(grad));
  }
}

}  // namespace payload::planar
