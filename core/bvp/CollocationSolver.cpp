#include "core/bvp/CollocationSolver.hpp"

#include "core/bvp/BvpProblem.hpp"
#include "core/bvp/CollocationSystem.hpp"
#include "core/bvp/MeshRefinement.hpp"
#include "core/bvp/PointPool.hpp"
#include "core/bvp/SolveLimits.hpp"
#include "core/bvp/StopPolling.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <memory>
#include <string>
#include <vector>

namespace payload::bvp {

namespace {

using Clock = std::chrono::steady_clock;

std::string format(const char* pattern, double a, double b = 0.0) {
  char buffer[256];
  std::snprintf(buffer, sizeof buffer, pattern, a, b);
  return buffer;
}

// Componentwise scale of the unknowns for the Newton correction: each component of y by
// its own largest magnitude on the mesh (or of the step, while the component is still
// near zero, as costates are on a cold start), so small costates count as much as large
// angles.
Eigen::VectorXd componentScale(const Eigen::MatrixXd& Y, const Eigen::VectorXd& step, double absTol) {
  const int d = static_cast<int>(Y.rows());
  const Eigen::Map<const Eigen::MatrixXd> blocks(step.data(), d, step.size() / d);
  const Eigen::ArrayXd fromY = Y.cwiseAbs().rowwise().maxCoeff().array();
  const Eigen::ArrayXd fromStep = blocks.cwiseAbs().rowwise().maxCoeff().array();
  // A component that stays near zero (a joint that does not move, a costate the first
  // step barely sets) must not dominate the merit: floor at a thousandth of the largest.
  const Eigen::ArrayXd scale = fromY.max(fromStep);
  return scale.max(std::max(absTol, 1e-3 * scale.maxCoeff())).matrix();
}

double scaledMax(const Eigen::VectorXd& step, const Eigen::VectorXd& scale) {
  const int d = static_cast<int>(scale.size());
  const Eigen::Map<const Eigen::MatrixXd> blocks(step.data(), d, step.size() / d);
  return (blocks.array().colwise() / scale.array()).abs().maxCoeff();
}

double scaledSquaredNorm(const Eigen::VectorXd& step, const Eigen::VectorXd& scale) {
  const int d = static_cast<int>(scale.size());
  const Eigen::Map<const Eigen::MatrixXd> blocks(step.data(), d, step.size() / d);
  return (blocks.array().colwise() / scale.array()).square().sum();
}

class Solver {
 public:
  Solver(BvpProblem& problem, const CollocationOptions& options, const Evaluators* evaluators)
      : problem_(problem), options_(options), evaluators_(evaluators) {}

  BvpSolution run(Eigen::VectorXd t, Eigen::MatrixXd Y);
  // After a StopRequested from inside an evaluation: the status, the statistics so far and
  // the initial guess (the iterate was mid-update).
  BvpSolution stopped(BvpStatus status, const Eigen::VectorXd& t, const Eigen::MatrixXd& Y) {
    return finish(status, statusDescription(status), t, Y, Eigen::MatrixXd::Zero(Y.rows(), Y.cols()));
  }

 private:
  enum class NewtonOutcome { Converged, Failed, Singular, NonFinite, Stop };
  NewtonOutcome newton(CollocationSystem& system, Eigen::MatrixXd& Y, int meshIteration);
  bool shouldStop();
  BvpSolution finish(BvpStatus status, std::string message, const Eigen::VectorXd& t,
                     const Eigen::MatrixXd& Y, const Eigen::MatrixXd& F);
  void report(int meshIteration, double correction, const Eigen::VectorXd& t, const Eigen::MatrixXd& Y);

  BvpProblem& problem_;
  const CollocationOptions& options_;
  const Evaluators* evaluators_;  // null: serial
  BvpStatistics stats_;
  Clock::time_point start_ = Clock::now();
  BvpStatus stopReason_ = BvpStatus::Converged;
  double lastResidual_ = -1.0;
  bool slopesAtY_ = false;  // after newton(): the system's last evaluation was at the iterate
};

bool Solver::shouldStop() {
  const BvpStatus limit = checkLimits(options_, start_, stats_.newtonIterations);
  if (limit == BvpStatus::Converged) return false;
  stopReason_ = limit;
  return true;
}

void Solver::report(int meshIteration, double correction, const Eigen::VectorXd& t,
                    const Eigen::MatrixXd& Y) {
  if (!options_.progress) return;
  BvpProgress progress;
  progress.meshIteration = meshIteration;
  progress.newtonIteration = stats_.newtonIterations;
  progress.correction = correction;
  progress.maxResidual = lastResidual_;
  progress.nodes = static_cast<int>(t.size());
  progress.t = &t;
  progress.y = &Y;
  options_.progress(progress);
}

// Damped Newton on one mesh. The step length is chosen on the affine-invariant merit
// ‖J⁻¹ r(Y + αΔ)‖² with the current factorisation (a simplified-Newton correction),
// accepted when it falls below (1 − 2ασ)·‖Δ‖², σ = 0.2, halving α at most six times.
// As in bvp4c, the Jacobian is kept while Newton contracts fast: after a full step whose
// simplified correction is below a tenth of the step, that correction is the next step,
// with no new Jacobian; if such a step is refused, the Jacobian is evaluated afresh.
Solver::NewtonOutcome Solver::newton(CollocationSystem& system, Eigen::MatrixXd& Y, int meshIteration) {
  constexpr double kSigma = 0.2;
  constexpr int kMaxHalvings = 6;
  constexpr int kMaxWeakSteps = 30;
  constexpr double kReuseContraction = 0.1;
  int weakSteps = 0;
  const double tolerance = 0.1 * options_.tol;
  const int d = system.dimension();
  Eigen::VectorXd residual, trialResidual, step, next;
  Eigen::MatrixXd trial(Y.rows(), Y.cols());
  bool reuse = false;  // step holds the simplified-Newton correction at Y
  slopesAtY_ = false;
  for (int k = 0; k < options_.maxNewtonPerMesh; ++k) {
    if (shouldStop()) return NewtonOutcome::Stop;
    const bool oldJacobian = reuse;
    reuse = false;
    if (!oldJacobian) {
      if (!system.evaluate(Y, residual, true)) return NewtonOutcome::NonFinite;
      ++stats_.jacobianEvaluations;
      if (!system.factored()) return NewtonOutcome::Singular;
      step = -system.solve(residual);
      if (!step.allFinite()) return NewtonOutcome::Singular;
    }
    const Eigen::VectorXd scale = componentScale(Y, step, options_.absTol);
    const double stepNorm2 = scaledSquaredNorm(step, scale);
    const double correction = scaledMax(step, scale);
    ++stats_.newtonIterations;
    slopesAtY_ = false;
    if (correction < tolerance) {
      // Already converged: the full step is below the tolerance (a line search would only
      // compare round-off).
      Y += Eigen::Map<const Eigen::MatrixXd>(step.data(), d, Y.cols());
      report(meshIteration, correction, system.mesh(), Y);
      return NewtonOutcome::Converged;
    }

    // Armijo on the merit; when no trial passes, the trial with the smallest merit is
    // taken if it is below the current one, ‖Δ‖² (a weak step); else Newton has failed.
    double alpha = 1.0, bestAlpha = 0.0, bestMerit = stepNorm2;
    bool accepted = false;
    double nextCorrection = correction;
    for (int halving = 0; halving <= kMaxHalvings; ++halving) {
      trial = Y + alpha * Eigen::Map<const Eigen::MatrixXd>(step.data(), d, Y.cols());
      if (system.evaluate(trial, trialResidual, false)) {
        next = system.solve(trialResidual);
        const double merit = next.allFinite() ? scaledSquaredNorm(next, scale) : INFINITY;
        if (merit <= (1.0 - 2.0 * alpha * kSigma) * stepNorm2) {
          accepted = true;
          nextCorrection = scaledMax(next, scale);
          break;
        }
        if (merit < bestMerit) {
          bestMerit = merit;
          bestAlpha = alpha;
        }
      }
      alpha *= 0.5;
    }
    if (!accepted) {
      if (oldJacobian) continue;  // refused with the kept Jacobian: a fresh one at the same Y
      if (bestAlpha == 0.0 || ++weakSteps > kMaxWeakSteps) {
        report(meshIteration, correction, system.mesh(), Y);
        return NewtonOutcome::Failed;
      }
      alpha = bestAlpha;
      trial = Y + alpha * Eigen::Map<const Eigen::MatrixXd>(step.data(), d, Y.cols());
    }
    Y = trial;
    // The system's slopes are those of its last evaluation: at Y when the trial was accepted.
    slopesAtY_ = accepted;
    report(meshIteration, alpha * correction, system.mesh(), Y);
    // Converged when the correction that remains after the step (the simplified-Newton
    // correction the line search computed with this Jacobian) is below the tolerance;
    // a weak step's trial is not trusted for that.
    if (accepted && nextCorrection < tolerance) return NewtonOutcome::Converged;
    if (accepted && alpha == 1.0 && nextCorrection < kReuseContraction * correction) {
      step = -next;
      reuse = true;
    }
  }
  return NewtonOutcome::Failed;
}

BvpSolution Solver::finish(BvpStatus status, std::string message, const Eigen::VectorXd& t,
                           const Eigen::MatrixXd& Y, const Eigen::MatrixXd& F) {
  BvpSolution solution;
  solution.status = status;
  solution.message = std::move(message);
  solution.t = t;
  solution.y = Y;
  solution.yp = F;
  stats_.nodes = static_cast<int>(t.size());
  stats_.maxResidual = lastResidual_;
  stats_.time_s = std::chrono::duration<double>(Clock::now() - start_).count();
  solution.stats = stats_;
  return solution;
}

BvpSolution Solver::run(Eigen::VectorXd t, Eigen::MatrixXd Y) {
  const int d = problem_.dimension();
  if (d < 1 || t.size() < 2 || Y.rows() != d || Y.cols() != t.size() || !t.allFinite() || !Y.allFinite()) {
    return finish(BvpStatus::BadInput, "bad input: the initial mesh and guess do not match the problem", t, Y,
                  Eigen::MatrixXd::Zero(Y.rows(), Y.cols()));
  }
  for (int i = 0; i + 1 < t.size(); ++i) {
    if (!(t(i + 1) > t(i))) {
      return finish(BvpStatus::BadInput, "bad input: the mesh is not strictly increasing", t, Y,
                    Eigen::MatrixXd::Zero(d, t.size()));
    }
  }
  if (t.size() > options_.nodeCap) {
    return finish(BvpStatus::NodeCap, "not converged: the initial mesh exceeds the node cap", t, Y,
                  Eigen::MatrixXd::Zero(d, t.size()));
  }
  int failedMeshes = 0;
  Eigen::MatrixXd F = Eigen::MatrixXd::Zero(d, t.size());
  Eigen::VectorXd residuals, newT;
  Eigen::MatrixXd newY;
  for (int meshIteration = 0; meshIteration < options_.maxMeshIterations; ++meshIteration) {
    if (meshIteration > 0) ++stats_.meshRefinements;
    auto system = std::make_unique<CollocationSystem>(problem_, t, evaluators_);
    const NewtonOutcome outcome = newton(*system, Y, meshIteration);
    if (outcome == NewtonOutcome::Stop) {
      return finish(stopReason_, statusDescription(stopReason_), t, Y, system->slopes());
    }
    if (outcome == NewtonOutcome::NonFinite) {
      return finish(BvpStatus::NonFinite, "not converged: non-finite values in the collocation equations", t,
                    Y, system->slopes());
    }
    if (outcome == NewtonOutcome::Singular) {
      return finish(BvpStatus::SingularJacobian, "not converged: the collocation Jacobian is singular", t, Y,
                    system->slopes());
    }
    // Slopes at the current iterate for the interpolant (already there when Newton ended on
    // an accepted trial, whose evaluation was at the iterate).
    Eigen::VectorXd residual;
    if (!slopesAtY_ && !system->evaluate(Y, residual, false)) {
      return finish(BvpStatus::NonFinite, "not converged: non-finite values in the collocation equations", t,
                    Y, system->slopes());
    }
    F = system->slopes();
    if (!intervalResiduals(problem_, t, Y, F, options_.tol, options_.absTol, residuals,
                           &system->midpointSlopes(), evaluators_)) {
      return finish(BvpStatus::NonFinite, "not converged: non-finite residual of the interpolant", t, Y, F);
    }
    lastResidual_ = residuals.maxCoeff();
    if (outcome == NewtonOutcome::Converged) {
      failedMeshes = 0;
      if (lastResidual_ < options_.tol) {
        return finish(BvpStatus::Converged,
                      format("converged: largest residual %.3g below the tolerance %.3g", lastResidual_,
                             options_.tol),
                      t, Y, F);
      }
    } else if (++failedMeshes >= options_.maxFailedMeshes) {
      return finish(
          BvpStatus::NewtonStalled,
          format("not converged: Newton's method stalled on %.0f meshes in a row (largest residual %.3g)",
                 failedMeshes, lastResidual_),
          t, Y, F);
    }
    refineMesh(t, Y, F, residuals, options_.tol, newT, newY, meshIteration < options_.mergeMeshes);
    if (newT.size() > options_.nodeCap) {
      return finish(BvpStatus::NodeCap,
                    format("not converged: the mesh needs %.0f nodes, over the cap of %.0f",
                           double(newT.size()), double(options_.nodeCap)),
                    t, Y, F);
    }
    if (newT.size() == t.size() && (newT - t).cwiseAbs().maxCoeff() == 0.0 &&
        outcome != NewtonOutcome::Converged) {
      return finish(BvpStatus::NewtonStalled,
                    "not converged: Newton's method stalled and the mesh cannot improve", t, Y, F);
    }
    t = newT;
    Y = newY;
    F.resize(d, t.size());
    F.setZero();
  }
  return finish(BvpStatus::IterationCap, "not converged: the cap on mesh refinements was reached", t, Y, F);
}

}  // namespace

BvpSolution solveCollocation(BvpProblem& problem, const Eigen::VectorXd& t, const Eigen::MatrixXd& y,
                             const CollocationOptions& options) {
  // The cancel flag and the time cap are also polled at every evaluation of f (StopPolling.hpp).
  const auto now = Clock::now();
  const double cap = std::clamp(options.timeCap, 0.0, 1e7);  // s
  const auto deadline = now + std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>(cap));
  PollingProblem polled(problem, options.cancel, deadline);
  // More threads: a clone of the problem per extra thread, each behind its own polling.
  const int threads = std::clamp(options.threads, 1, 16);
  std::vector<std::unique_ptr<BvpProblem>> clones;
  std::vector<std::unique_ptr<PollingProblem>> polledClones;
  Evaluators evaluators;
  evaluators.problems.push_back(&polled);
  for (int w = 1; w < threads; ++w) {
    std::unique_ptr<BvpProblem> clone = problem.clone();
    if (!clone) break;
    polledClones.push_back(std::make_unique<PollingProblem>(*clone, options.cancel, deadline));
    evaluators.problems.push_back(polledClones.back().get());
    clones.push_back(std::move(clone));
  }
  std::unique_ptr<PointPool> pool;
  if (static_cast<int>(evaluators.problems.size()) == threads && threads > 1) {
    pool = std::make_unique<PointPool>(threads);
    evaluators.pool = pool.get();
  }
  Solver solver(polled, options, pool ? &evaluators : nullptr);
  try {
    return solver.run(t, y);
  } catch (const StopRequested& stop) {
    return solver.stopped(stop.status, t, y);
  }
}

}  // namespace payload::bvp
