#pragma once

// The optimal-control problem of the seed paper for one arm, one task and one payload,
// in SI units (rad, rad/s, s, N·m, kg):
//   minimise ½‖ep(tf)‖²_Wp + ½‖ev(tf)‖²_Wv + ∫ ½‖X1‖²_W1 + ½‖X2‖²_W2 + ½‖U‖²_R dt   (Eq. 7–9)
//   subject to Ẋ1 = X2, Ẋ2 = N(X1, X2) + Z(X1) U                                   (Eq. 3–6)
//   X(0), X(tf) fixed                                                              (Eq. 25)
//   U− ≤ U ≤ U+, U± = ±K1 − K2 X2, K1 = τs, K2 = τs/ωm                             (Eq. 11, 24)

#include "core/model/JointConstraints.hpp"
#include "core/model/RobotModel.hpp"
#include "core/ocp/Formulation.hpp"

#include <Eigen/Core>

#include <memory>

namespace payload {

struct OptimalControlProblem {
  std::shared_ptr<const RobotModel> model;
  Eigen::VectorXd stallTorque;  // τs per joint, N·m (or N)
  Eigen::VectorXd noLoadSpeed;  // ωm per joint, rad/s (or m/s)
  Eigen::VectorXd q0, qf;       // rad (m), X1(0) and X1(tf)
  Eigen::VectorXd qd0, qdf;     // rad/s (m/s), X2(0) and X2(tf)
  double tf = 1.0;              // s
  Eigen::MatrixXd W1, W2, R, Wp, Wv;
  double mp = 0.0;  // kg
  CostateFormulation costates = CostateFormulation::Paper;
  // Continuation on the motor limits: τs·torqueScale and ωm·speedScale (1 = the real motors).
  double torqueScale = 1.0;
  double speedScale = 1.0;
  // Continuation on gravity: the model's gravity times gravityScale (1 = as loaded).
  double gravityScale = 1.0;
  // The URDF limits enforced beyond the paper (project keys constraints.*): the direct
  // method bounds q, q̇ and U; the indirect method bounds U (the control law) and reports
  // position and speed (core/ocp/JointLimits.hpp, docs/solvers.md).
  JointConstraints constraints;

  int dof() const { return static_cast<int>(q0.size()); }
  // K1 = τs·torqueScale and K2 = K1/(ωm·speedScale) (Eq. 24).
  Eigen::VectorXd K1() const { return stallTorque * torqueScale; }
  Eigen::VectorXd K2() const { return (stallTorque * torqueScale).cwiseQuotient(noLoadSpeed * speedScale); }
};

// The problem a project file describes: core/io/ProjectProblem.hpp.

}  // namespace payload
