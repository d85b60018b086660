#pragma once

// Cancellation and the wall-time cap inside a Newton step: on a fine mesh one step
// evaluates f (and its Jacobian) thousands of times and can take seconds, far longer than
// the 50 ms a cancel may take. PollingProblem forwards to the problem and, before each
// evaluation, reads the cancel flag (a relaxed load) and, every 32 evaluations, the clock;
// when either says stop it throws StopRequested, which solveCollocation catches and turns
// into a Cancelled or TimeCap solution. Boundary conditions are cheap and not polled.

#include "core/bvp/BvpProblem.hpp"
#include "core/bvp/BvpSolution.hpp"

#include <atomic>
#include <chrono>

namespace payload::bvp {

struct StopRequested {
  BvpStatus status;  // Cancelled or TimeCap
};

class PollingProblem : public BvpProblem {
 public:
  PollingProblem(BvpProblem& inner, const std::atomic<bool>* cancel,
                 std::chrono::steady_clock::time_point deadline)
      : inner_(inner), cancel_(cancel), deadline_(deadline) {}

  int dimension() const override { return inner_.dimension(); }
  void evaluate(double t, const Eigen::VectorXd& y, Eigen::VectorXd& f, Eigen::MatrixXd* J) override {
    if (cancel_ && cancel_->load(std::memory_order_relaxed)) throw StopRequested{BvpStatus::Cancelled};
    if ((++calls_ & 31) == 0 && std::chrono::steady_clock::now() > deadline_)
      throw StopRequested{BvpStatus::TimeCap};
    inner_.evaluate(t, y, f, J);
  }
  void boundary(const Eigen::VectorXd& ya, const Eigen::VectorXd& yb, Eigen::VectorXd& g,
                Eigen::MatrixXd* dg_dya, Eigen::MatrixXd* dg_dyb) override {
    inner_.boundary(ya, yb, g, dg_dya, dg_dyb);
  }

 private:
  BvpProblem& inner_;
  const std::atomic<bool>* cancel_;
  std::chrono::steady_clock::time_point deadline_;
  unsigned calls_ = 0;
};

}  // namespace payload::bvp
