#pragma once

// What every BVP solver shares: the tolerances and caps it honours between Newton steps
// (NewtonLimits, the base of CollocationOptions and ShootingOptions) and the progress report
// it gives after each step (BvpProgress).

#include "core/bvp/BvpSolution.hpp"

#include <Eigen/Core>

#include <atomic>
#include <chrono>

namespace payload::bvp {

struct NewtonLimits {
  double tol = 1e-3;              // residual tolerance, relative (bvp4c's RelTol)
  double absTol = 1e-6;           // residual threshold, absolute
  int maxNewtonIterations = 150;  // total over all meshes (collocation) or of the solve (shooting)
  double timeCap = 60.0;         // wall-time cap, s
  const std::atomic<bool>* cancel = nullptr;
};

struct BvpProgress {
  int meshIteration = 0;      // collocation: 0 on the first mesh; shooting: 0
  int newtonIteration = 0;    // Newton steps so far
  double correction = 0.0;    // scaled size of the last Newton correction
  double maxResidual = -1.0;  // largest residual (collocation: interval residual of the last mesh
                              // check; shooting: scaled matching/boundary defect), −1 before one
  int nodes = 0;              // collocation: mesh nodes; shooting: segment nodes M + 1
  const Eigen::VectorXd* t = nullptr;  // the nodes, s
  const Eigen::MatrixXd* y = nullptr;  // current iterate at the nodes, d × nodes
};

// Cancelled, TimeCap or IterationCap when the solve must stop now; Converged when it may go on.
inline BvpStatus checkLimits(const NewtonLimits& limits, std::chrono::steady_clock::time_point start,
                             int newtonIterations) {
  if (limits.cancel && limits.cancel->load(std::memory_order_relaxed)) return BvpStatus::Cancelled;
  if (std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count() > limits.timeCap) {
    return BvpStatus::TimeCap;
  }
  if (newtonIterations >= limits.maxNewtonIterations) return BvpStatus::IterationCap;
  return BvpStatus::Converged;
}

}  // namespace payload::bvp
