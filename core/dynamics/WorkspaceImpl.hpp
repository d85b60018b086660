#pragma once

// Internal to core/dynamics: the contents of a DynamicsWorkspace.

#include "core/dynamics/DerivativeEngine.hpp"
#include "core/dynamics/DynamicsWorkspace.hpp"

#include <Eigen/Cholesky>

namespace payload {

struct DynamicsWorkspace::Impl {
  explicit Impl(const RobotModel& model)
      : n(model.dof()),
        data(model),
        llt(n),
        bias(n),
        zero(Eigen::VectorXd::Zero(n)),
        mu(n),
        rhs(n),
        dtau_dX(n, 2 * n),
        dqdd_dX(n, 2 * n),
        dDmu_dX(n, 2 * n),
        H(2 * n, 2 * n),
        engine(DerivativeEngine::create(model)) {}

  int n;
  DynamicsData<double> data;
  Eigen::LLT<Eigen::MatrixXd> llt;  // of D(q)
  Eigen::VectorXd bias;             // C + G, N·m
  Eigen::VectorXd zero;
  Eigen::VectorXd mu;  // D⁻¹ λ2
  Eigen::VectorXd rhs;
  Eigen::MatrixXd dtau_dX;  // ∂τ/∂[q; q̇] at fixed q̈
  Eigen::MatrixXd dqdd_dX;  // ∂q̈/∂[q; q̇] at fixed U
  Eigen::MatrixXd dDmu_dX;  // ∂(D(q) μ)/∂[q; q̇], μ fixed
  Eigen::MatrixXd H;        // 2n×2n
  std::unique_ptr<DerivativeEngine> engine;
};

}  // namespace payload
