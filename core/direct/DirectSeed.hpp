#pragma once

// The direct-seeded start of the indirect method (the direct–indirect hybrid of von Stryk &
// Bulirsch, 1992): the SAME fixed-payload problem as the TPBVP — the paper's running cost
// (Eq. 7–9), the dynamics (Eq. 3–6), X(0) and X(tf) fixed (Eq. 25), U− ≤ U ≤ U+ (Eq. 11,
// 24) — transcribed by Hermite–Simpson (HermiteSimpsonNlp, Objective::RunningCost) and
// solved by IPOPT; its states, and costates from the defect multipliers, are handed to the
// collocation solver as a start, which then refines them.
//
// Costates. IPOPT's Lagrangian is J/ρ + μᵀH + πᵀS (H the Hermite, S the Simpson defects of
// each interval k, μ and π their multipliers; J/ρ the cost in the indirect method's scaled
// units, ρ = max diag R). S_k = x_b − x_a − h/6 (f_a + 4 f_m + f_b) ≈ ∫(ẋ − f) dt over the
// interval, so πᵀS ≈ ∫ πᵀ(ẋ − f) dt: against the continuous ∫ λᵀ(f − ẋ) dt, the scaled
// costate ν = λ/ρ of HamiltonianSystem near the interval's midpoint is −π_k (no 1/h: the
// defect is already an integral). Stationarity in the midpoint state x_m gives
// μ_k = −(4h/6)(∂L/∂x / ρ + f_xᵀ ν) = (2h/3)·dν/dt at t_m (the costate equation, Eq.
// 20/32, with the torque bounds' multipliers), so on interval k
//   ν(t_m) = −π_k,  ν(t_a) = −π_k − ¾ μ_k,  ν(t_b) = −π_k + ¾ μ_k,
// a node shared by two intervals taking the mean of their two values. Checked against the
// converged indirect costates of the two-link paper case (tests/core/direct/test_direct_seed.cpp).
// The bounds' multipliers enter the costate equation the way the exact formulation's term
// K2_i (R U + Zᵀλ2)_i does, so these are the exact formulation's costates; for the paper's
// they are only a start.

#include "core/direct/DirectLimit.hpp"
#include "core/ocp/OcpResult.hpp"
#include "core/ocp/OcpSolver.hpp"

#include <Eigen/Core>

#include <atomic>
#include <string>

namespace payload {
struct PayloadSearchOptions;
}

namespace payload::direct {

// The frontier's settled spread as a fraction of the search's accuracy e
// (FixedPayloadOptions::frontierSettle_kg).
constexpr double kFrontierSettle = 0.25;

struct FixedPayloadOptions {
  int intervals = 40;          // N, uniform mesh (2N+1 collocation points)
  int maxIterations = 1000;    // IPOPT iterations per start
  double tol = 1e-8;           // IPOPT tol
  double timeCap = 60.0;       // s, all starts together
  // directSeedProvider: the direct limit on the seed mesh first (see there); off for a single
  // solve, where it would cost more than it saves.
  bool frontier = true;
  // The frontier's limit on the seed mesh is a guess and a cutoff, not the arm's limit: its
  // IPOPT run settles once mp spread by at most this much over 10 iterations with μ ≤ 1e-5
  // and the defects within 1e-6 rad, rad/s (LimitOptions::settle*), kg. 0 or less: the limit's
  // own settled stop; useDirectSeed(PayloadSearchOptions&) sets 0 to kFrontierSettle·e.
  double frontierSettle_kg = 0.0;
  const std::atomic<bool>* cancel = nullptr;
};

struct FixedPayloadResult {
  bool solved = false;      // IPOPT solved (or to its acceptable level)
  bool infeasible = false;  // IPOPT detected local infeasibility from every start tried
  std::string status;       // IPOPT's return of the last start, e.g. "solved", "infeasible"
  std::string message;
  int intervals = 0;
  int iterations = 0;          // IPOPT, every start
  int starts = 0;              // starts tried (the neighbour's solution, the inverse-dynamics path)
  double time_s = 0.0;         // s
  double cost = 0.0;           // J (Eq. 7–9), the problem's units, Simpson quadrature
  double largestDefect = 0.0;  // of the dynamics defects at the solution
  double costateScale = 1.0;   // ρ
  Eigen::VectorXd t;           // s, the 2N+1 collocation points j·h/2
  Eigen::MatrixXd q, qd, U;    // n × (2N+1): rad, rad/s, N·m
  Eigen::MatrixXd nu;          // 2n × (2N+1): scaled costates [ν1; ν2] = λ/ρ at the points
};

// The fixed-payload problem at problem.mp, from each start in turn until one solves: `warm`,
// `second` (when given), then inverseDynamicsGuess.
FixedPayloadResult solveFixedPayload(const OptimalControlProblem& problem, const FixedPayloadOptions& options,
                                     const WarmStart* warm = nullptr, const WarmStart* second = nullptr);

// The start for the BVP: bvp.t = the points, bvp.y = [q; q̇; ν1; ν2], costateScale = ρ.
OcpResult indirectStartFrom(const OptimalControlProblem& problem, const FixedPayloadResult& direct);

// The seed provider (OcpSolveOptions::seed) that solves the fixed-payload problem, warm
// from the neighbouring indirect solution when the caller has one, on N = intervals·max(1,
// tf/1 s) intervals. Its first call for an arm, task and motors also solves the direct
// maximum-payload problem on that mesh (findPayloadLimit, one mesh) from two starts, the
// neighbour's motion and the inverse-dynamics path, and keeps the better limit and its
// motion (shared by the provider's copies, behind a mutex). The payload problem has local
// maxima (one per homotopy class of motions), so this is no proof of infeasibility: above
// it the provider gives no seed (Outcome::Failed), at once, instead of letting IPOPT search
// for a motion that is not there; below it, when the path's class carries more than the
// neighbour's, that class's motion is the second start of the fixed-payload problem.
SeedProvider directSeedProvider(FixedPayloadOptions options = {});

// options.seed = directSeedProvider(fixed), for a single solve or (PayloadSearchOptions::solve)
// a payload search.
void useDirectSeed(OcpSolveOptions& options, const FixedPayloadOptions& fixed = {});

// For a payload search: the seed provider as above, and (with fixed.frontier) the guess
// PayloadSearchOptions::limitGuess, the provider's own limit on the seed mesh (one
// computation for both).
void useDirectSeed(PayloadSearchOptions& options, const FixedPayloadOptions& fixed = {});

}  // namespace payload::direct
