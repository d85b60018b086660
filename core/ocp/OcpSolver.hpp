#pragma once

// Solving one optimal-control problem, never from a user-supplied guess:
//  1. warm: from a previous solution (any problem of the same arm), when one is given;
//  2. cold: from the smooth path between the endpoints with zero costates;
//  3. continuation: with the motor limits loosened until inactive (τs ×100, ωm ×180; and
//     gravity off if that is not enough), then tightened geometrically to the real motors,
//     each step warm-started; failing that, the payload carried up from zero;
//  4. direct-seeded, when OcpSolveOptions::seed is set: a start made outside the indirect
//     method (core/direct's direct transcription of the same problem: states from the NLP,
//     costates from its defect multipliers), refined by the BVP solver.
// The first that converges is returned; when all fail, the last attempt's result.

#include "core/ocp/OcpResult.hpp"
#include "core/ocp/SolveSettings.hpp"

#include <atomic>
#include <functional>
#include <memory>
#include <string>

namespace payload {

struct OcpProgress {
  std::string stage;         // "warm", "cold", "continuation", or a caller's stage
  int continuationStep = 0;  // accepted steps so far
  double parameter = 0.0;    // continuation parameter, 0 → 1
  int newtonIteration = 0;   // within the current BVP solve
  double correction = 0.0;   // scaled Newton correction
  double residual = -1.0;    // largest interval residual of the last mesh check
  int nodes = 0;
  const Eigen::VectorXd* t = nullptr;  // current mesh and iterate (scaled costates); valid
  const Eigen::MatrixXd* y = nullptr;  // only during the callback
};

// A start for the BVP from outside the indirect method. core/ocp does not depend on
// core/direct (the direct method sits above it), so the caller sets it:
// direct::useDirectSeed (core/direct/DirectSeed.hpp).
struct Seed {
  enum class Outcome {
    Made,        // `start` holds a mesh and y = [q; q̇; ν1; ν2] (ν = λ/ρ) for the problem
    Infeasible,  // the seeding method found no feasible motion for the problem
    Failed,      // it stopped without a start and without showing infeasibility
  };
  Outcome outcome = Outcome::Failed;
  OcpResult start;  // bvp.t, bvp.y, costateScale, problem
  std::string message;
};
// problem: what to seed; near: a solution of a neighbouring problem of the same arm (or
// null), a start for the seeding method; timeCap_s: its budget; cancel: to be honoured.
using SeedProvider = std::function<Seed(const OptimalControlProblem& problem, const OcpResult* near,
                                        double timeCap_s, const std::atomic<bool>* cancel)>;

// The settings of core/ocp/SolveSettings.hpp and what only the caller supplies.
struct OcpSolveOptions : OcpSolveSettings {
  bool coldAfterWarm = true;      // try a cold start when a warm one fails
  int maxFailedMeshes = 2;        // collocation: meshes in a row on which Newton may fail
  // collocation: merge quiet intervals on every mesh, not only the first
  // bvp::CollocationOptions::mergeMeshes (the search's fail-fast attempts)
  bool mergeEveryMesh = false;
  int maxContinuationSteps = 200;
  const std::atomic<bool>* cancel = nullptr;
  std::function<void(const OcpProgress&)> progress;
  SeedProvider seed;  // the last attempt of solveOcp when set (stage "direct")
};

OcpResult solveOcp(const OptimalControlProblem& problem, const OcpSolveOptions& options,
                   const OcpResult* warm = nullptr);

// The direct-seeded attempt alone (options.seed must be set; `near` is handed to it):
// stage "direct". Without a start from the seed, a failed result (bvp.status BadInput)
// whose directSeed and directSeedMessage say why.
OcpResult solveSeeded(const OptimalControlProblem& problem, const OcpSolveOptions& options,
                      const OcpResult* near = nullptr);

// Carries a solved problem `from` to `target` (same arm): warm start first; if that
// fails, a continuation on θ ∈ [0, 1] over the blend (1 − θ)·from + θ·target of every
// numeric setting (weights, endpoints, tf, mp, motor scales) with adaptive steps.
OcpResult solveFrom(const OcpResult& from, const OptimalControlProblem& target,
                    const OcpSolveOptions& options);

// "" when every number of the problem is finite (model masses, centres of mass, inertias,
// joint placements and axes, gravity; motors, endpoints, tf, weights, mp, scales); else
// what is not, e.g. "non-finite value in the problem: mass of link 'link2' (body 2)".
// solveOcp and solveFrom end at once with BvpStatus::NonFinite and this reason.
std::string nonFiniteValue(const OptimalControlProblem& problem);

// (1 − θ)·a + θ·b of every numeric setting; the formulation and model are b's.
OptimalControlProblem blendProblems(const OptimalControlProblem& a, const OptimalControlProblem& b,
                                    double theta);

}  // namespace payload
