#pragma once

// Internal to core/dynamics: the contents of a DynamicsWorkspace.

#include "core/dynamics/DerivativeEngine.hpp"
#include "core/dynamics/DynamicsWorkspace.hpp"
#include "core/dynamics/RneaAdjoint.hpp"
#include "core/dynamics/SmallCholesky.hpp"

#include <cmath>
#include <memory>
#include <utility>

namespace payload {

struct DynamicsWorkspace::Impl {
  explicit Impl(std::shared_ptr<const DynamicsModel> shared)
      : model(std::move(shared)),
        n(model->dof()),
        data(*model),
        llt(n),
        bias(n),
        zero(Eigen::VectorXd::Zero(n)),
        mu(n),
        rhs(n),
        dtau_dX(n, 2 * n),
        dqdd_dX(n, 2 * n),
        dDmu_dX(n, 2 * n),
        H(2 * n, 2 * n),
        engine(DerivativeEngine::create(*model)),
        adjoint(n) {
    for (Key* key : {&massKey, &biasKey}) {
      key->q.resize(n);
      key->qd.resize(n);
    }
  }

  std::shared_ptr<const DynamicsModel> model;  // shared, never changed
  int n;
  DynamicsData<double> data;
  SmallCholesky llt;  // of D(q)
  Eigen::VectorXd bias;             // C + G, N·m
  Eigen::VectorXd zero;
  Eigen::VectorXd mu;  // D⁻¹ λ2
  Eigen::VectorXd rhs;
  Eigen::MatrixXd dtau_dX;  // ∂τ/∂[q; q̇] at fixed q̈
  Eigen::MatrixXd dqdd_dX;  // ∂q̈/∂[q; q̇] at fixed U
  Eigen::MatrixXd dDmu_dX;  // ∂(D(q) μ)/∂[q; q̇], μ fixed
  Eigen::MatrixXd H;        // 2n×2n
  std::unique_ptr<DerivativeEngine> engine;
  RneaAdjointData adjoint;  // scratch of costateGradient's reverse sweep

  // The arguments llt and bias were last computed for: a call with the same q, q̇ and mp
  // (bit for bit) reuses them, so a control law followed by the costate terms at the same
  // state factors D(q) once. (The model and its gravity never change.)
  struct Key {
    bool valid = false;
    Eigen::VectorXd q, qd;
    double mp = std::nan("");
    bool matches(const Eigen::VectorXd& q_, const Eigen::VectorXd* qd_, double mp_) const {
      if (!valid || !(mp == mp_) || q.size() != q_.size() || !equal(q, q_)) return false;
      return !qd_ || (qd.size() == qd_->size() && equal(qd, *qd_));
    }
    void set(const Eigen::VectorXd& q_, const Eigen::VectorXd* qd_, double mp_) {
      valid = true;
      q = q_;  // sized n at construction: no allocation
      if (qd_) qd = *qd_;
      mp = mp_;
    }
    // a == b entry by entry (sizes equal), as Eigen's ==, by a plain loop.
    static bool equal(const Eigen::VectorXd& a, const Eigen::VectorXd& b) {
      for (Eigen::Index i = 0; i < a.size(); ++i)
        if (!(a(i) == b(i))) return false;
      return true;
    }
  };
  Key massKey, biasKey;
};

}  // namespace payload
