#pragma once

// Multiple shooting: the interval is cut at nodes τ0 < … < τM; the unknowns are the states
// s_k = y(τ_k); CVODES integrates each segment with forward sensitivities, giving its end
// value φ_k(s_k) and transition matrix G_k = ∂φ_k/∂s_k exactly (see ShootingIntegrator);
// damped Newton solves the matching and boundary conditions
//   φ_k(s_k) − s_{k+1} = 0 (k < M),   g(s_0, s_M) = 0
// on the block-bidiagonal system (dense LU). Mirrors solveCollocation: the same status,
// statistics, caps, cancellation and BvpSolution (dense output on the recorded CVODES
// points, switches included, with the problem's slopes for the Hermite interpolant).

#include "core/bvp/BvpSolution.hpp"
#include "core/bvp/ShootingIntegrator.hpp"
#include "core/bvp/SolveLimits.hpp"

#include <Eigen/Core>

#include <atomic>
#include <functional>

namespace payload::bvp {

class BvpProblem;

// NewtonLimits (SolveLimits.hpp): tol, the BVP tolerance (Newton stops when its scaled
// correction is below tol/10); absTol, the floor of the componentwise scales; the Newton
// cap (50 here), timeCap and cancel.
struct ShootingOptions : NewtonLimits {
  ShootingOptions() { maxNewtonIterations = 50; }
  // CVODES rtol = tol · this (atol = rtol · each component's scale). 1e-2 is not
  // enough on the paper's case: the state–costate system amplifies the local errors
  // (docs/solvers.md has the figures).
  double integratorTolFactor = 1e-4;
  int segments = 20;          // M
  bool nodesFromMesh = true;  // take the nodes from the guess's mesh points (warm starts) when it has ≥ M + 1
  // Sensitivities in CVODES' error test: exact transition matrices across the switches
  // (off: fewer steps, Newton on slightly inexact G_k).
  bool sensitivityErrorControl = true;
  long maxStepsPerSegment = 20000;
  int maxSwitchesPerSegment = 200;
  int outputPointsPerSegment = 20;  // dense output: at least this many recorded points per segment
  // Optional switching functions (kinks of f): CVODES stops and restarts at their roots.
  SwitchingFunction switching;
  int switchingCount = 0;
  std::function<void(const BvpProgress&)> progress;  // nodes: M + 1
};

// Solves from the guess (t increasing, ≥ 2 points; y d × t.size()); values between guess
// points are interpolated linearly.
BvpSolution solveShooting(BvpProblem& problem, const Eigen::VectorXd& t, const Eigen::MatrixXd& y,
                          const ShootingOptions& options = {});

}  // namespace payload::bvp
