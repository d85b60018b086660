#include "core/dynamics/RneaAdjoint.hpp"

#include "core/dynamics/RneaAdjoint.hxx"

#include "core/dynamics/Rnea.hpp"

#include <cmath>
#include <stdexcept>

namespace payload {

namespace {

void checkSizes(const DynamicsData<double>& data, const RneaAdjointData& adj, const Eigen::VectorXd& q,
                const Eigen::VectorXd& qd, const Eigen::VectorXd& qdd) {
  const int n = data.dof();
  if (q.size() != n || qd.size() != n || qdd.size() != n || static_cast<int>(adj.forceBar.size()) != n)
    throw std::invalid_argument(
        "rnea adjoint: q, qd, qdd and the adjoint data must have one entry per joint");
}

}  // namespace

double rneaGradient(const DynamicsModel& model, DynamicsData<double>& data, RneaAdjointData& adj,
                    const Eigen::VectorXd& q, const Eigen::VectorXd& qd, const Eigen::VectorXd& qdd,
                    double mp, const Eigen::Vector3d& gravity, const Eigen::VectorXd& mu,
                    Eigen::VectorXd& grad) {
  checkSizes(data, adj, q, qd, qdd);
  const int n = data.dof();
  if (mu.size() != n) throw std::invalid_argument("rneaGradient: mu must have one entry per joint");
  rnea<double>(model, data, q, qd, qdd, mp, gravity);
  if (grad.size() != 2 * n) grad.resize(2 * n);
  adjoint::prepare(model, data, adj, qd, mp, gravity);
  adjoint::sweep(model, data, adj, mu, grad);
  return mu.dot(data.tau);
}

void rneaJacobianReverse(const DynamicsModel& model, DynamicsData<double>& data, RneaAdjointData& adj,
                         const Eigen::VectorXd& q, const Eigen::VectorXd& qd, const Eigen::VectorXd& qdd,
                         double mp, const Eigen::Vector3d& gravity, Eigen::MatrixXd& dtau_dX) {
  checkSizes(data, adj, q, qd, qdd);
  const int n = data.dof();
  rnea<double>(model, data, q, qd, qdd, mp, gravity);
  if (dtau_dX.rows() != n || dtau_dX.cols() != 2 * n) dtau_dX.resize(n, 2 * n);
  adjoint::prepare(model, data, adj, qd, mp, gravity);
  Eigen::VectorXd& unit = adj.unit;
  for (int i = 0; i < n; ++i) {
    unit.setZero();
    unit(i) = 1.0;  // row i: the gradient of τ_i
    adjoint::sweep(model, data, adj, unit, dtau_dX.row(i).transpose());
  }
}

}  // namespace payload
