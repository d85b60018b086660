#pragma once

// The arm's true payload capacity for a task, by a direct method: maximise mp over every
// trajectory that obeys the dynamics (Eq. 3–6), the boundary conditions (Eq. 25) and the
// speed-dependent motor bounds U− ≤ U ≤ U+ (Eq. 11, 24), with mp a decision variable.
// Hermite–Simpson collocation, solved by IPOPT (exact sparse constraint Jacobian and
// Lagrangian Hessian). The first mesh is uniform; after each solve the local error of every
// interval is estimated as a payload error (MeshRefinement.hpp: the dynamics residual between
// the collocation points, weighted by the costate estimate), the intervals above their share
// of the tolerance are halved, and the finer mesh starts from the coarser one's solution and
// multipliers (IPOPT's warm start). The refinement stops when both mp_limit's change between
// meshes and the error estimate are below the tolerance. Optionally the motion is then
// replayed open loop (LimitReplay.hpp) and the mesh refined where the replay departs. No
// penalty choice of the indirect method can carry more (up to the discretisation): this is
// the capacity it should be measured against.

#include "core/ocp/OpenLoopTolerance.hpp"
#include "core/ocp/OptimalControlProblem.hpp"

#include <Eigen/Core>

#include <atomic>
#include <cmath>
#include <functional>
#include <string>
#include <vector>

namespace payload {

struct OcpResult;

namespace direct {

// A start for the transcription: samples on any increasing time grid over [0, tf]
// (linearly interpolated to the collocation points), and a payload.
struct WarmStart {
  Eigen::VectorXd t;   // s
  Eigen::MatrixXd q;   // n × samples, rad
  Eigen::MatrixXd qd;  // rad/s
  Eigen::MatrixXd U;   // N·m
  double mp = 0.0;     // kg
};

// From an indirect solution (its states, torques and payload), `samples` uniform points.
WarmStart warmStartFrom(const OcpResult& result, int samples = 201);
// Without one: the smooth rest-to-rest path q(s) = q0 + (qf − q0)(10s³ − 15s⁴ + 6s⁵),
// s = t/tf, and its inverse-dynamics torques at payload mp.
WarmStart inverseDynamicsGuess(const OptimalControlProblem& problem, double mp, int samples = 201);

struct LimitProgress {
  int intervals = 0;  // current mesh
  int iteration = 0;  // IPOPT iteration within it
  double mp = 0.0;    // kg, current iterate
};

struct LimitOptions {
  int intervals = 20;      // first mesh (N uniform intervals, 2N+1 collocation points)
  int maxIntervals = 640;  // refinement stops here
  int maxRefinements = 6;  // refined meshes after the first (0: the first mesh only)
  // The refinement stops when two successive meshes differ by less than
  // tol = max(refineTol, refineRelTol·mp_limit) and the finer mesh's payload error estimate
  // Σ ε_k is below tol too; until then the intervals with ε_k > tol/(2N) are halved.
  // payload-cli limit sets refineTol to half the search's accuracy e (the limit is then at
  // least as accurate as mp_max).
  double refineTol = 5e-3;     // kg
  double refineRelTol = 1e-3;  // of mp_limit (0.1 %: heavy arms)
  // After convergence: while the open-loop replay of the motion departs from it by more than
  // replayTol (rad or rad/s), the intervals where the local replay departs most are halved
  // and the NLP solved again, at most replayRefinements times; a mesh that does not halve the
  // departure is dropped (the one before stands). 0: no replay.
  int replayRefinements = 0;
  double replayTol = kOpenLoopTolerance;  // rad, rad/s
  // Each finer mesh starts from the previous solution's primal and dual values (IPOPT's
  // warm_start_init_point); false: primal values only.
  bool warmMultipliers = true;
  // The regularisation ε ∫ Σ (U_i/K1_i)² dt subtracted from mp (HermiteSimpsonNlp.hpp), as
  // a fraction of the tolerance: ε = torqueRegularisation · tol / (n·tf) (kg/s), so the term
  // is at most torqueRegularisation · tol · max (U/K1)². 0: none.
  double torqueRegularisation = 0.0;
  // IPOPT's timing statistics of every mesh on stdout (print_timing_statistics).
  bool timingStatistics = false;
  int maxIterations = 3000;  // IPOPT iterations per mesh
  // IPOPT's tol (its scaled KKT error; the defects are held to 1e-9 apart from it). 1e-8
  // moved mp_limit by less than 1e-4 kg on the shipped arms and took up to 30× the
  // iterations on fine meshes (the PUMA at 160 intervals: 37 iterations against > 1000).
  double tol = 1e-6;
  // Each mesh's IPOPT run also ends once mp has settled: over `settleWindow` iterations it
  // spread by at most settleFraction·tol (tol of the refinement above, in kg; settleSpread_kg
  // instead when positive) with the defects within settleDefect and IPOPT's barrier parameter
  // at most settleMu (HermiteSimpsonNlp::setSettledStop). settleFraction 0: IPOPT's own test only.
  double settleFraction = 0.02;
  double settleSpread_kg = 0.0;
  // The first mesh of a refinement (maxRefinements > 0) settles once mp spread by at most
  // firstMeshSettle·tol over settleWindow iterations, with μ ≤ 1e-5 and the defects within
  // 1e-6 rad, rad/s: it only starts the next mesh (the refinement converges on two meshes
  // that agree; it is reported only when the next mesh fails). PUMA 560: 100 → 49
  // IPOPT iterations, the same mp_limit. 0: as every mesh. Not with settleSpread_kg.
  double firstMeshSettle = 0.25;
  int settleWindow = 10;
  double settleDefect = 1e-8;  // rad, rad/s: the largest unscaled defect allowed to settle
  double settleMu = 1e-7;      // IPOPT's barrier parameter allowed to settle
  bool exactHessian = true;  // else IPOPT's limited-memory quasi-Newton Hessian
  double timeCap = 600.0;    // s, whole computation (IPOPT max_cpu_time per mesh too)
  const std::atomic<bool>* cancel = nullptr;
  std::function<void(const LimitProgress&)> progress;
};

struct MeshSolve {
  int intervals = 0;
  double mp = 0.0;  // kg
  int iterations = 0;
  double time_s = 0.0;
  double largestDefect = 0.0;
  std::string status;  // IPOPT's return, e.g. "solved", "acceptable", or "settled" (LimitOptions::settleFraction)
  double errorEstimate = NAN;                            // kg, Σ ε_k on this mesh (NaN: not solved)
  double regularisation = 0.0;                           // kg, ε ∫ Σ (U/K1)² dt at the solution
  double smallestInterval = 0.0, largestInterval = 0.0;  // s
  double replayDeviation = NAN;                          // rad or rad/s, when the replay ran on this mesh
  std::string refinedOn;  // why the next mesh was made: "error", "replay", or empty
  // This mesh lost more than 5 % of the coarser mesh's payload from the coarser solution and
  // was solved again from the warm start, which carried more (its result is this mesh's).
  bool restartedFromWarm = false;
};

struct LimitResult {
  bool ok = false;     // the last mesh solved and the refinement converged
  std::string status;  // "converged", "not_converged", "failed", "cancelled", "time_cap", "non_finite"
  std::string message;
  double mpLimit = 0.0;          // kg, on the finest mesh solved
  int intervals = 0;             // that mesh
  int meshPoints = 0;            // its collocation points, 2N+1
  int iterations = 0;            // IPOPT iterations over all meshes
  double time_s = 0.0;           // s, wall
  double errorEstimate = NAN;    // kg, Σ ε_k on the finest mesh solved
  int replayRefinements = 0;     // meshes made on the replay
  double replayDeviation = NAN;  // rad or rad/s, the last replay's (NaN: no replay ran)
  std::vector<MeshSolve> meshes;
  // The trajectory at the limit, at the collocation points t_2k = t_k (nodes), t_2k+1 =
  // t_k + h_k/2.
  Eigen::VectorXd t;   // s
  Eigen::MatrixXd q;   // n × (2N+1), rad
  Eigen::MatrixXd qd;  // rad/s
  Eigen::MatrixXd U;   // N·m
  // Costate estimate of the direct problem (cost −mp) at the interval midpoints
  // t_k + h_k/2, k = 0 … N−1: λ = [λ1; λ2] = −ν, ν IPOPT's multipliers of the Simpson defects
  // (2n × N; kg per rad and kg per rad/s). NaN when IPOPT gave none.
  Eigen::MatrixXd lambda;
};

// The direct maximum payload for `problem` (its mp, weights and formulation are ignored).
// Starts from `warm` when given, else from inverseDynamicsGuess at mp = 0.
LimitResult findPayloadLimit(const OptimalControlProblem& problem, const LimitOptions& options,
                             const WarmStart* warm = nullptr);

}  // namespace direct
}  // namespace payload
