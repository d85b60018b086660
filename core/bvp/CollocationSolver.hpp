#pragma once

// A bvp4c-class solver (Kierzenka & Shampine, ACM TOMS 27(3), 2001): three-point Lobatto
// IIIa (Simpson) collocation with the C¹ cubic interpolant, fourth order; control of the
// interpolant's residual by five-point Lobatto quadrature; node insertion and removal;
// damped Newton on the whole sparse collocation system with the problem's exact
// Jacobian. Every loop is capped, and the cancellation flag is read at every Newton step.

#include "core/bvp/BvpSolution.hpp"
#include "core/bvp/SolveLimits.hpp"

#include <Eigen/Core>

#include <atomic>
#include <functional>

namespace payload::bvp {

class BvpProblem;

// tol, absTol, maxNewtonIterations (total over all meshes), timeCap and cancel:
// NewtonLimits (SolveLimits.hpp).
struct CollocationOptions : NewtonLimits {
  int nodeCap = 2000;  // node cap: fail fast when refinement runs away
  int maxNewtonPerMesh = 40;
  int maxMeshIterations = 40;
  int maxFailedMeshes = 2;  // consecutive meshes on which Newton fails before giving up
  // Meshes on which three quiet intervals may still be merged into two; later meshes only
  // split. Where a switch of a saturated control moves from mesh to mesh, splitting there and
  // merging elsewhere can keep the mesh the same size until maxMeshIterations (seen on a
  // six-joint arm: 190 nodes for 30 meshes; split only, it converged on the next mesh).
  int mergeMeshes = 12;
  // Threads evaluating f at the nodes, midpoints and residual-check points (1: serial).
  // Needs a problem that clone()s; the numbers are the serial ones bit for bit.
  int threads = 1;
  std::function<void(const BvpProgress&)> progress;
};

// Solves from the initial mesh t (increasing, ≥ 2 points) and guess y (d × t.size()).
BvpSolution solveCollocation(BvpProblem& problem, const Eigen::VectorXd& t, const Eigen::MatrixXd& y,
                             const CollocationOptions& options = {});

}  // namespace payload::bvp
