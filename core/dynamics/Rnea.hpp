#pragma once

// Inverse dynamics by the recursive Newton–Euler algorithm:
// τ = D(q) q̈ + C(q, q̇) + G(q) (the seed paper's Eq. 1 read as U = τ).

#include "core/dynamics/DynamicsData.hpp"

namespace payload {

// τ (N·m or N) into data.tau for the chain with the payload point mass mp (kg) on the tip
// body, under the gravity vector `gravity` (m/s², world). Also fills data.Rrel/prel and the
// per-body velocities, accelerations, forces and moments (body frames); for a planar chain
// (DynamicsModel::planar) their in-plane counterparts in data.plane instead.
template <class Scalar>
void rnea(const DynamicsModel& model, DynamicsData<Scalar>& data, const VectorX<Scalar>& q,
          const VectorX<Scalar>& qd, const VectorX<Scalar>& qdd, double mp, const Eigen::Vector3d& gravity);

// Same, under model.gravity.
template <class Scalar>
void rnea(const DynamicsModel& model, DynamicsData<Scalar>& data, const VectorX<Scalar>& q,
          const VectorX<Scalar>& qd, const VectorX<Scalar>& qdd, double mp) {
  rnea(model, data, q, qd, qdd, mp, model.gravity);
}

extern template void rnea<double>(const DynamicsModel&, DynamicsData<double>&, const Eigen::VectorXd&,
                                  const Eigen::VectorXd&, const Eigen::VectorXd&, double,
                                  const Eigen::Vector3d&);

}  // namespace payload
