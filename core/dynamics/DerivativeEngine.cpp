#include "core/dynamics/DerivativeEngine.hpp"

#include "core/base/InputLimits.hpp"
#include "core/dynamics/Dual.hpp"
#include "core/dynamics/Rnea.hxx"
#include "core/dynamics/RneaAdjoint.hxx"

#include <string>

namespace payload {

namespace {

// N = number of AD directions ≥ 2n; directions 0..n−1 are q, n..2n−1 are q̇, the rest unused.
template <int N>
class DerivativeEngineN final : public DerivativeEngine {
 public:
  using D1 = ad::Dual<N>;
  using D2 = ad::Dual2<N>;

  explicit DerivativeEngineN(const DynamicsModel& model)
      : n_(model.dof()),
        data1_(model),
        data2_(model),
        q1_(n_),
        qd1_(n_),
        a1_(n_),
        q2_(n_),
        qd2_(n_),
        a2_(n_),
        adjoint1_(n_),
        grad1_(2 * n_) {}

  void rneaJacobian(const DynamicsModel& model, const Eigen::VectorXd& q, const Eigen::VectorXd& qd,
                    const Eigen::VectorXd& a, double mp, const Eigen::Vector3d& gravity,
                    Eigen::MatrixXd& dtau_dX) override {
    seedStates(q, qd);
    for (int i = 0; i < n_; ++i) a1_(i) = D1(a(i));
    rnea(model, data1_, q1_, qd1_, a1_, mp, gravity);
    for (int i = 0; i < n_; ++i)
      for (int j = 0; j < 2 * n_; ++j) dtau_dX(i, j) = data1_.tau(i).d[j];
  }

  void costateHessianReverse(const DynamicsModel& model, const Eigen::VectorXd& q, const Eigen::VectorXd& qd,
                             const Eigen::VectorXd& a0, const Eigen::MatrixXd& A, const Eigen::VectorXd& mu,
                             double mp, const Eigen::MatrixXd& dDmu_dX, Eigen::MatrixXd& H) override {
    const int m = 2 * n_;
    seedStates(q, qd);
    for (int i = 0; i < n_; ++i) {
      a1_(i) = D1(a0(i));  // a = a0 + A ε
      for (int j = 0; j < m; ++j) a1_(i).d[j] = A(i, j);
    }
    rnea(model, data1_, q1_, qd1_, a1_, mp, model.gravity);
    adjoint::prepare(model, data1_, adjoint1_, qd1_, mp, model.gravity);
    adjoint::sweep(model, data1_, adjoint1_, mu, grad1_);
    for (int r = 0; r < m; ++r)
      for (int c = 0; c < m; ++c) H(r, c) = grad1_(r).d[c];
    H.noalias() += A.transpose() * dDmu_dX;
    // Symmetric in exact arithmetic: average the two triangles' round-off.
    for (int r = 0; r < m; ++r)
      for (int c = r + 1; c < m; ++c) H(r, c) = H(c, r) = 0.5 * (H(r, c) + H(c, r));
  }

  void costateHessian(const DynamicsModel& model, const Eigen::VectorXd& q, const Eigen::VectorXd& qd,
                      const Eigen::VectorXd& a0, const Eigen::MatrixXd& A, const Eigen::VectorXd& mu,
                      double mp, Eigen::MatrixXd& H) override {
    for (int i = 0; i < n_; ++i) {
      q2_(i) = D2(q(i));
      q2_(i).g[i] = 1.0;
      qd2_(i) = D2(qd(i));
      qd2_(i).g[n_ + i] = 1.0;
      a2_(i) = D2(a0(i));
      for (int j = 0; j < 2 * n_; ++j) a2_(i).g[j] = A(i, j);
    }
    rnea(model, data2_, q2_, qd2_, a2_, mp, model.gravity);
    D2 psi(0.0);
    for (int i = 0; i < n_; ++i) psi += data2_.tau(i) * mu(i);
    // Unpack the upper triangle (row-major over all N directions).
    int idx = 0;
    for (int r = 0; r < N; ++r)
      for (int c = r; c < N; ++c, ++idx)
        if (r < 2 * n_ && c < 2 * n_) {
          H(r, c) = psi.h[idx];
          H(c, r) = psi.h[idx];
        }
  }

 private:
  // q and q̇ as Dual<N>: direction i is q_i, direction n + i is q̇_i.
  void seedStates(const Eigen::VectorXd& q, const Eigen::VectorXd& qd) {
    for (int i = 0; i < n_; ++i) {
      q1_(i) = D1(q(i));
      q1_(i).d[i] = 1.0;
      qd1_(i) = D1(qd(i));
      qd1_(i).d[n_ + i] = 1.0;
    }
  }

  int n_;
  DynamicsData<D1> data1_;
  DynamicsData<D2> data2_;
  VectorX<D1> q1_, qd1_, a1_;
  VectorX<D2> q2_, qd2_, a2_;
  RneaAdjointScratch<D1> adjoint1_;
  VectorX<D1> grad1_;
};

}  // namespace

std::unique_ptr<DerivativeEngine> DerivativeEngine::create(const DynamicsModel& model) {
  switch (model.dof()) {
    case 1:
      return std::make_unique<DerivativeEngineN<2>>(model);
    case 2:
      return std::make_unique<DerivativeEngineN<4>>(model);
    case 3:
      return std::make_unique<DerivativeEngineN<6>>(model);
    case 4:
      return std::make_unique<DerivativeEngineN<8>>(model);
    case 5:
      return std::make_unique<DerivativeEngineN<10>>(model);
    case 6:
      return std::make_unique<DerivativeEngineN<12>>(model);
    default:
      break;
  }
  // One engine of 2·kMaxChainJoints directions serves 7 up to the cap.
  static_assert(kMaxChainJoints >= 7 && kMaxChainJoints <= 12, "the 24-direction engine holds 12 joints");
  if (model.dof() >= 7 && model.dof() <= kMaxChainJoints)
    return std::make_unique<DerivativeEngineN<2 * kMaxChainJoints>>(model);
  throw ModelError("dynamics: model '" + model.name + "' has " + std::to_string(model.dof()) +
                   " joints; the dynamics support 1 to " + std::to_string(kMaxChainJoints));
}

}  // namespace payload
