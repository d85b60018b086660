#pragma once

// The direct solution at mp_limit as a Trajectory on a uniform time grid, like any indirect
// solution (so the CSV writer and the plots take it unchanged). Hermite–Simpson's own
// interpolants: on each interval [t_k, t_k + h] the states are the C¹ cubic Hermite
// polynomials through the node values with slopes f = [q̇; q̈] (they pass through the
// midpoint values, by the Hermite defect), the torques the quadratic through U at the
// node, midpoint and next node.
//
// Costates: the direct problem minimises −mp (kg) subject to the collocation defects; with
// IPOPT's Lagrangian −mp + νᵀg and the Simpson defect x_b − x_a − h/6 (f_a + 4 f_m + f_b)
// ≈ ∫(ẋ − f) dt over the interval, ν_k is (minus) the costate of the continuous problem
// near the interval's midpoint — no 1/h factor, because the defect is already an integral.
// LimitResult::lambda holds λ = −ν at t_k + h/2; here it is interpolated linearly between
// midpoints and extrapolated linearly to 0 and tf. These are the costates of the
// maximum-payload problem itself (units kg per state unit), not of the paper's cost
// (Eq. 7–9): they satisfy the mp condition ∫ λ2ᵀ ∂q̈/∂mp dt = 1 and keep H = λᵀf constant
// (tests/core/direct), and are NaN when IPOPT returned no multipliers.

#include "core/direct/DirectLimit.hpp"
#include "core/ocp/OcpResult.hpp"

namespace payload::direct {

// `samples` ≥ 2 uniform times on [0, tf]; empty Trajectory when `limit` holds no mesh.
// Fields: t, q, qd, U, Uplus/Uminus (Eq. 24 at q̇), lambda (as above), payload (FK),
// H = λᵀ [q̇; q̈] (the direct problem's Hamiltonian), saturated (U within 1e-6·K1 of a bound);
// switching is NaN (the direct method has no switching function).
Trajectory sampleLimitTrajectory(const OptimalControlProblem& problem, const LimitResult& limit,
                                 int samples = 201);

}  // namespace payload::direct
