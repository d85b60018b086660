#include "core/ocp/OcpSolver.hpp"

#include "core/bvp/CollocationSolver.hpp"
#include "core/io/Project.hpp"
#include "core/ocp/HamiltonianSystem.hpp"

#include <chrono>
#include <cmath>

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

  // One BVP solve of p from (t, y), with the remaining time budget.
  OcpResult solve(const OptimalControlProblem& p, const Eigen::VectorXd& t, const Eigen::MatrixXd& y,
                  const std::string& stage, int step, double parameter) {
    HamiltonianSystem system(p);
    bvp::CollocationOptions c;
    c.relTol = options_.tol;
    c.absTol = options_.absTol;
    c.maxNodes = options_.nodeCap;
    c.maxNewtonIterations = options_.maxNewtonIterations;
    c.maxTime_s = std::max(1e-3, options_.timeCap - elapsed(start_));
    c.cancel = options_.cancel;
    if (options_.progress) {
      c.progress = [&](const bvp::CollocationProgress& cp) {
        OcpProgress progress;
        progress.stage = stage;
        progress.continuationStep = step;
        progress.parameter = parameter;
        progress.newtonIteration = cp.newtonIteration;
        progress.correction = cp.correction;
        progress.residual = cp.maxResidual;
        progress.nodes = cp.nodes;
        progress.t = cp.t;
        progress.y = cp.y;
        options_.progress(progress);
      };
    }
    OcpResult result;
    result.problem = p;
    result.costateScale = system.costateScale();
    result.start = stage;
    result.bvp = bvp::solveCollocation(system, t, y, c);
    ++solves_;
    newton_ += result.bvp.stats.newtonIterations;
    jacobians_ += result.bvp.stats.jacobianEvaluations;
    if (result.bvp.nodes() > 0)
      result.terminalError = terminalError(p, result.bvp.y.col(result.bvp.nodes() - 1));
    return result;
  }

  bool outOfTime() const {
    return elapsed(start_) >= options_.timeCap || (options_.cancel && options_.cancel->load());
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
      failed.bvp.status = outOfTime() ? bvp::BvpStatus::TimeCap : bvp::BvpStatus::IterationCap;
      failed.bvp.message =
          "not converged: the continuation stopped before the target (θ = " + std::to_string(theta) + ")";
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

OcpSolveOptions solveOptionsFrom(const SolverSettings& s) {
  OcpSolveOptions o;
  o.tol = s.tol;
  o.absTol = s.absTol;
  o.nodeCap = s.nodeCap;
  o.initialNodes = s.initialNodes;
  o.maxNewtonIterations = s.maxNewtonIterations;
  o.timeCap = s.timeCap;
  o.continuation = s.continuation;
  return o;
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
  return p;
}

OcpResult solveOcp(const OptimalControlProblem& problem, const OcpSolveOptions& options,
                   const OcpResult* warm) {
  Attempts attempts(options);
  OcpResult last;
  Eigen::VectorXd t;
  Eigen::MatrixXd y;
  if (warm && warm->bvp.nodes() >= 2 && warm->dof() == problem.dof()) {
    warmGuess(*warm, problem, HamiltonianSystem(problem).costateScale(), t, y);
    last = attempts.solve(problem, t, y, "warm", 0, 1.0);
    if (last.converged() || !options.coldAfterWarm || attempts.outOfTime()) return attempts.finish(last, 0);
  }
  coldGuess(problem, options.initialNodes, t, y);
  last = attempts.solve(problem, t, y, "cold", 0, 0.0);
  if (last.converged() || !options.continuation || attempts.outOfTime()) return attempts.finish(last, 0);

  // Loosened limits, then tightened to the real motors.
  OptimalControlProblem loose = problem;
  loose.torqueScale = problem.torqueScale * kLooseTorque;
  loose.speedScale = problem.speedScale * kLooseSpeed;
  coldGuess(loose, options.initialNodes, t, y);
  OcpResult start = attempts.solve(loose, t, y, "continuation", 0, 0.0);
  if (!start.converged()) return attempts.finish(last, 0);
  int steps = 0;
  OcpResult end = attempts.continuation(
      std::move(start), [&](double theta) { return blendProblems(loose, problem, theta); }, steps);
  end.start = "continuation";
  return attempts.finish(std::move(end), steps);
}

OcpResult solveFrom(const OcpResult& from, const OptimalControlProblem& target,
                    const OcpSolveOptions& options) {
  Attempts attempts(options);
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
