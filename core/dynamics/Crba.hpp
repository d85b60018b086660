#pragma once

// Joint-space mass matrix D(q) by the composite-rigid-body algorithm.

#include "core/dynamics/DynamicsData.hpp"

namespace payload {

// D(q) (kg·m², kg·m or kg by joint types) into data.D (full, symmetric), with the payload
// point mass mp (kg) on the tip body. Also fills data.Rrel/prel and the composite bodies
// (data.plane's for a planar chain, DynamicsModel::planar).
template <class Scalar>
void crba(const DynamicsModel& model, DynamicsData<Scalar>& data, const VectorX<Scalar>& q, double mp);

extern template void crba<double>(const DynamicsModel&, DynamicsData<double>&, const Eigen::VectorXd&, double);

}  // namespace payload
