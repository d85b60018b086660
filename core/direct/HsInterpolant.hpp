#pragma once

// The motion a Hermite–Simpson solution stands for between its collocation points, on any
// mesh t_0 = 0 < … < t_N = tf (points t_2k = t_k, t_2k+1 = t_k + h_k/2, t_2N = tf):
//   q(t), q̇(t): the C¹ cubic Hermite polynomials through the node values with slopes q̇ and
//     q̈ at the nodes (the Hermite defect makes them pass through the midpoint values);
//   U(t): the quadratic through U at the node, the midpoint and the next node (continuous at
//     the nodes, its slope jumps there). Simpson's rule integrates f along exactly these.
// Not clipped to U±: that is the torque whose dynamics the defects hold.

#include <Eigen/Core>

namespace payload::direct {

class HsInterpolant {
 public:
  // t: the 2N+1 collocation times (s); q, qd, U, qdd: n × (2N+1) (rad, rad/s, N·m, rad/s²).
  HsInterpolant(Eigen::VectorXd t, Eigen::MatrixXd q, Eigen::MatrixXd qd, Eigen::MatrixXd U,
                Eigen::MatrixXd qdd);

  int intervals() const { return static_cast<int>(t_.size() - 1) / 2; }
  double node(int k) const { return t_(2 * k); }                   // s
  double width(int k) const { return t_(2 * k + 2) - t_(2 * k); }  // s
  // The interval holding t (the last one at tf; clamped outside [0, tf]).
  int intervalAt(double t) const;

  struct Sample {
    Eigen::VectorXd q, qd, U;  // rad, rad/s, N·m
    Eigen::VectorXd dq, dqd;   // d/dt of the q and q̇ polynomials: rad/s, rad/s²
  };
  // At σ ∈ [0, 1] of interval k (t = t_k + σ h_k).
  void evaluate(int k, double sigma, Sample& out) const;
  void evaluateAt(double t, Sample& out) const;

 private:
  Eigen::VectorXd t_;
  Eigen::MatrixXd q_, qd_, U_, qdd_;
};

}  // namespace payload::direct
