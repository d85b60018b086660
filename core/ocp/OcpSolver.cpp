#include "core/ocp/OcpSolver.hpp"

#include "core/bvp/CollocationSolver.hpp"
#include "core/bvp/ShootingSolver.hpp"
#include "core/dynamics/DynamicsWorkspace.hpp"
#include "core/dynamics/ForwardDynamics.hpp"
#include "core/model/RobotModel.hpp"
#include "core/ocp/HamiltonianSystem.hpp"

#include <chrono>
#include <cmath>
#include <utility>

namespace payload {

namespace {

using Clock = std::chrono::steady_clock;

// Loosened motors for the continuation path: inactive on ordinary tasks.
constexpr double kLooseTorque = 100.0;
constexpr double kLooseSpeed = 180.0;

double elapsed(Clock::time_point start) {
  return std::chrono::duration<double>(Clock::now() - start).count();
}

// The smooth path between the endpoints: cubic Hermite in q with the end velocities;
// costates zero.
void coldGuess(const OptimalControlProblem& p, int nodes, Eigen::VectorXd& t, Eigen::MatrixXd& y) {
  const int n = p.dof();
  t = Eigen::VectorXd::LinSpaced(nodes, 0.0, p.tf);
  y = Eigen::MatrixXd::Zero(4 * n, nodes);
  for (int k = 0; k < nodes; ++k) {
    const double s = t(k) / p.tf, s2 = s * s, s3 = s2 * s;
    const double h00 = 2 * s3 - 3 * s2 + 1, h10 = s3 - 2 * s2 + s, h01 = -2 * s3 + 3 * s2, h11 = s3 - s2;
    const double d00 = (6 * s2 - 6 * s) / p.tf, d10 = 3 * s2 - 4 * s + 1, d01 = -d00, d11 = 3 * s2 - 2 * s;
    y.col(k).segment(0, n) = h00 * p.q0 + h10 * p.tf * p.qd0 + h01 * p.qf + h11 * p.tf * p.qdf;
    y.col(k).segment(n, n) = d00 * p.q0 + d10 * p.qd0 + d01 * p.qf + d11 * p.qdf;
  }
}

// A second cold guess: the same path with costates that make it consistent. The torque
// the path needs, U = D q̈ + C + G by inverse dynamics, is what the unsaturated control
// law −R⁻¹Zᵀλ2 gives when λ2 = −D R U (Z = D⁻¹); λ1 then follows from the λ2 equation
// (Eq. 20), λ1 = −λ̇2 − W2 q̇ − (∂N/∂q̇)ᵀλ2, with λ̇2 from the mesh (scaled costates ν = λ/ρ).
void inverseDynamicsGuess(const OptimalControlProblem& p, int nodes, Eigen::VectorXd& t, Eigen::MatrixXd& y) {
  const int n = p.dof();
  coldGuess(p, nodes, t, y);
  HamiltonianSystem system(p);
  const double rho = system.costateScale();
  const Eigen::MatrixXd Rs = p.R / rho, W2s = p.W2 / rho;
  DynamicsWorkspace workspace(*p.model);
  CostateTerms terms(n);
  Eigen::VectorXd q(n), qd(n), qdd(n), U(n), nu2(n);
  Eigen::MatrixXd D(n, n);
  auto acceleration = [&](int k) {
    const int a = std::max(0, k - 1), b = std::min(nodes - 1, k + 1);
    return Eigen::VectorXd((y.col(b).segment(n, n) - y.col(a).segment(n, n)) / (t(b) - t(a)));
  };
  for (int k = 0; k < nodes; ++k) {
    q = y.col(k).segment(0, n);
    qd = y.col(k).segment(n, n);
    qdd = acceleration(k);
    inverseDynamics(workspace, q, qd, qdd, p.mp, U);
    massMatrix(workspace, q, p.mp, D);
    y.col(k).segment(3 * n, n) = -D * (Rs * U);
  }
  for (int k = 0; k < nodes; ++k) {
    const int a = std::max(0, k - 1), b = std::min(nodes - 1, k + 1);
    const Eigen::VectorXd nu2dot = (y.col(b).segment(3 * n, n) - y.col(a).segment(3 * n, n)) / (t(b) - t(a));
    q = y.col(k).segment(0, n);
    qd = y.col(k).segment(n, n);
    nu2 = y.col(k).segment(3 * n, n);
    inverseDynamics(workspace, q, qd, acceleration(k), p.mp, U);
    costateTerms(workspace, q, qd, U, nu2, p.mp, terms, false);
    y.col(k).segment(2 * n, n) = -nu2dot - W2s * qd - terms.g.tail(n);
  }
}

// A previous solution carried to problem p: time stretched to p.tf, costates rescaled to
// p's ρ.
void warmGuess(const OcpResult& from, const OptimalControlProblem& p, double rho, Eigen::VectorXd& t,
               Eigen::MatrixXd& y) {
  const int n = p.dof();
  const double stretch = p.tf / from.problem.tf;
  t = from.bvp.t * stretch;
  y = from.bvp.y;
  y.block(n, 0, n, y.cols()) /= stretch;
  y.block(2 * n, 0, 2 * n, y.cols()) *= from.costateScale / rho;
  t(t.size() - 1) = p.tf;
}

class Attempts {
 public:
  Attempts(const OcpSolveOptions& options) : options_(options) {}

  // The solve options' tolerances and caps as the BVP solver's, with the remaining time.
  void limitsFor(bvp::NewtonLimits& limits) const {
    limits.tol = options_.tol;
    limits.absTol = options_.absTol;
    limits.maxNewtonIterations = options_.maxNewtonIterations;
    limits.timeCap = std::max(1e-3, options_.timeCap - elapsed(start_));
    limits.cancel = options_.cancel;
  }

  // The BVP solver's progress as the caller's OcpProgress of this attempt (empty when the
  // caller asked for none).
  std::function<void(const bvp::BvpProgress&)> progressFor(const std::string& stage, int step,
                                                           double parameter) const {
    if (!options_.progress) return {};
    return [this, stage, step, parameter](const bvp::BvpProgress& bp) {
      OcpProgress progress;
      progress.stage = stage;
      progress.continuationStep = step;
      progress.parameter = parameter;
      progress.newtonIteration = bp.newtonIteration;
      progress.correction = bp.correction;
      progress.residual = bp.maxResidual;
      progress.nodes = bp.nodes;
      progress.t = bp.t;
      progress.y = bp.y;
      options_.progress(progress);
    };
  }

  // One BVP solve of p from (t, y), with the remaining time budget.
  OcpResult solve(const OptimalControlProblem& p, const Eigen::VectorXd& t, const Eigen::MatrixXd& y,
                  const std::string& stage, int step, double parameter) {
    HamiltonianSystem system(p);
    if (options_.method == SolverMethod::Shooting) return shoot(system, p, t, y, stage, step, parameter);
    bvp::CollocationOptions c;
    limitsFor(c);
    c.nodeCap = options_.nodeCap;
    c.maxFailedMeshes = options_.maxFailedMeshes;
    if (options_.mergeEveryMesh) c.mergeMeshes = c.maxMeshIterations;
    c.threads = options_.threads;
    c.progress = progressFor(stage, step, parameter);
    OcpResult result;
    result.problem = p;
    result.costateScale = system.costateScale();
    result.start = stage;
    result.bvp = bvp::solveCollocation(system, t, y, c);
    return counted(std::move(result));
  }

  // The same by multiple shooting, warm-started from (t, y) (its nodes from that mesh),
  // CVODES stopping at every switch of the control (−R⁻¹Zᵀλ2 crossing U+ or U−, Eq. 23–24).
  OcpResult shoot(HamiltonianSystem& system, const OptimalControlProblem& p, const Eigen::VectorXd& t,
                  const Eigen::MatrixXd& y, const std::string& stage, int step, double parameter) {
    const int n = p.dof();
    bvp::ShootingOptions s;
    limitsFor(s);
    s.segments = options_.shootingSegments;
    s.switchingCount = 2 * n;
    s.switching = [&system, n](double, const Eigen::VectorXd& yv, Eigen::VectorXd& g) {
      const ControlValue c = system.control(yv);
      g.resize(2 * n);
      g.head(n) = c.unclipped - c.Uplus;
      g.tail(n) = c.unclipped - c.Uminus;
    };
    s.progress = progressFor(stage, step, parameter);
    OcpResult result;
    result.problem = p;
    result.costateScale = system.costateScale();
    result.start = stage;
    result.bvp = bvp::solveShooting(system, t, y, s);
    return counted(std::move(result));
  }

  // The direct-seeded attempt: a start from options.seed, refined by the BVP solver.
  OcpResult seeded(const OptimalControlProblem& p, const OcpResult* near) {
    const double left = std::max(1e-3, options_.timeCap - elapsed(start_));
    Seed seed = options_.seed(p, near, left, options_.cancel);
    static const char* const names[] = {"seeded", "infeasible", "failed"};
    const char* outcome = names[static_cast<int>(seed.outcome)];
    if (seed.outcome != Seed::Outcome::Made || seed.start.bvp.nodes() < 2 || seed.start.dof() != p.dof()) {
      OcpResult failed;
      failed.problem = p;
      failed.start = "direct";
      failed.bvp.status = options_.cancel && options_.cancel->load() ? bvp::BvpStatus::Cancelled
                          : outOfTime()                             ? bvp::BvpStatus::TimeCap
                                                                    : bvp::BvpStatus::BadInput;
      failed.bvp.message = "no direct-seeded start: " + seed.message;
      failed.directSeed = seed.outcome == Seed::Outcome::Made ? "failed" : outcome;
      failed.directSeedMessage = seed.message;
      return failed;
    }
    Eigen::VectorXd t;
    Eigen::MatrixXd y;
    warmGuess(seed.start, p, HamiltonianSystem(p).costateScale(), t, y);
    OcpResult result = solve(p, t, y, "direct", 0, 1.0);
    result.directSeed = outcome;
    result.directSeedMessage = seed.message;
    return result;
  }

  OcpResult counted(OcpResult result) {
    ++solves_;
    newton_ += result.bvp.stats.newtonIterations;
    jacobians_ += result.bvp.stats.jacobianEvaluations;
    if (result.bvp.nodes() > 0)
      result.terminalError = terminalError(result.problem, result.bvp.y.col(result.bvp.nodes() - 1));
    return result;
  }

  bool outOfTime() const {
    return elapsed(start_) >= options_.timeCap || (options_.cancel && options_.cancel->load());
  }

  // Not attempted: a number of the problem is not finite (why says which).
  OcpResult refuse(const OptimalControlProblem& p, std::string why) const {
    OcpResult result;
    result.problem = p;
    result.start = "cold";
    result.bvp.status = bvp::BvpStatus::NonFinite;
    result.bvp.message = "not attempted: " + std::move(why);
    return finish(std::move(result), 0);
  }

  OcpResult finish(OcpResult result, int steps) const {
    result.solves = solves_;
    result.newtonIterations = newton_;
    result.jacobianEvaluations = jacobians_;
    result.continuationSteps = steps;
    result.time_s = elapsed(start_);
    return result;
  }

  // Continuation on θ from the solved `start` (θ = 0) to θ = 1 of family(θ).
  OcpResult continuation(OcpResult start, const std::function<OptimalControlProblem(double)>& family,
                         int& steps) {
    double theta = 0.0;
    double step = 0.25;
    constexpr double kMinStep = 1.0 / 1024.0;
    OcpResult last = std::move(start);
    for (int attempt = 0; attempt < options_.maxContinuationSteps && theta < 1.0; ++attempt) {
      if (outOfTime()) break;
      const double next = std::min(1.0, theta + step);
      const OptimalControlProblem p = family(next);
      Eigen::VectorXd t;
      Eigen::MatrixXd y;
      warmGuess(last, p, HamiltonianSystem(p).costateScale(), t, y);
      OcpResult trial = solve(p, t, y, "continuation", steps, next);
      if (trial.converged()) {
        theta = next;
        last = std::move(trial);
        ++steps;
        step = std::min(1.0, step * 1.5);
      } else {
        if (trial.bvp.status == bvp::BvpStatus::Cancelled || trial.bvp.status == bvp::BvpStatus::TimeCap) {
          return trial;
        }
        step *= 0.5;
        if (step < kMinStep) return trial;
      }
    }
    if (theta < 1.0) {
      // Ran out of steps or time before the target.
      OcpResult failed = last;
      const bool cancelled = options_.cancel && options_.cancel->load();
      failed.bvp.status = cancelled     ? bvp::BvpStatus::Cancelled
                          : outOfTime() ? bvp::BvpStatus::TimeCap
                                        : bvp::BvpStatus::IterationCap;
      failed.bvp.message = std::string(cancelled ? "cancelled" : "not converged") +
                           ": the continuation stopped before the target (θ = " + std::to_string(theta) + ")";
      return failed;
    }
    return last;
  }

 private:
  const OcpSolveOptions& options_;
  Clock::time_point start_ = Clock::now();
  int solves_ = 0, newton_ = 0, jacobians_ = 0;
};

}  // namespace

std::string nonFiniteValue(const OptimalControlProblem& p) {
  const std::string prefix = "non-finite value in the problem: ";
  auto finite = [](const auto& m) { return m.size() == 0 || m.allFinite(); };
  if (p.model) {
    const RobotModel& m = *p.model;
    for (size_t i = 0; i < m.bodies.size(); ++i) {
      const BodyInertia& b = m.bodies[i];
      const std::string body =
          (i < m.joints.size() ? "link '" + m.joints[i].childLink + "'" : std::string("link")) + " (body " +
          std::to_string(i + 1) + ")";
      if (!std::isfinite(b.mass)) return prefix + "mass of " + body;
      if (!finite(b.com)) return prefix + "centre of mass of " + body;
      if (!finite(b.inertiaAtCom)) return prefix + "inertia of " + body;
    }
    for (const Joint& j : m.joints) {
      if (!finite(j.placement.matrix()) || !finite(j.axis) || !std::isfinite(j.armature))
        return prefix + "placement, axis or armature of joint '" + j.name + "'";
    }
    if (!finite(m.gravity)) return prefix + "gravity";
    if (!finite(m.payloadOffset)) return prefix + "payload offset";
  }
  const std::pair<const char*, const Eigen::MatrixXd*> matrices[] = {
      {"W1", &p.W1}, {"W2", &p.W2}, {"R", &p.R}, {"Wp", &p.Wp}, {"Wv", &p.Wv}};
  for (const auto& [name, matrix] : matrices)
    if (!finite(*matrix)) return prefix + "weight " + name;
  if (!finite(p.stallTorque)) return prefix + "motor stall torque";
  if (!finite(p.noLoadSpeed)) return prefix + "motor no-load speed";
  if (!finite(p.q0) || !finite(p.qf) || !finite(p.qd0) || !finite(p.qdf)) return prefix + "task endpoints";
  if (!std::isfinite(p.tf)) return prefix + "tf";
  if (!std::isfinite(p.mp)) return prefix + "payload mass mp";
  if (!std::isfinite(p.torqueScale) || !std::isfinite(p.speedScale) || !std::isfinite(p.gravityScale))
    return prefix + "continuation scales";
  return {};
}

OptimalControlProblem blendProblems(const OptimalControlProblem& a, const OptimalControlProblem& b,
                                    double theta) {
  OptimalControlProblem p = b;
  auto mix = [theta](const auto& x, const auto& y) { return ((1.0 - theta) * x + theta * y).eval(); };
  p.stallTorque = mix(a.stallTorque, b.stallTorque);
  p.noLoadSpeed = mix(a.noLoadSpeed, b.noLoadSpeed);
  p.q0 = mix(a.q0, b.q0);
  p.qf = mix(a.qf, b.qf);
  p.qd0 = mix(a.qd0, b.qd0);
  p.qdf = mix(a.qdf, b.qdf);
  p.tf = (1.0 - theta) * a.tf + theta * b.tf;
  p.W1 = mix(a.W1, b.W1);
  p.W2 = mix(a.W2, b.W2);
  p.R = mix(a.R, b.R);
  p.Wp = mix(a.Wp, b.Wp);
  p.Wv = mix(a.Wv, b.Wv);
  p.mp = (1.0 - theta) * a.mp + theta * b.mp;
  // Motor scales blend geometrically (they span orders of magnitude).
  p.torqueScale = std::pow(a.torqueScale, 1.0 - theta) * std::pow(b.torqueScale, theta);
  p.speedScale = std::pow(a.speedScale, 1.0 - theta) * std::pow(b.speedScale, theta);
  p.gravityScale = (1.0 - theta) * a.gravityScale + theta * b.gravityScale;
  return p;
}

OcpResult solveOcp(const OptimalControlProblem& problem, const OcpSolveOptions& options,
                   const OcpResult* warm) {
  Attempts attempts(options);
  if (std::string why = nonFiniteValue(problem); !why.empty())
    return attempts.refuse(problem, std::move(why));
  OcpResult last;
  Eigen::VectorXd t;
  Eigen::MatrixXd y;
  // When every attempt of the indirect method failed: the direct-seeded start, if set.
  // Without a start from it, the last attempt's result stands, with the seed's outcome.
  auto lastResort = [&](OcpResult failed, int steps) {
    if (!options.seed || attempts.outOfTime()) return attempts.finish(std::move(failed), steps);
    OcpResult direct = attempts.seeded(problem, warm);
    if (direct.bvp.nodes() > 0 || direct.bvp.status == bvp::BvpStatus::Cancelled)
      return attempts.finish(std::move(direct), 0);
    failed.directSeed = direct.directSeed;
    failed.directSeedMessage = direct.directSeedMessage;
    return attempts.finish(std::move(failed), steps);
  };
  if (warm && warm->bvp.nodes() >= 2 && warm->dof() == problem.dof()) {
    warmGuess(*warm, problem, HamiltonianSystem(problem).costateScale(), t, y);
    last = attempts.solve(problem, t, y, "warm", 0, 1.0);
    if (last.converged() || !options.coldAfterWarm || attempts.outOfTime()) return attempts.finish(last, 0);
  }
  coldGuess(problem, options.initialNodes, t, y);
  last = attempts.solve(problem, t, y, "cold", 0, 0.0);
  if (last.converged() || attempts.outOfTime()) return attempts.finish(last, 0);
  inverseDynamicsGuess(problem, options.initialNodes, t, y);
  last = attempts.solve(problem, t, y, "cold", 0, 0.0);
  if (last.converged() || attempts.outOfTime()) return attempts.finish(last, 0);
  if (!options.continuation) return lastResort(std::move(last), 0);

  // Loosened limits, then tightened to the real motors; when even the loosened problem
  // does not converge from the cold guess, gravity is switched off as well and brought
  // back in the same continuation.
  OptimalControlProblem loose = problem;
  loose.torqueScale = problem.torqueScale * kLooseTorque;
  loose.speedScale = problem.speedScale * kLooseSpeed;
  coldGuess(loose, options.initialNodes, t, y);
  OcpResult start = attempts.solve(loose, t, y, "continuation", 0, 0.0);
  if (!start.converged() && !attempts.outOfTime()) {
    loose.gravityScale = 0.0;
    coldGuess(loose, options.initialNodes, t, y);
    start = attempts.solve(loose, t, y, "continuation", 0, 0.0);
  }
  int steps = 0;
  if (start.converged()) {
    OcpResult end = attempts.continuation(
        std::move(start), [&](double theta) { return blendProblems(loose, problem, theta); }, steps);
    end.start = "continuation";
    if (end.converged() || attempts.outOfTime()) return attempts.finish(std::move(end), steps);
    if (problem.mp == 0.0) return lastResort(std::move(end), steps);
    last = std::move(end);
  }
  // Last: carry the payload from zero (where the torques are smallest) to the target.
  if (problem.mp > 0.0 && !attempts.outOfTime()) {
    OptimalControlProblem empty = problem;
    empty.mp = 0.0;
    coldGuess(empty, options.initialNodes, t, y);
    OcpResult light = attempts.solve(empty, t, y, "continuation", 0, 0.0);
    if (light.converged()) {
      steps = 0;
      OcpResult end = attempts.continuation(
          std::move(light), [&](double theta) { return blendProblems(empty, problem, theta); }, steps);
      end.start = "continuation";
      if (end.converged() || attempts.outOfTime()) return attempts.finish(std::move(end), steps);
      return lastResort(std::move(end), steps);
    }
  }
  return lastResort(std::move(last), steps);
}

OcpResult solveSeeded(const OptimalControlProblem& problem, const OcpSolveOptions& options,
                      const OcpResult* near) {
  Attempts attempts(options);
  if (std::string why = nonFiniteValue(problem); !why.empty()) return attempts.refuse(problem, std::move(why));
  if (!options.seed) {
    OcpResult none;
    none.problem = problem;
    none.start = "direct";
    none.bvp.message = "no direct-seeded start: no seed provider set";
    return attempts.finish(std::move(none), 0);
  }
  return attempts.finish(attempts.seeded(problem, near), 0);
}

OcpResult solveFrom(const OcpResult& from, const OptimalControlProblem& target,
                    const OcpSolveOptions& options) {
  Attempts attempts(options);
  if (std::string why = nonFiniteValue(target); !why.empty()) return attempts.refuse(target, std::move(why));
  Eigen::VectorXd t;
  Eigen::MatrixXd y;
  warmGuess(from, target, HamiltonianSystem(target).costateScale(), t, y);
  OcpResult direct = attempts.solve(target, t, y, "warm", 0, 1.0);
  if (direct.converged() || attempts.outOfTime() || !from.converged()) return attempts.finish(direct, 0);
  int steps = 0;
  OcpResult end = attempts.continuation(
      from, [&](double theta) { return blendProblems(from.problem, target, theta); }, steps);
  end.start = "continuation";
  return attempts.finish(std::move(end), steps);
}

}  // namespace payload
