#include "core/direct/HermiteSimpsonNlp.hpp"

#include <IpIpoptCalculatedQuantities.hpp>
#include <IpIpoptData.hpp>

#include "core/ocp/JointLimits.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <utility>

namespace payload::direct {

namespace {

std::shared_ptr<const RobotModel> scaledModel(const OptimalControlProblem& p) {
  if (!p.model) throw std::invalid_argument("direct transcription: the problem has no model");
  if (p.gravityScale == 1.0) return p.model;
  auto scaled = std::make_shared<RobotModel>(*p.model);
  scaled->gravity *= p.gravityScale;  // m/s², world frame
  return scaled;
}

}  // namespace

HermiteSimpsonNlp::HermiteSimpsonNlp(const OptimalControlProblem& problem, int intervals,
                                     Eigen::MatrixXd guess, double mpGuess, const std::atomic<bool>* cancel,
                                     std::function<void(int, double)> onIteration, bool exactHessian,
                                     Objective objective)
    : model_(scaledModel(problem)),
      problem_(problem),
      n_(problem.dof()),
      N_(intervals),
      nodes_(Eigen::VectorXd::LinSpaced(std::max(intervals, 1) + 1, 0.0, problem.tf)),
      K1_(problem.K1()),
      K2_(problem.K2()),
      guess_(std::move(guess)),
      mpGuess_(mpGuess),
      cancel_(cancel),
      onIteration_(std::move(onIteration)),
      ws_(*model_),
      exactHessian_(exactHessian),
      objective_(objective) {
  if (objective_ == Objective::RunningCost) {
    rho_ = problem.R.diagonal().maxCoeff();  // as HamiltonianSystem: λ = ρ ν
    if (!(rho_ > 0.0)) rho_ = 1.0;
    W1s_ = problem.W1 / rho_;
    W2s_ = problem.W2 / rho_;
    Rs_ = problem.R / rho_;
  }
  if (intervals < 1) throw std::invalid_argument("direct transcription: at least one interval");
  h_.resize(N_);
  for (int k = 0; k < N_; ++k) h_[k] = nodes_(k + 1) - nodes_(k);
  if (guess_.rows() != 3 * n_ || guess_.cols() != points())
    throw std::invalid_argument("direct transcription: the start guess must be 3n × (2N+1)");
  d_.resize(n_);
  q_.resize(n_);
  qd_.resize(n_);
  U_.resize(n_);
  tau0_.resize(n_);
  tau1_.resize(n_);
  qdd_.resize(n_, points());
  dqdd_dmp_.resize(n_, points());
  J_.assign(points(), Eigen::MatrixXd::Zero(n_, 3 * n_));
  x_.resize(variables());
  ct_.resize(n_);
  mu_.resize(n_);
}

bool HermiteSimpsonNlp::get_nlp_info(Ipopt::Index& n, Ipopt::Index& m, Ipopt::Index& nnz_jac_g,
                                     Ipopt::Index& nnz_h_lag, IndexStyleEnum& index_style) {
  n = variables();
  m = constraints();
  int count = 0;
  jacobianEntries([&](int, int, double) { ++count; });
  nnz_jac_g = count;
  count = 0;
  if (exactHessian_) hessianEntries(nullptr, nullptr, [&](int, int, double) { ++count; });
  nnz_h_lag = count;  // 0: limited-memory quasi-Newton Hessian
  index_style = C_STYLE;
  return true;
}

bool HermiteSimpsonNlp::get_bounds_info(Ipopt::Index n, Ipopt::Number* x_l, Ipopt::Number* x_u,
                                        Ipopt::Index m, Ipopt::Number* g_l, Ipopt::Number* g_u) {
  constexpr double inf = 2e19;
  std::fill(x_l, x_l + n, -inf);
  std::fill(x_u, x_u + n, inf);
  // constraints.*: lower ≤ q ≤ upper, |q̇| ≤ velocity, |U| ≤ effort at every collocation point
  // (JointLimits.hpp); none of them unless the project enables it.
  if (problem_.constraints.any()) {
    Eigen::VectorXd qLower, qUpper, qdMax;
    stateBounds(problem_, qLower, qUpper, qdMax);
    const Eigen::VectorXd effort = effortBound(problem_);
    for (int j = 0; j < points(); ++j) {
      for (int i = 0; i < n_; ++i) {
        if (std::isfinite(qLower(i))) x_l[var(j, 0, i)] = qLower(i);
        if (std::isfinite(qUpper(i))) x_u[var(j, 0, i)] = qUpper(i);
        if (std::isfinite(qdMax(i))) {
          x_l[var(j, 1, i)] = -qdMax(i);
          x_u[var(j, 1, i)] = qdMax(i);
        }
        if (std::isfinite(effort(i))) {
          x_l[var(j, 2, i)] = -effort(i);
          x_u[var(j, 2, i)] = effort(i);
        }
      }
    }
  }
  const int last = points() - 1;
  for (int i = 0; i < n_; ++i) {  // Eq. 25: X(0) and X(tf) fixed
    x_l[var(0, 0, i)] = x_u[var(0, 0, i)] = problem_.q0(i);
    x_l[var(0, 1, i)] = x_u[var(0, 1, i)] = problem_.qd0(i);
    x_l[var(last, 0, i)] = x_u[var(last, 0, i)] = problem_.qf(i);
    x_l[var(last, 1, i)] = x_u[var(last, 1, i)] = problem_.qdf(i);
  }
  x_l[mpIndex()] = 0.0;  // kg
  const int defects = N_ * 4 * n_;
  std::fill(g_l, g_l + defects, 0.0);
  std::fill(g_u, g_u + defects, 0.0);
  for (int j = 0; j < points(); ++j) {
    for (int i = 0; i < n_; ++i) {  // Eq. 11, 24: −K1 ≤ U + K2 q̇ ≤ K1
      g_l[defects + j * n_ + i] = -K1_(i);
      g_u[defects + j * n_ + i] = K1_(i);
    }
  }
  if (objective_ == Objective::RunningCost) x_l[mpIndex()] = x_u[mpIndex()] = problem_.mp;  // fixed, kg
  return m == constraints();
}

bool HermiteSimpsonNlp::get_starting_point(Ipopt::Index, bool init_x, Ipopt::Number* x, bool init_z,
                                           Ipopt::Number* z_L, Ipopt::Number* z_U, Ipopt::Index,
                                           bool init_lambda, Ipopt::Number* lambda) {
  if ((init_z || init_lambda) && !haveStartMultipliers_) return false;
  if (init_z) {
    std::copy(startMultipliers_.zL.data(), startMultipliers_.zL.data() + variables(), z_L);
    std::copy(startMultipliers_.zU.data(), startMultipliers_.zU.data() + variables(), z_U);
  }
  if (init_lambda)
    std::copy(startMultipliers_.lambda.data(), startMultipliers_.lambda.data() + constraints(), lambda);
  if (!init_x) return true;
  for (int j = 0; j < points(); ++j)
    for (int r = 0; r < 3 * n_; ++r) x[j * 3 * n_ + r] = guess_(r, j);
  x[mpIndex()] = objective_ == Objective::RunningCost ? problem_.mp : mpGuess_;
  return true;
}

void HermiteSimpsonNlp::evaluate(const double* x) {
  const double mp = x[mpIndex()];
  for (int j = 0; j < points(); ++j) {
    for (int i = 0; i < n_; ++i) {
      q_(i) = x[var(j, 0, i)];
      qd_(i) = x[var(j, 1, i)];
      U_(i) = x[var(j, 2, i)];
    }
    forwardDynamicsDerivatives(ws_, q_, qd_, U_, mp, d_);  // Eq. 5–6 and exact derivatives
    qdd_.col(j) = d_.qdd;
    J_[j].leftCols(n_) = d_.dqdd_dq;
    J_[j].middleCols(n_, n_) = d_.dqdd_dqd;
    J_[j].rightCols(n_) = d_.Z;
    // τ is affine in the point mass mp at fixed (q, q̇, q̈): ∂τ/∂mp = τ(1) − τ(0), exactly.
    inverseDynamics(ws_, q_, qd_, d_.qdd, 0.0, tau0_);
    inverseDynamics(ws_, q_, qd_, d_.qdd, 1.0, tau1_);
    dqdd_dmp_.col(j) = -d_.Z * (tau1_ - tau0_);  // D ∂q̈/∂mp + ∂τ/∂mp = 0
  }
  std::copy(x, x + variables(), x_.data());
  haveX_ = true;
}

double HermiteSimpsonNlp::simpsonWeight(int point) const {
  if (point % 2 == 1) return 4.0 * h_[point / 2] / 6.0;
  const int k = point / 2;  // the node between intervals k − 1 and k
  return ((k > 0 ? h_[k - 1] : 0.0) + (k < N_ ? h_[k] : 0.0)) / 6.0;
}

HermiteSimpsonNlp::HermiteSimpsonNlp(const OptimalControlProblem& problem, const Eigen::VectorXd& nodes,
                                     Eigen::MatrixXd guess, double mpGuess, const std::atomic<bool>* cancel,
                                     std::function<void(int, double)> onIteration, bool exactHessian,
                                     Objective objective)
    : HermiteSimpsonNlp(problem, static_cast<int>(nodes.size()) - 1, std::move(guess), mpGuess, cancel,
                        std::move(onIteration), exactHessian, objective) {
  if (nodes.size() != N_ + 1 || std::abs(nodes(0)) > 1e-12 * problem.tf ||
      std::abs(nodes(N_) - problem.tf) > 1e-12 * problem.tf)
    throw std::invalid_argument("direct transcription: the mesh must run from 0 to tf");
  for (int k = 0; k < N_; ++k)
    if (!(nodes(k + 1) > nodes(k)))
      throw std::invalid_argument("direct transcription: the mesh must increase");
  nodes_ = nodes;
  nodes_(N_) = problem.tf;
  for (int k = 0; k < N_; ++k) h_[k] = nodes_(k + 1) - nodes_(k);
}

Eigen::VectorXd HermiteSimpsonNlp::pointTimes() const {
  Eigen::VectorXd t(points());
  for (int k = 0; k < N_; ++k) {
    t(2 * k) = nodes_(k);
    t(2 * k + 1) = nodes_(k) + 0.5 * h_[k];
  }
  t(2 * N_) = nodes_(N_);
  return t;
}

void HermiteSimpsonNlp::setStartMultipliers(NlpMultipliers start) {
  if (start.zL.size() != variables() || start.zU.size() != variables() ||
      start.lambda.size() != constraints())
    throw std::invalid_argument("direct transcription: start multipliers of the wrong size");
  startMultipliers_ = std::move(start);
  haveStartMultipliers_ = true;
}

double HermiteSimpsonNlp::torqueRegularisationValue() const {
  double reg = 0.0;
  for (int j = 0; j < points(); ++j)
    reg += simpsonWeight(j) * solution_.col(j).tail(n_).cwiseQuotient(K1_).squaredNorm();
  return torqueWeight_ * reg;
}

double HermiteSimpsonNlp::objectiveValue(const double* x) const {
  if (objective_ == Objective::MaximisePayload) {  // maximise mp, less ε Σ_j s_j Σ_i (U_ij/K1_i)²
    double reg = 0.0;
    if (torqueWeight_ > 0.0)
      for (int j = 0; j < points(); ++j) {
        const Eigen::Map<const Eigen::VectorXd> U(x + var(j, 2, 0), n_);
        reg += simpsonWeight(j) * U.cwiseQuotient(K1_).squaredNorm();
      }
    return -x[mpIndex()] + torqueWeight_ * reg;
  }
  // Eq. 7–9 by Simpson's rule, /ρ: Σ_j s_j L_j, L = ½ qᵀW1q + ½ q̇ᵀW2q̇ + ½ UᵀRU.
  double J = 0.0;
  for (int j = 0; j < points(); ++j) {
    const Eigen::Map<const Eigen::VectorXd> q(x + var(j, 0, 0), n_), qd(x + var(j, 1, 0), n_),
        U(x + var(j, 2, 0), n_);
    J += simpsonWeight(j) * 0.5 * (q.dot(W1s_ * q) + qd.dot(W2s_ * qd) + U.dot(Rs_ * U));
  }
  return J;
}

bool HermiteSimpsonNlp::eval_f(Ipopt::Index, const Ipopt::Number* x, bool, Ipopt::Number& obj_value) {
  obj_value = objectiveValue(x);
  return true;
}

bool HermiteSimpsonNlp::eval_grad_f(Ipopt::Index n, const Ipopt::Number* x, bool, Ipopt::Number* grad_f) {
  std::fill(grad_f, grad_f + n, 0.0);
  if (objective_ == Objective::MaximisePayload) {
    grad_f[mpIndex()] = -1.0;
    if (torqueWeight_ > 0.0)
      for (int j = 0; j < points(); ++j)  // 2ε s_j U_ij / K1_i²
        for (int i = 0; i < n_; ++i)
          grad_f[var(j, 2, i)] = 2.0 * torqueWeight_ * simpsonWeight(j) * x[var(j, 2, i)] / (K1_(i) * K1_(i));
    return true;
  }
  for (int j = 0; j < points(); ++j) {  // s_j [W1 q; W2 q̇; R U] / ρ (weights symmetric)
    const double s = simpsonWeight(j);
    const Eigen::Map<const Eigen::VectorXd> q(x + var(j, 0, 0), n_), qd(x + var(j, 1, 0), n_),
        U(x + var(j, 2, 0), n_);
    Eigen::Map<Eigen::VectorXd>(grad_f + var(j, 0, 0), n_) = s * (W1s_ * q);
    Eigen::Map<Eigen::VectorXd>(grad_f + var(j, 1, 0), n_) = s * (W2s_ * qd);
    Eigen::Map<Eigen::VectorXd>(grad_f + var(j, 2, 0), n_) = s * (Rs_ * U);
  }
  return true;
}

void HermiteSimpsonNlp::constraintValues(double* g) const {
  const double* x = x_.data();
  for (int k = 0; k < N_; ++k) {
    const int a = 2 * k, m = 2 * k + 1, b = 2 * k + 2;
    double* row = g + k * 4 * n_;
    const double h = h_[k];
    for (int i = 0; i < n_; ++i) {
      const double qa = x[var(a, 0, i)], qm = x[var(m, 0, i)], qb = x[var(b, 0, i)];
      const double va = x[var(a, 1, i)], vm = x[var(m, 1, i)], vb = x[var(b, 1, i)];
      const double aa = qdd_(i, a), am = qdd_(i, m), ab = qdd_(i, b);
      row[i] = qm - 0.5 * (qa + qb) - h / 8.0 * (va - vb);
      row[n_ + i] = vm - 0.5 * (va + vb) - h / 8.0 * (aa - ab);
      row[2 * n_ + i] = qb - qa - h / 6.0 * (va + 4.0 * vm + vb);
      row[3 * n_ + i] = vb - va - h / 6.0 * (aa + 4.0 * am + ab);
    }
  }
  double* bounds = g + N_ * 4 * n_;
  for (int j = 0; j < points(); ++j)
    for (int i = 0; i < n_; ++i) bounds[j * n_ + i] = x[var(j, 2, i)] + K2_(i) * x[var(j, 1, i)];
}

bool HermiteSimpsonNlp::eval_g(Ipopt::Index, const Ipopt::Number* x, bool new_x, Ipopt::Index,
                               Ipopt::Number* g) {
  // Cancelled: no more work (IPOPT stops at its next intermediate callback, or on the
  // failed evaluation; findPayloadLimit reports "cancelled" either way).
  if (cancel_ && cancel_->load(std::memory_order_relaxed)) return false;
  try {
    if (new_x || !haveX_) evaluate(x);
  } catch (const std::exception&) {
    return false;  // D(q) not positive definite: IPOPT backs off
  }
  constraintValues(g);
  return true;
}

void HermiteSimpsonNlp::jacobianEntries(const std::function<void(int, int, double)>& emit) const {
  const int n = n_;
  for (int k = 0; k < N_; ++k) {
    const double h = h_[k];
    const int a = 2 * k, m = 2 * k + 1, b = 2 * k + 2;
    const int base = k * 4 * n;
    for (int i = 0; i < n; ++i) {  // Hermite interpolation, q rows
      const int r = base + i;
      emit(r, var(m, 0, i), 1.0);
      emit(r, var(a, 0, i), -0.5);
      emit(r, var(b, 0, i), -0.5);
      emit(r, var(a, 1, i), -h / 8.0);
      emit(r, var(b, 1, i), h / 8.0);
    }
    for (int i = 0; i < n; ++i) {  // Hermite interpolation, q̇ rows
      const int r = base + n + i;
      emit(r, var(m, 1, i), 1.0);
      for (int c = 0; c < 3 * n; ++c)
        emit(r, a * 3 * n + c, -h / 8.0 * J_[a](i, c) - (c == n + i ? 0.5 : 0.0));
      for (int c = 0; c < 3 * n; ++c)
        emit(r, b * 3 * n + c, h / 8.0 * J_[b](i, c) - (c == n + i ? 0.5 : 0.0));
      emit(r, mpIndex(), -h / 8.0 * (dqdd_dmp_(i, a) - dqdd_dmp_(i, b)));
    }
    for (int i = 0; i < n; ++i) {  // Simpson, q rows
      const int r = base + 2 * n + i;
      emit(r, var(b, 0, i), 1.0);
      emit(r, var(a, 0, i), -1.0);
      emit(r, var(a, 1, i), -h / 6.0);
      emit(r, var(m, 1, i), -4.0 * h / 6.0);
      emit(r, var(b, 1, i), -h / 6.0);
    }
    for (int i = 0; i < n; ++i) {  // Simpson, q̇ rows
      const int r = base + 3 * n + i;
      for (int c = 0; c < 3 * n; ++c)
        emit(r, a * 3 * n + c, -h / 6.0 * J_[a](i, c) - (c == n + i ? 1.0 : 0.0));
      for (int c = 0; c < 3 * n; ++c) emit(r, m * 3 * n + c, -4.0 * h / 6.0 * J_[m](i, c));
      for (int c = 0; c < 3 * n; ++c)
        emit(r, b * 3 * n + c, -h / 6.0 * J_[b](i, c) + (c == n + i ? 1.0 : 0.0));
      emit(r, mpIndex(), -h / 6.0 * (dqdd_dmp_(i, a) + 4.0 * dqdd_dmp_(i, m) + dqdd_dmp_(i, b)));
    }
  }
  const int bounds = N_ * 4 * n;
  for (int j = 0; j < points(); ++j) {
    for (int i = 0; i < n; ++i) {  // U + K2 q̇
      emit(bounds + j * n + i, var(j, 2, i), 1.0);
      emit(bounds + j * n + i, var(j, 1, i), K2_(i));
    }
  }
}

bool HermiteSimpsonNlp::eval_jac_g(Ipopt::Index, const Ipopt::Number* x, bool new_x, Ipopt::Index,
                                   Ipopt::Index nele_jac, Ipopt::Index* iRow, Ipopt::Index* jCol,
                                   Ipopt::Number* values) {
  int e = 0;
  if (values == nullptr) {
    jacobianEntries([&](int r, int c, double) {
      iRow[e] = r;
      jCol[e] = c;
      ++e;
    });
    return e == nele_jac;
  }
  if (cancel_ && cancel_->load(std::memory_order_relaxed)) return false;
  try {
    if (new_x || !haveX_) evaluate(x);
  } catch (const std::exception&) {
    return false;
  }
  jacobianEntries([&](int, int, double v) { values[e++] = v; });
  return e == nele_jac;
}

void HermiteSimpsonNlp::firstDerivatives(const Eigen::VectorXd& q, const Eigen::VectorXd& qd,
                                         const Eigen::VectorXd& U, const Eigen::VectorXd& mu, double mp,
                                         Eigen::VectorXd& out) {
  out.resize(3 * n_ + 1);
  costateTerms(ws_, q, qd, U, mu, mp, ct_, false);
  out.head(2 * n_) = ct_.g;              // [∂q̈/∂qᵀ μ; ∂q̈/∂q̇ᵀ μ]
  out.segment(2 * n_, n_) = ct_.Z * mu;  // ∂q̈/∂U = Z, symmetric
  inverseDynamics(ws_, q, qd, ct_.qdd, 0.0, tau0_);
  inverseDynamics(ws_, q, qd, ct_.qdd, 1.0, tau1_);
  out(3 * n_) = -(ct_.Z * mu).dot(tau1_ - tau0_);  // μᵀ ∂q̈/∂mp
}

void HermiteSimpsonNlp::hessianEntries(const double* x, const double* lambda,
                                       const std::function<void(int, int, double)>& emit, double objFactor) {
  const bool runningCost = objective_ == Objective::RunningCost;
  const int n = n_;
  const int w = 3 * n;
  const bool values = x != nullptr;
  double hmm = 0.0;  // ∂²L/∂mp², summed over the points
  for (int j = 0; j < points(); ++j) {
    // The exact Hessian is the longest evaluation (second derivatives at every point):
    // cancellation is polled per point; eval_h turns the throw into a failed evaluation.
    if (values && cancel_ && cancel_->load(std::memory_order_relaxed)) throw std::runtime_error("cancelled");
    if (values) {
      // μ_j: the weight of q̈_j in the q̇ rows of the intervals touching point j.
      mu_.setZero();
      auto rowsOf = [&](int k, double cH, double cS) {
        const int base = k * 4 * n;
        for (int i = 0; i < n; ++i) mu_(i) += cH * lambda[base + n + i] + cS * lambda[base + 3 * n + i];
      };
      if (j % 2 == 1) {
        rowsOf(j / 2, 0.0, -4.0 * h_[j / 2] / 6.0);
      } else {
        if (j > 0) {  // j is the end b of interval j/2 − 1
          const double h = h_[j / 2 - 1];
          rowsOf(j / 2 - 1, h / 8.0, -h / 6.0);
        }
        if (j < points() - 1) {  // j is the start a of interval j/2
          const double h = h_[j / 2];
          rowsOf(j / 2, -h / 8.0, -h / 6.0);
        }
      }
      const double mp = x[mpIndex()];
      for (int i = 0; i < n; ++i) {
        q_(i) = x[var(j, 0, i)];
        qd_(i) = x[var(j, 1, i)];
        U_(i) = x[var(j, 2, i)];
      }
      costateTerms(ws_, q_, qd_, U_, mu_, mp, ct_, true);
      Eigen::MatrixXd block = Eigen::MatrixXd::Zero(w, w);
      block.topLeftCorner(2 * n, 2 * n) = ct_.dg_dX;
      block.block(2 * n, 0, n, n) = ct_.dZlambda_dq;  // ∂²/∂U_i∂q_j
      block.block(0, 2 * n, n, n) = ct_.dZlambda_dq.transpose();
      if (!runningCost && torqueWeight_ > 0.0)  // the regularisation's 2ε s_j / K1_i²
        for (int i = 0; i < n; ++i)
          block(2 * n + i, 2 * n + i) +=
              objFactor * 2.0 * torqueWeight_ * simpsonWeight(j) / (K1_(i) * K1_(i));
      if (runningCost) {  // the objective's constant blocks, objFactor·s_j·diag(W1, W2, R)/ρ
        const double s = objFactor * simpsonWeight(j);
        block.block(0, 0, n, n) += s * W1s_;
        block.block(n, n, n, n) += s * W2s_;
        block.block(2 * n, 2 * n, n, n) += s * Rs_;
      }
      for (int r = 0; r < w; ++r)
        for (int c = 0; c <= r; ++c) emit(j * w + r, j * w + c, block(r, c));
      if (runningCost) {  // mp is fixed: its row is not needed
        for (int c = 0; c < w; ++c) emit(mpIndex(), j * w + c, 0.0);
        continue;
      }
      // mp row: central difference of the exact first derivatives (φ is smooth in mp).
      const double delta = 1e-4 * std::max(1.0, std::abs(mp));  // kg
      firstDerivatives(q_, qd_, U_, mu_, mp + delta, gPlus_);
      firstDerivatives(q_, qd_, U_, mu_, mp - delta, gMinus_);
      const Eigen::VectorXd dmp = (gPlus_ - gMinus_) / (2.0 * delta);
      for (int c = 0; c < w; ++c) emit(mpIndex(), j * w + c, dmp(c));
      hmm += dmp(w);
    } else {
      for (int r = 0; r < w; ++r)
        for (int c = 0; c <= r; ++c) emit(j * w + r, j * w + c, 0.0);
      for (int c = 0; c < w; ++c) emit(mpIndex(), j * w + c, 0.0);
    }
  }
  emit(mpIndex(), mpIndex(), hmm);
}

bool HermiteSimpsonNlp::eval_h(Ipopt::Index, const Ipopt::Number* x, bool, Ipopt::Number obj_factor,
                               Ipopt::Index, const Ipopt::Number* lambda, bool, Ipopt::Index nele_hess,
                               Ipopt::Index* iRow, Ipopt::Index* jCol, Ipopt::Number* values) {
  int e = 0;
  try {
    if (values == nullptr) {
      hessianEntries(nullptr, nullptr, [&](int r, int c, double) {
        iRow[e] = r;
        jCol[e] = c;
        ++e;
      });
    } else {
      hessianEntries(
          x, lambda, [&](int, int, double v) { values[e++] = v; }, obj_factor);
    }
  } catch (const std::exception&) {
    return false;
  }
  return e == nele_hess;
}

void HermiteSimpsonNlp::setSettledStop(double spread_kg, double spreadRel, int window, double defectTol,
                                       double muMax) {
  settleSpread_ = objective_ == Objective::MaximisePayload ? spread_kg : 0.0;
  settleRel_ = spreadRel;
  settleWindow_ = std::max(1, window);
  settleDefect_ = defectTol;
  settleMu_ = muMax;
}

bool HermiteSimpsonNlp::intermediate_callback(Ipopt::AlgorithmMode mode, Ipopt::Index iter,
                                              Ipopt::Number obj_value, Ipopt::Number, Ipopt::Number,
                                              Ipopt::Number, Ipopt::Number, Ipopt::Number, Ipopt::Number,
                                              Ipopt::Number, Ipopt::Index, const Ipopt::IpoptData* ip_data,
                                              Ipopt::IpoptCalculatedQuantities* ip_cq) {
  iterations_ = iter;
  if (onIteration_) onIteration_(iter, objective_ == Objective::MaximisePayload ? -obj_value : obj_value);
  if (cancel_ && cancel_->load(std::memory_order_relaxed)) return false;
  if (settleSpread_ <= 0.0 || mode != Ipopt::RegularMode || !ip_data || !ip_cq) return true;
  // The settled test (setSettledStop): the objective's spread over the window, then μ and the
  // unscaled defects of the current iterate.
  recentObjective_.push_back(obj_value);
  if (static_cast<int>(recentObjective_.size()) > settleWindow_ + 1) recentObjective_.erase(recentObjective_.begin());
  if (static_cast<int>(recentObjective_.size()) <= settleWindow_) return true;
  const auto [lo, hi] = std::minmax_element(recentObjective_.begin(), recentObjective_.end());
  if (*hi - *lo > std::max(settleSpread_, settleRel_ * std::abs(obj_value)) || ip_data->curr_mu() > settleMu_) return true;
  if (ip_cq->unscaled_curr_nlp_constraint_violation(Ipopt::NORM_MAX) > settleDefect_) return true;
  settled_ = true;
  return false;
}

void HermiteSimpsonNlp::finalize_solution(Ipopt::SolverReturn status, Ipopt::Index nx, const Ipopt::Number* x,
                                          const Ipopt::Number* z_L, const Ipopt::Number* z_U, Ipopt::Index m,
                                          const Ipopt::Number*, const Ipopt::Number* lambda, Ipopt::Number,
                                          const Ipopt::IpoptData*, Ipopt::IpoptCalculatedQuantities*) {
  status_ = status;
  solutionMultipliers_ = NlpMultipliers{};
  if (z_L && z_U && lambda) {
    solutionMultipliers_.zL = Eigen::Map<const Eigen::VectorXd>(z_L, nx);
    solutionMultipliers_.zU = Eigen::Map<const Eigen::VectorXd>(z_U, nx);
    solutionMultipliers_.lambda = Eigen::Map<const Eigen::VectorXd>(lambda, m);
  }
  solution_.resize(3 * n_, points());
  for (int j = 0; j < points(); ++j)
    for (int r = 0; r < 3 * n_; ++r) solution_(r, j) = x[j * 3 * n_ + r];
  solutionMp_ = x[mpIndex()];
  simpsonMultipliers_ = Eigen::MatrixXd::Constant(2 * n_, N_, NAN);
  hermiteMultipliers_ = Eigen::MatrixXd::Constant(2 * n_, N_, NAN);
  if (lambda)
    for (int k = 0; k < N_; ++k)  // rows 0 … 2n of interval k: Hermite q, q̇; 2n … 4n: Simpson q, q̇
      for (int r = 0; r < 2 * n_; ++r) {
        hermiteMultipliers_(r, k) = lambda[k * 4 * n_ + r];
        simpsonMultipliers_(r, k) = lambda[k * 4 * n_ + 2 * n_ + r];
      }
  largestDefect_ = 0.0;
  try {
    evaluate(x);
    std::vector<double> g(static_cast<size_t>(m));
    constraintValues(g.data());
    for (int r = 0; r < N_ * 4 * n_; ++r) largestDefect_ = std::max(largestDefect_, std::abs(g[r]));
  } catch (const std::exception&) {
    largestDefect_ = INFINITY;
  }
}

}  // namespace payload::direct
