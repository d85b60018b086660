#pragma once

// Open-loop replay of the direct limit's motion: the Hermite–Simpson torque U(t) (piecewise
// quadratic through U_k, U_k+½, U_k+1, HsInterpolant.hpp) applied to the arm's forward
// dynamics at mp_limit (Eq. 1, q̈ = D⁻¹(U − C − G)) from X(0), integrated by CVODE at tight
// tolerances, restarted at every mesh node (where U's slope jumps). It tells whether the motion
// the limit stands for is executable open loop: the largest deviation of the replayed q and q̇
// from the transcription's interpolants over [0, tf].
//
// Per interval it also replays from the transcription's own state at the node to the next
// node (the local replay error): where the motion departs, independent of how an unstable
// arm amplifies earlier departures. findPayloadLimit refines the mesh there.

#include "core/direct/DirectLimit.hpp"
#include "core/ocp/OpenLoopTolerance.hpp"

#include <Eigen/Core>

#include <atomic>
#include <limits>
#include <string>

namespace payload::direct {

struct LimitReplayResult {
  bool ok = false;      // the replay reached tf
  std::string message;  // why not, when not
  static constexpr double nan = std::numeric_limits<double>::quiet_NaN();
  double maxDeviationQ = nan;   // rad, max over t of |q − q̃|, from X(0)
  double maxDeviationQd = nan;  // rad/s, max over t of |q̇ − q̇̃|
  double terminalMaxAbs = nan;  // max |X(tf) − Xf|, rad and rad/s
  int checkedPoints = 0;        // the points compared (every CVODE step and a fine uniform grid)
  long steps = 0;               // CVODE steps
  // Per interval: max(|q − q̃|, |q̇ − q̇̃|) at its end, replayed from the transcription's state
  // at its start (rad or rad/s). Empty unless asked for.
  Eigen::VectorXd localDeviation;
  // Where the replay departs: per joint i, max over t of max(|q_i − q̃_i|, |q̇_i − q̇̃_i|)
  // (rad or rad/s), and the first time either exceeds kOpenLoopTolerance (s; NaN: never).
  Eigen::VectorXd jointDeviation;
  double departureTime = nan;
  // Open-loop amplification: the largest singular value of Φ(tf, 0) = Φ_N−1 ⋯ Φ_0, Φ_k the
  // state transition matrix ∂x(t_k+1)/∂x(t_k) of the arm under the motion's torque U(t),
  // linearised about the motion (each interval from the transcription's state at its start).
  // A state error δ at t = 0 can grow to amplification·δ by tf, whatever integrator
  // replays the torques: far above kOpenLoopTolerance / 1e-8, no open-loop execution can
  // follow the motion. NaN unless asked for.
  double amplification = nan;

  double maxDeviation() const { return std::max(maxDeviationQ, maxDeviationQd); }
  // The replay reached tf within kOpenLoopTolerance of the motion (core/ocp/OpenLoopTolerance.hpp).
  bool followsOpenLoop() const { return ok && maxDeviation() <= kOpenLoopTolerance; }
};

struct LimitReplayOptions {
  double relTol = 1e-10;   // CVODE
  double absTol = 1e-12;   // rad, rad/s
  int checkPoints = 2000;  // at least this many points over [0, tf] compared
  bool local = false;      // also the per-interval local replay
  // Also Φ(tf, 0) from the per-interval replays (CVODES sensitivities); with
  // amplificationOnlyWhenDeparting only when the replay departs by more than kOpenLoopTolerance.
  bool amplification = false;
  bool amplificationOnlyWhenDeparting = true;
  const std::atomic<bool>* cancel = nullptr;
};

// Never throws for a bad result: ok = false with the reason.
LimitReplayResult replayLimit(const OptimalControlProblem& problem, const LimitResult& limit,
                              const LimitReplayOptions& options = {});

}  // namespace payload::direct
