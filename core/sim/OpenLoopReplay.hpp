#pragma once

// Open-loop replay: the torque profile U(t) of a solved optimal-control problem, applied
// to the arm's forward dynamics alone (Eq. 1, q̈ = D⁻¹(U − C − G)) from X0, integrated by
// CVODE at tight tolerances. U(t) is the control law (Eq. 23–24) evaluated on the BVP
// solution's dense output; CVODE stops and restarts at each switch (−R⁻¹Zᵀλ2 crossing
// U±), located by rootfinding on the same dense output. What comes out is an independent
// check of the BVP solution: where the replayed arm ends (against Xf) and how far it
// strays from the BVP's trajectory, which is only accurate to the BVP tolerance.

#include "core/ocp/OpenLoopTolerance.hpp"

#include <Eigen/Core>

#include <atomic>

#include <algorithm>
#include <limits>
#include <string>
#include <vector>

namespace payload {

struct OcpResult;

namespace sim {

// The segments of ReplayOptions::amplificationSegments that payload-cli and the GUI use.
constexpr int kAmplificationSegments = 40;

struct ReplayOptions {
  double relTol = 1e-10;    // CVODE relative tolerance
  double absTol = 1e-12;    // CVODE absolute tolerance (rad, rad/s)
  int outputPoints = 2000;  // at least this many points compared with the BVP trajectory
  long maxSteps = 200000;
  // Polled by the integrator: ok = false when set during the replay; set during the
  // amplification's integration, the amplification alone is NaN.
  const std::atomic<bool>* cancel = nullptr;
  // Also the open-loop amplification (ReplayResult::amplification) over this many equal
  // segments; 0: not computed.
  int amplificationSegments = 0;
  bool amplificationOnlyWhenDeparting = true;  // only when the replay departs by more than kOpenLoopTolerance
};

struct ReplayResult {
  bool ok = false;                                                   // the integration reached tf
  std::string message;                                               // why not, when not
  double terminalError = std::numeric_limits<double>::quiet_NaN();   // Eq. 26 at the replayed X(tf)
  double terminalMaxAbs = std::numeric_limits<double>::quiet_NaN();  // max |X(tf) − Xf|, rad and rad/s
  double maxDeviationQ = std::numeric_limits<double>::quiet_NaN();   // max over t of |q − q_bvp|, rad
  double maxDeviationQd = std::numeric_limits<double>::quiet_NaN();  // max over t of |q̇ − q̇_bvp|, rad/s
  long switches = 0;                                                 // switches met on the way
  long steps = 0;                                                    // CVODE steps
  Eigen::VectorXd t;                                                 // s, the compared points
  Eigen::MatrixXd x;                                                 // 2n × points, replayed [q; q̇]
  // Open-loop amplification: the largest singular value of Φ(tf, 0), the state transition
  // matrix of the arm under the torque profile U(t), linearised about the BVP trajectory
  // (the product of the segments' Φ, each integrated from the BVP state at its start, by
  // CVODES sensitivities). A state error δ at t = 0 can grow to amplification·δ by tf,
  // whatever replays the torques. NaN unless asked for (ReplayOptions::amplificationSegments).
  double amplification = std::numeric_limits<double>::quiet_NaN();

  // The larger of the two deviations (rad or rad/s).
  double maxDeviation() const { return std::max(maxDeviationQ, maxDeviationQd); }
  // The replay reached tf within kOpenLoopTolerance of the motion (core/ocp/OpenLoopTolerance.hpp).
  bool followsOpenLoop() const { return ok && maxDeviation() <= kOpenLoopTolerance; }
};

// Replays `result` (which should be converged). Never throws for a bad result: ok = false
// with the reason.
ReplayResult replayOpenLoop(const OcpResult& result, const ReplayOptions& options = {});

}  // namespace sim
}  // namespace payload
