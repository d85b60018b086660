#include "core/dynamics/RneaAdjoint.hpp"

#include "core/dynamics/Rnea.hpp"

#include <cmath>
#include <stdexcept>

namespace payload {

RneaAdjointData::RneaAdjointData(int n)
    : forceBar(static_cast<std::size_t>(n)),
      momentBar(static_cast<std::size_t>(n)),
      positionBar(static_cast<std::size_t>(n)),
      rotationBar(static_cast<std::size_t>(n)),
      unit(Eigen::VectorXd::Zero(n)),
      body(static_cast<std::size_t>(n)),
      wCrossH(static_cast<std::size_t>(n)),
      IoW(static_cast<std::size_t>(n)),
      wR(static_cast<std::size_t>(n)),
      sqd(static_cast<std::size_t>(n)),
      wPrevCrossP(static_cast<std::size_t>(n)),
      aO(static_cast<std::size_t>(n)),
      dRdq(static_cast<std::size_t>(n)) {}

// Notation: x̄ = ∂ψ/∂x. For a triple product, c̄·(a × b) = a·(b × c̄) = b·(c̄ × a) gives
// ā += b × c̄ and b̄ += c̄ × a; for y = Rᵀx, x̄ += R ȳ and R̄ += x ȳᵀ; for y = R x, x̄ += Rᵀȳ
// and R̄ += ȳ xᵀ.
namespace {

// The per-body quantities every sweep needs, after rnea at (q, q̇, q̈) filled `data`.
void prepare(const DynamicsData<double>& data, RneaAdjointData& adj, const Eigen::VectorXd& q,
             const Eigen::VectorXd& qd, double mp, const Eigen::Vector3d& gravity) {
  using Eigen::Vector3d;
  const int n = data.dof();
  for (int i = 0; i < n; ++i) {
    const auto k = static_cast<std::size_t>(i);
    const JointConstants& jc = data.chain.joints[k];
    const BodyConstants& b = adj.body[k] = data.chain.body(i, mp);
    const Vector3d& w = data.omega[k];
    adj.wCrossH[k] = w.cross(b.h);
    adj.IoW[k] = b.Io * w;
    const Vector3d wPrev = i > 0 ? data.omega[k - 1] : Vector3d::Zero();
    const Vector3d alPrev = i > 0 ? data.alpha[k - 1] : Vector3d::Zero();
    const Vector3d aPrev = i > 0 ? data.accel[k - 1] : Vector3d(-gravity);
    adj.wR[k] = data.Rrel[k].transpose() * wPrev;
    adj.sqd[k] = jc.axis * qd(i);
    const Vector3d& p = jc.prismatic ? data.prel[k] : jc.p0;
    adj.wPrevCrossP[k] = wPrev.cross(p);
    adj.aO[k] = aPrev + alPrev.cross(p) + wPrev.cross(adj.wPrevCrossP[k]);
    if (jc.prismatic) {
      adj.dRdq[k].setZero();  // R constant
    } else {
      adj.dRdq[k] = std::cos(q(i)) * jc.A1 + std::sin(q(i)) * jc.A2;
    }
  }
}

// The reverse sweep for one μ, after rnea and prepare at (q, q̇, q̈); writes grad (2n).
template <class Grad>
void adjointSweep(const DynamicsData<double>& data, RneaAdjointData& adj, const Eigen::VectorXd& mu,
                  Grad&& grad) {
  using Eigen::Matrix3d;
  using Eigen::Vector3d;
  const int n = data.dof();
  const auto& joints = data.chain.joints;

  // 1. The backward pass reversed (root to tip): τ_i = axis·N_i (revolute) or axis·F_i
  //    (prismatic), then F_{i−1} += R_i F_i and N_{i−1} += R_i N_i + p_i × (R_i F_i), with
  //    F_i, N_i the accumulated (transmitted) values.
  for (int i = 0; i < n; ++i) {
    const auto k = static_cast<std::size_t>(i);
    const JointConstants& jc = joints[k];
    Vector3d Fbar = Vector3d::Zero(), Nbar = Vector3d::Zero();
    (jc.prismatic ? Fbar : Nbar) = mu(i) * jc.axis;
    adj.rotationBar[k].setZero();
    adj.positionBar[k].setZero();
    if (i > 0) {
      const Matrix3d& R = data.Rrel[k];
      const Vector3d& p = jc.prismatic ? data.prel[k] : jc.p0;
      const Vector3d& FbarParent = adj.forceBar[k - 1];
      const Vector3d& NbarParent = adj.momentBar[k - 1];
      const Vector3d f = R * data.force[k];                    // N, parent frame
      const Vector3d fbar = FbarParent + NbarParent.cross(p);  // F_{i−1} += f; N_{i−1} += p × f
      Fbar += R.transpose() * fbar;
      Nbar += R.transpose() * NbarParent;
      adj.rotationBar[k] += fbar * data.force[k].transpose() + NbarParent * data.moment[k].transpose();
      adj.positionBar[k] += f.cross(NbarParent);
    }
    adj.forceBar[k] = Fbar;
    adj.momentBar[k] = Nbar;
  }

  // 2. The forward pass reversed (tip to root). wbar, albar, abar arrive from body i + 1,
  //    where body i's ω, α, a were wPrev, alPrev, aPrev.
  Vector3d wbarNext = Vector3d::Zero(), albarNext = Vector3d::Zero(), abarNext = Vector3d::Zero();
  for (int i = n - 1; i >= 0; --i) {
    const auto k = static_cast<std::size_t>(i);
    const JointConstants& jc = joints[k];
    const BodyConstants& b = adj.body[k];
    const Vector3d& w = data.omega[k];
    const Vector3d& Fbar = adj.forceBar[k];
    const Vector3d& Nbar = adj.momentBar[k];
    Vector3d wbar = wbarNext, albar = albarNext, abar = abarNext;
    // F = m a + α × h + ω × (ω × h)
    abar += b.m * Fbar;
    albar += b.h.cross(Fbar);
    const Vector3d& u = adj.wCrossH[k];
    const Vector3d ubar = Fbar.cross(w);
    wbar += u.cross(Fbar) + b.h.cross(ubar);
    // N = Io α + ω × (Io ω) + h × a
    albar += b.Io.transpose() * Nbar;
    const Vector3d& v = adj.IoW[k];
    wbar += v.cross(Nbar) + b.Io.transpose() * Nbar.cross(w);
    abar += Nbar.cross(b.h);

    // Joint terms, with wR = Rᵀ wPrev, sqd = axis·q̇_i.
    const Matrix3d& R = data.Rrel[k];
    const Vector3d wPrev = i > 0 ? data.omega[k - 1] : Vector3d::Zero();
    const Vector3d alPrev = i > 0 ? data.alpha[k - 1] : Vector3d::Zero();
    const Vector3d& wR = adj.wR[k];
    const Vector3d& sqd = adj.sqd[k];
    Vector3d wRbar, alRbar, aRbar;
    if (jc.prismatic) {
      // a = Rᵀ aO + 2 wR × sqd + axis q̈_i, ω = wR, α = Rᵀ alPrev
      aRbar = abar;
      alRbar = albar;
      wRbar = wbar + 2.0 * sqd.cross(abar);
      grad(n + i) = 2.0 * jc.axis.dot(abar.cross(wR));
    } else {
      // ω = wR + sqd, α = Rᵀ alPrev + wR × sqd + axis q̈_i, a = Rᵀ aO
      wRbar = wbar + sqd.cross(albar);
      alRbar = albar;
      aRbar = abar;
      grad(n + i) = jc.axis.dot(wbar + albar.cross(wR));
    }
    // aO = aPrev + alPrev × p + wPrev × (wPrev × p), the origin's acceleration (parent frame)
    const Vector3d& p = jc.prismatic ? data.prel[k] : jc.p0;
    const Vector3d& z = adj.wPrevCrossP[k];
    const Vector3d& aO = adj.aO[k];
    Matrix3d& Rbar = adj.rotationBar[k];
    Rbar += wPrev * wRbar.transpose() + alPrev * alRbar.transpose() + aO * aRbar.transpose();
    Vector3d wPrevBar = R * wRbar;
    Vector3d alPrevBar = R * alRbar;
    const Vector3d aObar = R * aRbar;
    alPrevBar += p.cross(aObar);
    Vector3d pbar = adj.positionBar[k] + aObar.cross(alPrev);
    wPrevBar += z.cross(aObar);
    const Vector3d zbar = aObar.cross(wPrev);
    wPrevBar += p.cross(zbar);
    pbar += zbar.cross(wPrev);

    // q_i: R(q) = A0 + sin q·A1 + (1 − cos q)·A2 (revolute); p(q) = p0 + q·pAxis (prismatic).
    grad(i) = jc.prismatic ? jc.pAxis.dot(pbar) : Rbar.cwiseProduct(adj.dRdq[k]).sum();
    wbarNext = wPrevBar;
    albarNext = alPrevBar;
    abarNext = aObar;  // aPrev enters aO with unit weight
  }
}

void checkSizes(const DynamicsData<double>& data, const RneaAdjointData& adj, const Eigen::VectorXd& q,
                const Eigen::VectorXd& qd, const Eigen::VectorXd& qdd) {
  const int n = data.dof();
  if (q.size() != n || qd.size() != n || qdd.size() != n || static_cast<int>(adj.forceBar.size()) != n)
    throw std::invalid_argument(
        "rnea adjoint: q, qd, qdd and the adjoint data must have one entry per joint");
}

}  // namespace

double rneaGradient(const RobotModel& model, DynamicsData<double>& data, RneaAdjointData& adj,
                    const Eigen::VectorXd& q, const Eigen::VectorXd& qd, const Eigen::VectorXd& qdd,
                    double mp, const Eigen::Vector3d& gravity, const Eigen::VectorXd& mu,
                    Eigen::VectorXd& grad) {
  checkSizes(data, adj, q, qd, qdd);
  const int n = data.dof();
  if (mu.size() != n) throw std::invalid_argument("rneaGradient: mu must have one entry per joint");
  rnea<double>(model, data, q, qd, qdd, mp, gravity);
  if (grad.size() != 2 * n) grad.resize(2 * n);
  prepare(data, adj, q, qd, mp, gravity);
  adjointSweep(data, adj, mu, grad);
  return mu.dot(data.tau);
}

void rneaJacobianReverse(const RobotModel& model, DynamicsData<double>& data, RneaAdjointData& adj,
                         const Eigen::VectorXd& q, const Eigen::VectorXd& qd, const Eigen::VectorXd& qdd,
                         double mp, const Eigen::Vector3d& gravity, Eigen::MatrixXd& dtau_dX) {
  checkSizes(data, adj, q, qd, qdd);
  const int n = data.dof();
  rnea<double>(model, data, q, qd, qdd, mp, gravity);
  if (dtau_dX.rows() != n || dtau_dX.cols() != 2 * n) dtau_dX.resize(n, 2 * n);
  prepare(data, adj, q, qd, mp, gravity);
  Eigen::VectorXd& unit = adj.unit;
  for (int i = 0; i < n; ++i) {
    unit.setZero();
    unit(i) = 1.0;  // row i: the gradient of τ_i
    adjointSweep(data, adj, unit, dtau_dX.row(i).transpose());
  }
}

}  // namespace payload
