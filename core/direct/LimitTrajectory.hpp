#pragma once

// The direct solution at mp_limit as a Trajectory, like any indirect solution (so the CSV
// writer and the plots take it unchanged). Hermite–Simpson's own interpolants
// (HsInterpolant.hpp): on each interval [t_k, t_k + h_k] the states are the C¹ cubic Hermite
// polynomials through the node values with slopes f = [q̇; q̈] (they pass through the
// midpoint values, by the Hermite defect), the torques the quadratic through U at the
// node, midpoint and next node — not clipped to U±: the defects hold the dynamics under
// exactly this torque, so it is the one that replays (LimitReplay.hpp). Where a motor
// switches between U+ and U− inside an interval the quadratic passes beyond the bound between
// collocation points; the bounds hold at the points.
//
// Costates: the direct problem minimises −mp (kg) subject to the collocation defects; with
// IPOPT's Lagrangian −mp + νᵀg and the Simpson defect x_b − x_a − h/6 (f_a + 4 f_m + f_b)
// ≈ ∫(ẋ − f) dt over the interval, ν_k is (minus) the costate of the continuous problem
// near the interval's midpoint — no 1/h factor, because the defect is already an integral.
// LimitResult::lambda holds λ = −ν at t_k + h_k/2; here it is interpolated linearly between
// midpoints and extrapolated linearly to 0 and tf. These are the costates of the
// maximum-payload problem itself (units kg per state unit), not of the paper's cost
// (Eq. 7–9): they satisfy the mp condition ∫ λ2ᵀ ∂q̈/∂mp dt = 1 and keep H = λᵀf constant
// (tests/core/direct), and are NaN when IPOPT returned no multipliers.

#include "core/direct/DirectLimit.hpp"
#include "core/direct/HsInterpolant.hpp"
#include "core/ocp/OcpResult.hpp"

#include <memory>

namespace payload::direct {

// The model the transcription used (gravity scaled by problem.gravityScale).
std::shared_ptr<const RobotModel> limitModel(const OptimalControlProblem& problem);
// The limit's motion as Hermite–Simpson interpolants (q̈ at the points by forward dynamics
// at mp_limit). Throws std::invalid_argument when `limit` holds no mesh.
HsInterpolant limitMotion(const OptimalControlProblem& problem, const LimitResult& limit);

// Times fine enough for the torque's piecewise quadratic: `uniform` ≥ 2 uniform times on
// [0, tf] and, of every mesh interval, its node and kSamplesPerInterval − 1 equally spaced
// inner times (midpoint and quarter points among them), sorted, s. Linear interpolation
// between them is within (h/16)²/8 · |Ü| of the quadratic: where a motor switches from U+ to
// U− inside one interval (|Ü| ≈ 16·K1/h²) that is K1/128.
constexpr int kSamplesPerInterval = 16;
Eigen::VectorXd limitSampleTimes(const LimitResult& limit, int uniform);

// At the given increasing times in [0, tf] (s).
Trajectory sampleLimitTrajectory(const OptimalControlProblem& problem, const LimitResult& limit,
                                 const Eigen::VectorXd& times);

// `samples` ≥ 2 uniform times on [0, tf]; empty Trajectory when `limit` holds no mesh.
// Fields: t, q, qd, U, Uplus/Uminus (Eq. 24 at q̇), lambda (as above), payload (FK),
// H = λᵀ [q̇; q̈] (the direct problem's Hamiltonian), saturated (U within 1e-6·K1 of a bound);
// switching is NaN (the direct method has no switching function).
Trajectory sampleLimitTrajectory(const OptimalControlProblem& problem, const LimitResult& limit,
                                 int samples = 201);

}  // namespace payload::direct
