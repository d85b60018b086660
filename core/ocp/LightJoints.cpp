#include "core/ocp/LightJoints.hpp"

#include "core/dynamics/DynamicsWorkspace.hpp"
#include "core/dynamics/ForwardDynamics.hpp"
#include "core/model/RobotModel.hpp"
#include "core/ocp/OptimalControlProblem.hpp"

#include <cstdio>

namespace payload {

std::string lightJointNote(const OptimalControlProblem& p) {
  const int n = p.dof();
  if (!p.model || n == 0 || p.model->dof() != n) return {};
  DynamicsWorkspace workspace(*p.model);
  Eigen::MatrixXd D(n, n);
  int lightest = -1;
  double smallest = kLightInertia;  // kg·m²
  for (const Eigen::VectorXd* q : {&p.q0, &p.qf}) {
    massMatrix(workspace, *q, p.mp, D);
    for (int i = 0; i < n; ++i) {
      if (p.model->joints[i].armature > 0.0) continue;
      if (D(i, i) < smallest) {
        smallest = D(i, i);
        lightest = i;
      }
    }
  }
  if (lightest < 0) return {};
  const Joint& j = p.model->joints[lightest];
  const bool prismatic = j.type == JointType::Prismatic;
  char text[500];
  std::snprintf(
      text, sizeof text,
      "joint '%s' moves only %.2g %s and the model gives it no rotor inertia: below %g %s the costate "
      "equations are too stiff for the indirect method (docs/solvers.md, \"Light joints\"); set the drive's "
      "reflected inertia, motors.%s.rotorInertia (G^2*Jm)",
      j.name.c_str(), smallest, prismatic ? "kg" : "kg*m^2", kLightInertia, prismatic ? "kg" : "kg*m^2",
      j.name.c_str());
  return text;
}

}  // namespace payload
