#pragma once

// Mesh refinement of the Hermite–Simpson transcription on an error estimate (Betts, "Practical
// Methods for Optimal Control", §4.7: the local error of an interval is the integral of the
// dynamics residual along the method's own interpolants, r = ẋ̃ − f(x̃, ũ), which collocation
// makes zero at the node, midpoint and next node but not between).
//
// Per interval k of width h_k, r at σ = ¼ and ¾, and ∫|r_i| dt by the five-point composite
// Simpson rule, h_k/12 (|r_0| + 4|r_¼| + 2|r_½| + 4|r_¾| + |r_1|) = h_k/3 (|r_¼| + |r_¾|)
// (r_0 = r_½ = r_1 = 0): the difference between Simpson's rule on the half intervals and the
// rule the defects use. Weighted by the costate estimate λ_k = −ν_k (kg per rad and per rad/s,
// the sensitivity of mp_limit to a defect of interval k) it is a payload error in kg:
//   ε_k = Σ_i |λ_ik| ∫_k |r_i| dt,
// an upper estimate of how far the interval's discretisation moves mp_limit.
//
// Private to core/direct (it includes the NLP's header).

#include "core/direct/HermiteSimpsonNlp.hpp"
#include "core/direct/HsInterpolant.hpp"

#include <Eigen/Core>

#include <vector>

namespace payload {
struct RobotModel;
}

namespace payload::direct {

// ε_k (kg) for every interval; `lambda` 2n × N (NaN entries count as zero weight).
Eigen::VectorXd payloadErrorPerInterval(const RobotModel& model, double mp, const HsInterpolant& motion,
                                        const Eigen::MatrixXd& lambda);

// The mesh with every interval k for which split[k] holds halved (nodes: N+1 times, s).
Eigen::VectorXd splitIntervals(const Eigen::VectorXd& nodes, const std::vector<bool>& split);

// The start on the mesh `newNodes`: [q; q̇; U] at its collocation points, from the
// interpolants of the solution on the old mesh (3n × (2N'+1)).
Eigen::MatrixXd pointsOnMesh(const HsInterpolant& motion, const Eigen::VectorXd& newNodes);

// IPOPT's multipliers of the old mesh carried to the new one (n joints). The defect
// multipliers of a Simpson row are costates (no h factor: the defect is an integral), copied
// to both halves of a split interval; those of a Hermite row scale with h (h_new/h_old). The
// multipliers of the point-wise bounds (variable bounds z_L, z_U and the motor bounds
// U + K2 q̇) scale with the point's Simpson weight: their densities z_j / w_j are carried,
// at a new quarter point the mean of its two old neighbours'.
NlpMultipliers transferMultipliers(const NlpMultipliers& old, const Eigen::VectorXd& oldNodes,
                                   const Eigen::VectorXd& newNodes, int n);

}  // namespace payload::direct
