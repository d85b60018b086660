#include "core/bvp/ShootingSolver.hpp"

#include "core/bvp/BvpProblem.hpp"
#include "core/bvp/SolveLimits.hpp"

#include <Eigen/LU>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <memory>
#include <stdexcept>
#include <string>

namespace payload::bvp {

namespace {

using Clock = std::chrono::steady_clock;

// Componentwise scale of the unknowns: each component by its largest magnitude over the
// nodes (floored at absTol), as the collocation solver does.
Eigen::VectorXd componentScale(const Eigen::MatrixXd& S, double absTol) {
  return S.cwiseAbs().rowwise().maxCoeff().array().max(absTol).matrix();
}

double scaledMax(const Eigen::VectorXd& v, const Eigen::VectorXd& scale) {
  const int d = static_cast<int>(scale.size());
  const Eigen::Map<const Eigen::MatrixXd> blocks(v.data(), d, v.size() / d);
  return (blocks.array().colwise() / scale.array()).abs().maxCoeff();
}

double scaledSquaredNorm(const Eigen::VectorXd& v, const Eigen::VectorXd& scale) {
  const int d = static_cast<int>(scale.size());
  const Eigen::Map<const Eigen::MatrixXd> blocks(v.data(), d, v.size() / d);
  return (blocks.array().colwise() / scale.array()).square().sum();
}

// Nodes τ and node values s from the guess: M + 1 mesh points nearest to a uniform
// division when the guess has enough of them, else a uniform division with linear
// interpolation of the guess.
void chooseNodes(const Eigen::VectorXd& t, const Eigen::MatrixXd& Y, int M, bool fromMesh,
                 Eigen::VectorXd& tau, Eigen::MatrixXd& S) {
  const int N = static_cast<int>(t.size());
  const double a = t(0), b = t(N - 1);
  tau.resize(M + 1);
  S.resize(Y.rows(), M + 1);
  if (fromMesh && N >= M + 1) {
    int previous = -1;
    for (int k = 0; k <= M; ++k) {
      const double target = a + (b - a) * k / M;
      const double* begin = t.data();
      int j = static_cast<int>(std::lower_bound(begin, begin + N, target) - begin);
      if (j >= N) j = N - 1;
      if (j > 0 && std::abs(t(j - 1) - target) <= std::abs(t(j) - target)) --j;
      j = std::max(j, previous + 1);
      j = std::min(j, N - 1 - (M - k));
      tau(k) = t(j);
      S.col(k) = Y.col(j);
      previous = j;
    }
    return;
  }
  for (int k = 0; k <= M; ++k) {
    const double time = k == M ? b : a + (b - a) * k / M;
    const int i = findInterval(t, time);
    const double s = std::clamp((time - t(i)) / (t(i + 1) - t(i)), 0.0, 1.0);
    tau(k) = time;
    S.col(k) = (1.0 - s) * Y.col(i) + s * Y.col(i + 1);
  }
}

std::string format(const char* pattern, double a, double b = 0.0, double c = 0.0) {
  char buffer[256];
  std::snprintf(buffer, sizeof buffer, pattern, a, b, c);
  return buffer;
}

class Shooter {
 public:
  Shooter(BvpProblem& problem, const ShootingOptions& options) : problem_(problem), options_(options) {}

  BvpSolution run(const Eigen::VectorXd& t, const Eigen::MatrixXd& Y);

 private:
  enum class Outcome { Ok, Failed, NonFinite, Stop };

  Outcome evaluate(const Eigen::MatrixXd& S, Eigen::VectorXd& F, bool jacobian);
  Outcome fromSegment(SegmentOutcome outcome, int segment);
  bool shouldStop();
  void report(double correction);
  BvpSolution finish(BvpStatus status, std::string message);
  BvpSolution finalPass(const Eigen::VectorXd& scale);

  BvpProblem& problem_;
  const ShootingOptions& options_;
  std::unique_ptr<SegmentIntegrator> integrator_;
  BvpStatistics stats_;
  Clock::time_point start_ = Clock::now();
  BvpStatus stopReason_ = BvpStatus::Converged;
  std::string failure_;
  int d_ = 0, M_ = 0;
  Eigen::VectorXd tau_;
  Eigen::MatrixXd S_;
  Eigen::MatrixXd jac_;  // (M + 1) d square
  double lastResidual_ = -1.0;
  // The last integrated solution (for a failed solve's output).
  Eigen::VectorXd outT_;
  Eigen::MatrixXd outY_, outF_;
};

bool Shooter::shouldStop() {
  const BvpStatus limit = checkLimits(options_, start_, stats_.newtonIterations);
  if (limit == BvpStatus::Converged) return false;
  stopReason_ = limit;
  return true;
}

Shooter::Outcome Shooter::fromSegment(SegmentOutcome outcome, int segment) {
  switch (outcome) {
    case SegmentOutcome::Ok:
      return Outcome::Ok;
    case SegmentOutcome::Cancelled:
      stopReason_ = BvpStatus::Cancelled;
      return Outcome::Stop;
    case SegmentOutcome::TimeCap:
      stopReason_ = BvpStatus::TimeCap;
      return Outcome::Stop;
    case SegmentOutcome::NonFinite:
      failure_ = "segment " + std::to_string(segment) + ": " + integrator_->message();
      return Outcome::NonFinite;
    case SegmentOutcome::Failed:
      break;
  }
  failure_ = "the integration of segment " + std::to_string(segment) + " failed: " + integrator_->message();
  return Outcome::Failed;
}

// F = [φ_k(s_k) − s_{k+1}, k < M; g(s_0, s_M)] and, with jacobian, its Jacobian in jac_.
Shooter::Outcome Shooter::evaluate(const Eigen::MatrixXd& S, Eigen::VectorXd& F, bool jacobian) {
  const int d = d_, M = M_;
  F.resize((M + 1) * d);
  if (jacobian) jac_.setZero((M + 1) * d, (M + 1) * d);
  Eigen::VectorXd end(d);
  Eigen::MatrixXd G(d, d);
  for (int k = 0; k < M; ++k) {
    const SegmentOutcome outcome =
        integrator_->integrate(tau_(k), tau_(k + 1), S.col(k), end, jacobian ? &G : nullptr, nullptr);
    if (outcome != SegmentOutcome::Ok) return fromSegment(outcome, k);
    F.segment(k * d, d) = end - S.col(k + 1);
    if (jacobian) {
      jac_.block(k * d, k * d, d, d) = G;
      jac_.block(k * d, (k + 1) * d, d, d) = -Eigen::MatrixXd::Identity(d, d);
    }
  }
  Eigen::VectorXd g(d);
  Eigen::MatrixXd A = Eigen::MatrixXd::Zero(d, d), B = Eigen::MatrixXd::Zero(d, d);
  try {
    problem_.boundary(S.col(0), S.col(M), g, jacobian ? &A : nullptr, jacobian ? &B : nullptr);
  } catch (const std::exception& error) {
    failure_ = std::string("boundary conditions: ") + error.what();
    return Outcome::Failed;
  }
  F.segment(M * d, d) = g;
  if (jacobian) {
    jac_.block(M * d, 0, d, d) = A;
    jac_.block(M * d, M * d, d, d) += B;
  }
  if (!F.allFinite() || (jacobian && !jac_.allFinite())) {
    failure_ = "non-finite matching or boundary defects";
    return Outcome::NonFinite;
  }
  return Outcome::Ok;
}

void Shooter::report(double correction) {
  if (!options_.progress) return;
  BvpProgress progress;
  progress.newtonIteration = stats_.newtonIterations;
  progress.correction = correction;
  progress.maxResidual = lastResidual_;
  progress.nodes = M_ + 1;
  progress.t = &tau_;
  progress.y = &S_;
  options_.progress(progress);
}

BvpSolution Shooter::finish(BvpStatus status, std::string message) {
  BvpSolution solution;
  solution.status = status;
  solution.message = std::move(message);
  if (outT_.size() >= 2) {
    solution.t = outT_;
    solution.y = outY_;
    solution.yp = outF_;
  } else {
    // No integrated trajectory: the nodes, with slopes where they can be had.
    solution.t = tau_;
    solution.y = S_;
    solution.yp = Eigen::MatrixXd::Zero(S_.rows(), S_.cols());
    Eigen::VectorXd f;
    for (int k = 0; k < S_.cols(); ++k) {
      try {
        problem_.evaluate(tau_(k), S_.col(k), f, nullptr);
        if (f.size() == S_.rows()) solution.yp.col(k) = f;
      } catch (const std::exception&) {
      }
    }
  }
  stats_.nodes = static_cast<int>(solution.t.size());
  stats_.maxResidual = lastResidual_;
  stats_.time_s = std::chrono::duration<double>(Clock::now() - start_).count();
  solution.stats = stats_;
  return solution;
}

// Integrates every segment once more from the converged nodes, recording dense output.
BvpSolution Shooter::finalPass(const Eigen::VectorXd& scale) {
  const int d = d_, M = M_;
  SegmentRecord record;
  Eigen::VectorXd f(d), end(d);
  try {
    problem_.evaluate(tau_(0), S_.col(0), f, nullptr);
  } catch (const std::exception& error) {
    return finish(BvpStatus::NewtonStalled, std::string("not converged: ") + error.what());
  }
  record.t.push_back(tau_(0));
  record.y.push_back(S_.col(0));
  record.f.push_back(f);
  Eigen::VectorXd defects((M + 1) * d);
  defects.setZero();
  for (int k = 0; k < M; ++k) {
    const SegmentOutcome outcome =
        integrator_->integrate(tau_(k), tau_(k + 1), S_.col(k), end, nullptr, &record);
    if (outcome != SegmentOutcome::Ok) {
      const Outcome o = fromSegment(outcome, k);
      if (o == Outcome::Stop) return finish(stopReason_, statusDescription(stopReason_));
      return finish(o == Outcome::NonFinite ? BvpStatus::NonFinite : BvpStatus::NewtonStalled,
                    "not converged: " + failure_);
    }
    defects.segment(k * d, d) = end - S_.col(k + 1);
  }
  // Strictly increasing times only (a switch can coincide with a recorded step).
  std::vector<int> keep;
  for (int i = 0; i < static_cast<int>(record.t.size()); ++i) {
    if (keep.empty() || record.t[i] > record.t[keep.back()] + 1e-14 * (1.0 + std::abs(record.t[i])))
      keep.push_back(i);
  }
  const int nodes = static_cast<int>(keep.size());
  outT_.resize(nodes);
  outY_.resize(d, nodes);
  outF_.resize(d, nodes);
  for (int i = 0; i < nodes; ++i) {
    outT_(i) = record.t[keep[i]];
    outY_.col(i) = record.y[keep[i]];
    outF_.col(i) = record.f[keep[i]];
  }
  outT_(nodes - 1) = tau_(M);
  if (!outY_.allFinite() || !outF_.allFinite()) {
    return finish(BvpStatus::NonFinite, "not converged: non-finite values in the recorded trajectory");
  }
  lastResidual_ = scaledMax(defects, scale);
  return finish(BvpStatus::Converged,
                format("converged: largest scaled matching defect %.3g after %.0f Newton iterations on %.0f "
                       "segments",
                       lastResidual_, stats_.newtonIterations, M));
}

BvpSolution Shooter::run(const Eigen::VectorXd& t, const Eigen::MatrixXd& Y) {
  d_ = problem_.dimension();
  M_ = std::max(1, options_.segments);
  const int d = d_;
  if (d < 1 || t.size() < 2 || Y.rows() != d || Y.cols() != t.size() || !t.allFinite() || !Y.allFinite()) {
    tau_ = t;
    S_ = Y;
    BvpSolution out =
        finish(BvpStatus::BadInput, "bad input: the initial mesh and guess do not match the problem");
    out.yp.setZero(Y.rows(), Y.cols());
    return out;
  }
  for (int i = 0; i + 1 < t.size(); ++i) {
    if (!(t(i + 1) > t(i))) {
      tau_ = t;
      S_ = Y;
      return finish(BvpStatus::BadInput, "bad input: the mesh is not strictly increasing");
    }
  }
  chooseNodes(t, Y, M_, options_.nodesFromMesh, tau_, S_);

  SegmentSettings settings;
  settings.relTol = options_.tol * options_.integratorTolFactor;
  // Absolute tolerance per component from the guess's magnitudes.
  settings.absTol = settings.relTol * componentScale(Y, options_.absTol);
  settings.maxSteps = options_.maxStepsPerSegment;
  settings.sensitivityErrorControl = options_.sensitivityErrorControl;
  settings.maxSwitches = options_.maxSwitchesPerSegment;
  settings.maxOutputGap = (tau_(M_) - tau_(0)) / (M_ * std::max(1, options_.outputPointsPerSegment));
  settings.switching = options_.switching;
  settings.switchingCount = options_.switching ? options_.switchingCount : 0;
  settings.cancel = options_.cancel;
  settings.deadline = start_ + std::chrono::duration_cast<Clock::duration>(
                                   std::chrono::duration<double>(std::max(0.0, options_.timeCap)));
  try {
    integrator_ = std::make_unique<SegmentIntegrator>(problem_, settings);
  } catch (const std::exception& error) {
    return finish(BvpStatus::BadInput, std::string("bad input: SUNDIALS set-up failed: ") + error.what());
  }

  constexpr double kSigma = 0.2;
  constexpr int kMaxHalvings = 6;
  const double tolerance = 0.1 * options_.tol;
  // The defects F always come from integrations without sensitivities, the same as the
  // line search's trials and the final pass: with them in CVODES' error test the step
  // sequence differs, and so would F by the integration error, a noise floor the line
  // search could not get below. The sensitivity pass gives only the Jacobian.
  Eigen::VectorXd F, trialF, unused;
  Eigen::MatrixXd trial;
  auto failed = [&](Outcome outcome) {
    if (outcome == Outcome::Stop) return finish(stopReason_, statusDescription(stopReason_));
    if (outcome == Outcome::NonFinite) return finish(BvpStatus::NonFinite, "not converged: " + failure_);
    return finish(BvpStatus::NewtonStalled, "not converged: " + failure_);
  };
  if (shouldStop()) return finish(stopReason_, statusDescription(stopReason_));
  if (const Outcome outcome = evaluate(S_, F, false); outcome != Outcome::Ok) return failed(outcome);
  for (;;) {
    if (shouldStop()) return finish(stopReason_, statusDescription(stopReason_));
    const Eigen::VectorXd scale = componentScale(S_, options_.absTol);
    if (const Outcome outcome = evaluate(S_, unused, true); outcome != Outcome::Ok) return failed(outcome);
    ++stats_.jacobianEvaluations;
    lastResidual_ = scaledMax(F, scale);
    // Factor the equilibrated matrix R⁻¹ J C (C: the unknowns' scales, R: row maxima), so
    // that costates 1e4 times the angles do not pass for singularity: J⁻¹ = C (R⁻¹JC)⁻¹ R⁻¹.
    const Eigen::VectorXd columns = scale.replicate(M_ + 1, 1);
    jac_ = jac_ * columns.asDiagonal();
    Eigen::VectorXd rows = jac_.cwiseAbs().rowwise().maxCoeff();
    if (!(rows.minCoeff() > 0.0)) {
      return finish(BvpStatus::SingularJacobian, "not converged: the shooting Jacobian has a zero row");
    }
    rows = rows.cwiseInverse();
    jac_ = rows.asDiagonal() * jac_;
    const Eigen::PartialPivLU<Eigen::MatrixXd> lu(jac_);
    const double rcond = lu.rcond();
    if (!(rcond > 1e-14)) {
      return finish(
          BvpStatus::SingularJacobian,
          format("not converged: the shooting Jacobian is singular (reciprocal condition %.3g)", rcond));
    }
    auto solve = [&](const Eigen::VectorXd& rhs) -> Eigen::VectorXd {
      return columns.asDiagonal() * lu.solve(rows.asDiagonal() * rhs);
    };
    const Eigen::VectorXd step = -solve(F);
    if (!step.allFinite())
      return finish(BvpStatus::SingularJacobian, "not converged: the shooting Jacobian is singular");
    const double stepNorm2 = scaledSquaredNorm(step, scale);
    const double correction = scaledMax(step, scale);
    ++stats_.newtonIterations;
    const Eigen::Map<const Eigen::MatrixXd> stepBlocks(step.data(), d, M_ + 1);
    if (correction < tolerance) {
      S_ += stepBlocks;
      report(correction);
      return finalPass(scale);
    }
    // Affine-invariant line search on ‖J⁻¹ F(S + αΔ)‖² with the current factorisation.
    double alpha = 1.0, nextCorrection = correction;
    bool accepted = false;
    for (int halving = 0; halving <= kMaxHalvings; ++halving) {
      trial = S_ + alpha * stepBlocks;
      const Outcome o = evaluate(trial, trialF, false);
      if (o == Outcome::Stop) return finish(stopReason_, statusDescription(stopReason_));
      if (o == Outcome::Ok) {
        const Eigen::VectorXd next = solve(trialF);
        if (next.allFinite() && scaledSquaredNorm(next, scale) <= (1.0 - 2.0 * alpha * kSigma) * stepNorm2) {
          accepted = true;
          nextCorrection = scaledMax(next, scale);
          break;
        }
      }
      alpha *= 0.5;
    }
    if (!accepted) {
      report(correction);
      return finish(BvpStatus::NewtonStalled,
                    format("not converged: Newton's method stalled (no decrease along the step; scaled "
                           "correction %.3g, defect %.3g)",
                           correction, lastResidual_));
    }
    S_ = trial;
    F = trialF;
    report(alpha * correction);
    if (alpha * correction < tolerance && (alpha == 1.0 || nextCorrection < tolerance))
      return finalPass(scale);
  }
}

}  // namespace

BvpSolution solveShooting(BvpProblem& problem, const Eigen::VectorXd& t, const Eigen::MatrixXd& y,
                          const ShootingOptions& options) {
  Shooter shooter(problem, options);
  return shooter.run(t, y);
}

}  // namespace payload::bvp
