#pragma once

// One shooting segment: y' = f(t, y) from (t0, y0) to t1 by CVODES (BDF, dense Newton with
// the problem's exact Jacobian), optionally with the forward sensitivities ∂y(t1)/∂y0 (the
// transition matrix; identity seeds, simultaneous corrector, sensitivity RHS J·sᵢ from the
// same exact Jacobian) and optionally recording dense output. Rootfinding on the caller's
// switching functions stops the integrator at each switch and restarts it there, so BDF
// never steps over a kink of f. SUNDIALS objects are owned by RAII handles (Impl): nothing
// leaks on an early return.

#include <Eigen/Core>

#include <atomic>
#include <chrono>
#include <functional>
#include <memory>
#include <string>
#include <vector>

namespace payload::bvp {

class BvpProblem;

// g(t, y), one entry per switching function; a sign change is a switch (a kink of f).
using SwitchingFunction = std::function<void(double t, const Eigen::VectorXd& y, Eigen::VectorXd& g)>;

struct SegmentSettings {
  double relTol = 1e-5;                 // CVODES relative tolerance
  Eigen::VectorXd absTol;               // CVODES absolute tolerance per component (d)
  long maxSteps = 20000;                // per segment
  int maxSwitches = 200;                // per segment; rootfinding is switched off past this (chattering)
  bool sensitivityErrorControl = true;  // sensitivities in CVODES' local error test
  double maxOutputGap = 0.0;            // recording: largest spacing of recorded points (0: step points only)
  SwitchingFunction switching;          // empty: no rootfinding
  int switchingCount = 0;
  const std::atomic<bool>* cancel = nullptr;
  std::chrono::steady_clock::time_point deadline = std::chrono::steady_clock::time_point::max();
};

// Points of the integrated trajectory (t, y, f(t, y)), in order.
struct SegmentRecord {
  std::vector<double> t;
  std::vector<Eigen::VectorXd> y;
  std::vector<Eigen::VectorXd> f;
};

enum class SegmentOutcome { Ok, Failed, NonFinite, Cancelled, TimeCap };

class SegmentIntegrator {
 public:
  SegmentIntegrator(BvpProblem& problem, SegmentSettings settings);
  ~SegmentIntegrator();
  SegmentIntegrator(const SegmentIntegrator&) = delete;
  SegmentIntegrator& operator=(const SegmentIntegrator&) = delete;

  // y1 = y(t1; t0, y0). With Phi: Phi = ∂y1/∂y0 (d×d). With record: appends the points in
  // (t0, t1] (t0 itself is not appended). On anything but Ok, message() says why.
  SegmentOutcome integrate(double t0, double t1, const Eigen::VectorXd& y0, Eigen::VectorXd& y1,
                           Eigen::MatrixXd* Phi = nullptr, SegmentRecord* record = nullptr);

  const std::string& message() const;
  long totalSteps() const;     // CVODES steps over all calls
  long totalSwitches() const;  // root returns over all calls

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace payload::bvp
