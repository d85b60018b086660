#include "core/dynamics/Energy.hpp"

#include "core/dynamics/Crba.hpp"
#include "core/dynamics/Kinematics.hpp"

#include <stdexcept>

namespace payload {

double kineticEnergy(DynamicsWorkspace& ws, const Eigen::VectorXd& q,
                     const Eigen::VectorXd& qd, double mp) {
  if (qd.size() != ws.dof()) throw std::invalid_argument("kineticEnergy: qd has the wrong size");
  crba(ws.model(), ws.data(), q, mp);
  return 0.5 * qd.dot(ws.data().D * qd);
}

double potentialEnergy(DynamicsWorkspace& ws, const Eigen::VectorXd& q, double mp) {
  const DynamicsModel& model = ws.model();
  DynamicsData<double>& data = ws.data();
  forwardKinematics(model, data, q);
  double V = 0.0;  // J
  for (int i = 0; i < data.dof(); ++i) {
    const auto k = static_cast<std::size_t>(i);
    const double m = model.chain.bodies[k].m;
    const Eigen::Vector3d c = data.pworld[k] + data.Rworld[k] * model.com[k];
    V -= m * model.gravity.dot(c);
  }
  V -= mp * model.gravity.dot(data.payloadPosition);
  return V;
}

}  // namespace payload
