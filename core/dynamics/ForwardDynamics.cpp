#include "core/dynamics/ForwardDynamics.hpp"

#include "core/dynamics/Crba.hpp"
#include "core/dynamics/Rnea.hpp"
#include "core/dynamics/RneaAdjoint.hpp"
#include "core/dynamics/WorkspaceImpl.hpp"

#include <stdexcept>
#include <string>

namespace payload {

namespace {

using Impl = DynamicsWorkspace::Impl;

[[noreturn, gnu::noinline, gnu::cold]] void throwSize(Eigen::Index size, int n, const char* what, const char* name) {
  throw std::invalid_argument(std::string(what) + ": " + name + " has " + std::to_string(size) +
                              " entries, the model has " + std::to_string(n) + " joints");
}

inline void requireSize(const Eigen::VectorXd& v, int n, const char* what, const char* name) {
  if (v.size() != n) throwSize(v.size(), n, what, name);
}

template <class M>
void ensureSize(M& m, Eigen::Index rows, Eigen::Index cols) {
  if (m.rows() != rows || m.cols() != cols) m.resize(rows, cols);
}
void ensureSize(Eigen::VectorXd& v, Eigen::Index n) {
  if (v.size() != n) v.resize(n);
}

// D(q) by CRBA and its Cholesky factor.
void factorMassMatrix(Impl& w, const Eigen::VectorXd& q, double mp) {
  if (w.massKey.matches(q, nullptr, mp)) return;
  w.massKey.valid = false;  // until the factorisation succeeds
  crba(*w.model, w.data, q, mp);
  if (!w.llt.compute(w.data.D))
    throw ModelError("dynamics: the mass matrix of model '" + w.model->name +
                     "' is not positive definite (a body without mass or inertia?)");
  w.massKey.set(q, nullptr, mp);
}

// C + G by RNEA at q̈ = 0.
void computeBias(Impl& w, const Eigen::VectorXd& q, const Eigen::VectorXd& qd,
                 double mp) {
  if (w.biasKey.matches(q, &qd, mp)) return;
  rnea(*w.model, w.data, q, qd, w.zero, mp);
  w.bias = w.data.tau;
  w.biasKey.set(q, &qd, mp);
}

// q̈ = D⁻¹ (U − C − G) (Eq. 5–6), after factorMassMatrix and computeBias.
void solveAcceleration(Impl& w, const Eigen::VectorXd& U, Eigen::VectorXd& qdd) {
  ensureSize(qdd, w.n);
  for (int i = 0; i < w.n; ++i) qdd(i) = U(i) - w.bias(i);
  w.llt.solveInPlace(qdd);
}

void inverseMassMatrix(Impl& w, Eigen::MatrixXd& Z) {
  w.llt.inverse(Z);
}

// ∂q̈/∂[q; q̇] at fixed U = −D⁻¹ ∂τ/∂[q; q̇] at fixed q̈ (differentiate RNEA(q, q̇, q̈(q, q̇)) = U).
void accelerationJacobian(Impl& w, const Eigen::VectorXd& q,
                          const Eigen::VectorXd& qd, const Eigen::VectorXd& qdd, double mp) {
  rneaJacobianReverse(*w.model, w.data, w.adjoint, q, qd, qdd, mp, w.model->gravity, w.dtau_dX);
  w.dqdd_dX = w.dtau_dX;
  w.llt.solveInPlace(w.dqdd_dX);
  w.dqdd_dX *= -1.0;
}

void checkStateSizes(const char* what, const Impl& w, const Eigen::VectorXd& q, const Eigen::VectorXd& qd) {
  requireSize(q, w.n, what, "q");
  requireSize(qd, w.n, what, "qd");
}

}  // namespace

void massMatrix(DynamicsWorkspace& ws, const Eigen::VectorXd& q, double mp,
                Eigen::MatrixXd& D) {
  Impl& w = ws.impl();
  requireSize(q, w.n, "massMatrix", "q");
  crba(*w.model, w.data, q, mp);
  ensureSize(D, w.n, w.n);
  D = w.data.D;
}

void biasForces(DynamicsWorkspace& ws, const Eigen::VectorXd& q,
                const Eigen::VectorXd& qd, double mp, Eigen::VectorXd& CG) {
  Impl& w = ws.impl();
  checkStateSizes("biasForces", w, q, qd);
  computeBias(w, q, qd, mp);
  ensureSize(CG, w.n);
  CG = w.bias;
}

void inverseDynamics(DynamicsWorkspace& ws, const Eigen::VectorXd& q,
                     const Eigen::VectorXd& qd, const Eigen::VectorXd& qdd, double mp, Eigen::VectorXd& tau) {
  Impl& w = ws.impl();
  checkStateSizes("inverseDynamics", w, q, qd);
  requireSize(qdd, w.n, "inverseDynamics", "qdd");
  rnea(*w.model, w.data, q, qd, qdd, mp);
  ensureSize(tau, w.n);
  tau = w.data.tau;
}

void forwardDynamics(DynamicsWorkspace& ws, const Eigen::VectorXd& q,
                     const Eigen::VectorXd& qd, const Eigen::VectorXd& U, double mp, Eigen::VectorXd& qdd) {
  Impl& w = ws.impl();
  checkStateSizes("forwardDynamics", w, q, qd);
  requireSize(U, w.n, "forwardDynamics", "U");
  factorMassMatrix(w, q, mp);
  computeBias(w, q, qd, mp);
  solveAcceleration(w, U, qdd);
}

void forwardDynamicsNZ(DynamicsWorkspace& ws, const Eigen::VectorXd& q,
                       const Eigen::VectorXd& qd, double mp, Eigen::VectorXd& N, Eigen::MatrixXd& Z) {
  Impl& w = ws.impl();
  checkStateSizes("forwardDynamicsNZ", w, q, qd);
  factorMassMatrix(w, q, mp);
  computeBias(w, q, qd, mp);
  ensureSize(N, w.n);
  N = -w.bias;  // Eq. 6: N = −D⁻¹ (C + G)
  w.llt.solveInPlace(N);
  inverseMassMatrix(w, Z);  // Eq. 6: Z = D⁻¹
}

void solveMassMatrix(DynamicsWorkspace& ws, const Eigen::VectorXd& q, double mp,
                     const Eigen::VectorXd& b, Eigen::VectorXd& x) {
  Impl& w = ws.impl();
  requireSize(q, w.n, "solveMassMatrix", "q");
  requireSize(b, w.n, "solveMassMatrix", "b");
  factorMassMatrix(w, q, mp);
  x = b;  // sized n after the first call: no allocation
  w.llt.solveInPlace(x);
}

void ForwardDynamicsDerivatives::resize(int n) {
  ensureSize(qdd, n);
  ensureSize(dqdd_dq, n, n);
  ensureSize(dqdd_dqd, n, n);
  ensureSize(Z, n, n);
}

void forwardDynamicsDerivatives(DynamicsWorkspace& ws, const Eigen::VectorXd& q,
                                const Eigen::VectorXd& qd, const Eigen::VectorXd& U, double mp,
                                ForwardDynamicsDerivatives& out) {
  Impl& w = ws.impl();
  checkStateSizes("forwardDynamicsDerivatives", w, q, qd);
  requireSize(U, w.n, "forwardDynamicsDerivatives", "U");
  out.resize(w.n);
  factorMassMatrix(w, q, mp);
  computeBias(w, q, qd, mp);
  solveAcceleration(w, U, out.qdd);
  inverseMassMatrix(w, out.Z);
  accelerationJacobian(w, q, qd, out.qdd, mp);
  out.dqdd_dq = w.dqdd_dX.leftCols(w.n);
  out.dqdd_dqd = w.dqdd_dX.rightCols(w.n);
}

void CostateTerms::resize(int n) {
  ensureSize(qdd, n);
  ensureSize(dqdd_dq, n, n);
  ensureSize(dqdd_dqd, n, n);
  ensureSize(Z, n, n);
  ensureSize(g, 2 * n);
  ensureSize(dg_dX, 2 * n, 2 * n);
  ensureSize(dZlambda_dq, n, n);
}

void costateTerms(DynamicsWorkspace& ws, const Eigen::VectorXd& q,
                  const Eigen::VectorXd& qd, const Eigen::VectorXd& U, const Eigen::VectorXd& lambda2,
                  double mp, CostateTerms& out, bool secondOrder) {
  Impl& w = ws.impl();
  const int n = w.n;
  checkStateSizes("costateTerms", w, q, qd);
  requireSize(U, n, "costateTerms", "U");
  requireSize(lambda2, n, "costateTerms", "lambda2");
  out.resize(n);

  factorMassMatrix(w, q, mp);
  computeBias(w, q, qd, mp);
  solveAcceleration(w, U, out.qdd);  // Eq. 5–6
  inverseMassMatrix(w, out.Z);
  accelerationJacobian(w, q, qd, out.qdd, mp);
  out.dqdd_dq = w.dqdd_dX.leftCols(n);
  out.dqdd_dqd = w.dqdd_dX.rightCols(n);
  out.g.noalias() = w.dqdd_dX.transpose() * lambda2;  // Eq. 20: ∂(λ2ᵀ q̈)/∂X
  if (!secondOrder) return;

  // μ = D⁻¹ λ2. With F(X, a) = RNEA(q, q̇, a) − U = 0 at a = q̈(X), linear in a, and
  // ψ(X) = μᵀ RNEA(q, q̇, q̈0 + A (X − X0)), A = ∂q̈/∂X: λ2ᵀ ∂²q̈/∂X² = −∂²ψ/∂X².
  w.mu = lambda2;
  w.llt.solveInPlace(w.mu);
  // ∂(D(q) μ)/∂X, with D(q) μ = RNEA(q, 0, μ) without gravity (its q̇ columns vanish).
  rneaJacobianReverse(*w.model, w.data, w.adjoint, q, w.zero, w.mu, mp, Eigen::Vector3d::Zero(), w.dDmu_dX);
  w.engine->costateHessianReverse(*w.model, q, qd, out.qdd, w.dqdd_dX, w.mu, mp, w.dDmu_dX, w.H);
  out.dg_dX = -w.H;
  // ∂(D⁻¹ λ2)/∂q = −D⁻¹ ∂(D(q) μ)/∂q.
  out.dZlambda_dq = w.dDmu_dX.leftCols(n);
  w.llt.solveInPlace(out.dZlambda_dq);
  out.dZlambda_dq *= -1.0;
}

void costateGradient(DynamicsWorkspace& ws, const Eigen::VectorXd& q,
                     const Eigen::VectorXd& qd, const Eigen::VectorXd& U, const Eigen::VectorXd& lambda2,
                     double mp, Eigen::VectorXd& qdd, Eigen::VectorXd& g) {
  Impl& w = ws.impl();
  const int n = w.n;
  checkStateSizes("costateGradient", w, q, qd);
  requireSize(U, n, "costateGradient", "U");
  requireSize(lambda2, n, "costateGradient", "lambda2");
  factorMassMatrix(w, q, mp);
  computeBias(w, q, qd, mp);
  solveAcceleration(w, U, qdd);  // Eq. 5–6
  // Eq. 20: (∂q̈/∂X)ᵀ λ2 = −(∂τ/∂X)ᵀ μ at fixed q̈, μ = D⁻¹ λ2.
  w.mu = lambda2;
  w.llt.solveInPlace(w.mu);
  rneaGradient(*w.model, w.data, w.adjoint, q, qd, qdd, mp, w.model->gravity, w.mu, g);
  g *= -1.0;
}

}  // namespace payload
