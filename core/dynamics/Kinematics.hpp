#pragma once

// Forward kinematics of the serial chain (every body frame, the payload point) and the
// Jacobian of the payload point. T_i = T_{i−1} · placement_i · motion_i(q_i).

#include "core/dynamics/DynamicsData.hpp"

#include <Eigen/Geometry>

namespace payload {

// Fills data.Rrel/prel (parent ← body i), data.Rworld/pworld (world ← body i) and
// data.payloadPosition (m, world). q: rad or m.
template <class Scalar>
void forwardKinematics(const DynamicsModel& model, DynamicsData<Scalar>& data, const VectorX<Scalar>& q);

// Body i's frame in the world after forwardKinematics.
Eigen::Isometry3d bodyFrame(const DynamicsData<double>& data, int i);

// Linear-velocity Jacobian of the payload point, world frame (3×n): ṗ = J q̇. Runs
// forwardKinematics itself. J must be 3×n already (it is not resized).
void payloadJacobian(const DynamicsModel& model, DynamicsData<double>& data, const Eigen::VectorXd& q,
                     Eigen::Matrix3Xd& J);

extern template void forwardKinematics<double>(const DynamicsModel&, DynamicsData<double>&,
                                               const Eigen::VectorXd&);

}  // namespace payload
