#pragma once

// Mechanical energy of the arm with its payload, for checks of integrated motions.

#include "core/dynamics/DynamicsWorkspace.hpp"

#include <Eigen/Core>

namespace payload {

// ½ q̇ᵀ D(q) q̇, J.
double kineticEnergy(DynamicsWorkspace& ws, const Eigen::VectorXd& q,
                     const Eigen::VectorXd& qd, double mp);
// −Σ m_i gᵀ c_i over the bodies and the payload point (c_i: centre of mass, world), J;
// zero when every centre of mass is at the world origin.
double potentialEnergy(DynamicsWorkspace& ws, const Eigen::VectorXd& q, double mp);

}  // namespace payload
