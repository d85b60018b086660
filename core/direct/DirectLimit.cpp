#include "core/direct/DirectLimit.hpp"

#include "core/ocp/OcpSolver.hpp"

#include "core/direct/HermiteSimpsonNlp.hpp"
#include "core/direct/IpoptSolve.hpp"
#include "core/direct/LimitReplay.hpp"
#include "core/direct/LimitTrajectory.hpp"
#include "core/direct/MeshRefinement.hpp"
#include "core/ocp/OcpResult.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <stdexcept>
#include <vector>

namespace payload::direct {

namespace {

using Clock = std::chrono::steady_clock;

double seconds(Clock::time_point since) {
  return std::chrono::duration<double>(Clock::now() - since).count();
}

// Linear interpolation of a sampled column set at time t (clamped to the grid).
Eigen::VectorXd interpolate(const Eigen::VectorXd& grid, const Eigen::MatrixXd& values, double t) {
  const int last = static_cast<int>(grid.size()) - 1;
  if (t <= grid(0)) return values.col(0);
  if (t >= grid(last)) return values.col(last);
  const double* begin = grid.data();
  const int k = static_cast<int>(std::upper_bound(begin, begin + last + 1, t) - begin) - 1;
  const double w = (t - grid(k)) / (grid(k + 1) - grid(k));
  return (1.0 - w) * values.col(k) + w * values.col(k + 1);
}

// The warm start at the given times (s), as the (3n) × times columns [q; q̇; U].
Eigen::MatrixXd guessAtTimes(const WarmStart& warm, int n, const Eigen::VectorXd& times) {
  if (warm.t.size() < 2 || warm.q.rows() != n || warm.qd.rows() != n || warm.U.rows() != n ||
      warm.q.cols() != warm.t.size() || warm.qd.cols() != warm.t.size() || warm.U.cols() != warm.t.size())
    throw std::invalid_argument("direct transcription: warm start of the wrong size");
  Eigen::MatrixXd stacked(3 * n, warm.t.size());
  stacked << warm.q, warm.qd, warm.U;
  Eigen::MatrixXd out(3 * n, times.size());
  for (int j = 0; j < times.size(); ++j) out.col(j) = interpolate(warm.t, stacked, times(j));
  return out;
}

// At the 2N+1 collocation points of N uniform intervals on [0, tf].
Eigen::MatrixXd guessAtPoints(const WarmStart& warm, int n, int intervals, double tf) {
  Eigen::VectorXd times(2 * intervals + 1);  // s
  for (int j = 0; j <= 2 * intervals; ++j) times(j) = tf * j / (2.0 * intervals);
  return guessAtTimes(warm, n, times);
}

}  // namespace

WarmStart warmStartFrom(const OcpResult& result, int samples) {
  const Trajectory tr = sampleTrajectory(result, samples);
  if (tr.t.size() < 2) throw std::invalid_argument("direct transcription: the indirect solution is empty");
  return WarmStart{tr.t, tr.q, tr.qd, tr.U, result.problem.mp};
}

WarmStart inverseDynamicsGuess(const OptimalControlProblem& problem, double mp, int samples) {
  const int n = problem.dof();
  if (!problem.model) throw std::invalid_argument("direct transcription: the problem has no model");
  DynamicsWorkspace ws(*problem.model);
  WarmStart out;
  out.mp = mp;
  out.t = Eigen::VectorXd::LinSpaced(samples, 0.0, problem.tf);
  out.q.resize(n, samples);
  out.qd.resize(n, samples);
  out.U.resize(n, samples);
  const Eigen::VectorXd dq = problem.qf - problem.q0;  // rad
  const double tf = problem.tf;
  Eigen::VectorXd qdd(n), tau(n);
  for (int k = 0; k < samples; ++k) {
    const double s = out.t(k) / tf;
    const double p = s * s * s * (10.0 - 15.0 * s + 6.0 * s * s);
    const double dp = 30.0 * s * s * (1.0 - s) * (1.0 - s) / tf;
    const double ddp = 60.0 * s * (1.0 - s) * (1.0 - 2.0 * s) / (tf * tf);
    out.q.col(k) = problem.q0 + p * dq;
    out.qd.col(k) = dp * dq;
    qdd = ddp * dq;
    inverseDynamics(ws, out.q.col(k), out.qd.col(k), qdd, mp, tau);
    out.U.col(k) = tau;
  }
  return out;
}

LimitResult findPayloadLimit(const OptimalControlProblem& problem, const LimitOptions& options,
                             const WarmStart* warm) {
  const auto start = Clock::now();
  const int n = problem.dof();
  LimitResult result;
  result.status = "failed";
  if (options.intervals < 1) throw std::invalid_argument("direct limit: intervals must be at least 1");
  if (std::string why = nonFiniteValue(problem); !why.empty()) {
    result.status = "non_finite";
    result.message = "not attempted: " + why;
    result.time_s = seconds(start);
    return result;
  }
  const std::shared_ptr<const RobotModel> model = limitModel(problem);

  // The first mesh: uniform, from the warm start (or the inverse-dynamics path).
  Eigen::VectorXd nodes = Eigen::VectorXd::LinSpaced(options.intervals + 1, 0.0, problem.tf);  // s
  Eigen::MatrixXd guess;
  {
    const WarmStart first = warm ? *warm : inverseDynamicsGuess(problem, 0.0);
    guess = guessAtPoints(first, n, options.intervals, problem.tf);
  }
  double mpGuess = warm ? warm->mp : 0.0;
  NlpMultipliers multipliers;
  double previous = NAN;
  double lastReplay = INFINITY;      // rad or rad/s
  bool converged = false;            // the error refinement's criterion met
  LimitResult acceptedBeforeReplay;  // the converged result, kept if a replay mesh fails
  const int maxMeshes = options.maxRefinements + 1 + std::max(0, options.replayRefinements);
  for (int meshIndex = 0; meshIndex < maxMeshes; ++meshIndex) {
    const int intervals = static_cast<int>(nodes.size()) - 1;
    const double left = options.timeCap - seconds(start);
    if (left <= 0.0) {
      result.status = "time_cap";
      result.message = "time cap reached before mesh of " + std::to_string(intervals) + " intervals";
      break;
    }
    const auto meshStart = Clock::now();
    // One IPOPT solve of this mesh from `g` (at its collocation points) and mpG (kg).
    auto solveMesh = [&](const Eigen::MatrixXd& g, double mpG, const NlpMultipliers& startMultipliers,
                         double timeLeft) {
      Ipopt::SmartPtr<HermiteSimpsonNlp> p = new HermiteSimpsonNlp(
          problem, nodes, g, mpG, options.cancel,
          [&](int iteration, double mp) {
            if (options.progress) options.progress(LimitProgress{intervals, iteration, mp});
          },
          options.exactHessian);
      if (options.warmMultipliers && !startMultipliers.empty()) p->setStartMultipliers(startMultipliers);
      if (options.torqueRegularisation > 0.0) {
        const double tolGuess = std::max(options.refineTol, options.refineRelTol * std::abs(mpG));  // kg
        p->setTorqueRegularisation(options.torqueRegularisation * tolGuess / (n * problem.tf));    // kg/s
      }
      if (meshIndex == 0 && options.maxRefinements > 0 && options.firstMeshSettle > 0.0 &&
          !(options.settleSpread_kg > 0.0)) {
        // The first mesh only starts the next one (the refinement converges on two meshes
        // that agree): it settles at firstMeshSettle·tol (LimitOptions).
        p->setSettledStop(options.firstMeshSettle * options.refineTol, options.firstMeshSettle * options.refineRelTol,
                          options.settleWindow, 1e-6, 1e-5);
      } else if (options.settleFraction > 0.0) {
        const bool fixedSpread = options.settleSpread_kg > 0.0;  // kg, else a fraction of the tolerance
        p->setSettledStop(fixedSpread ? options.settleSpread_kg : options.settleFraction * options.refineTol,
                          fixedSpread ? 0.0 : options.settleFraction * options.refineRelTol, options.settleWindow,
                          options.settleDefect, options.settleMu);
      }
      IpoptSettings settings{options.tol, options.maxIterations, timeLeft, options.exactHessian};
      settings.timingStatistics = options.timingStatistics;
      const Ipopt::ApplicationReturnStatus st = solveWithIpopt(p, settings);
      return std::make_pair(p, st);
    };
    auto isSolved = [](const Ipopt::SmartPtr<HermiteSimpsonNlp>& p, Ipopt::ApplicationReturnStatus st) {
      return st == Ipopt::Solve_Succeeded || st == Ipopt::Solved_To_Acceptable_Level || p->stoppedSettled();
    };
    auto [nlp, status] = solveMesh(guess, mpGuess, multipliers, left);
    int restartIterations = 0;
    bool restarted = false;
    // A finer mesh that lost more than kMeshDrop of the coarser mesh's payload: started from
    // the coarser solution, IPOPT can fall into another local maximum (a two-link task: 1.90 kg
    // on 20 intervals, 1.26 kg on 38, where an indirect motion replayed open loop carries 1.92
    // kg). The mesh is solved again from the warm start and the better of the two kept.
    constexpr double kMeshDrop = 0.05;
    if (warm && meshIndex > 0 && !converged && isSolved(nlp, status) && std::isfinite(previous) &&
        nlp->solutionMp() < (1.0 - kMeshDrop) * previous && !(options.cancel && options.cancel->load())) {
      const double timeLeft = options.timeCap - seconds(start);
      if (timeLeft > 0.0) {
        auto [again, againStatus] =
            solveMesh(guessAtTimes(*warm, n, nlp->pointTimes()), warm->mp, NlpMultipliers{}, timeLeft);
        const int first = nlp->iterations();
        const bool cancelled = options.cancel && options.cancel->load();
        if (cancelled || (isSolved(again, againStatus) && again->solutionMp() > nlp->solutionMp())) {
          restarted = !cancelled;
          restartIterations = first;  // the mesh's iterations: both solves
          nlp = again;                // cancelled: reported as such below
          status = againStatus;
        } else {
          restartIterations = again->iterations();
        }
      }
    }
    MeshSolve mesh;
    mesh.intervals = intervals;
    mesh.mp = nlp->solutionMp();
    mesh.iterations = nlp->iterations() + restartIterations;  // both solves when it was solved again
    mesh.restartedFromWarm = restarted;
    mesh.time_s = seconds(meshStart);
    mesh.largestDefect = nlp->largestDefect();
    mesh.status = nlp->stoppedSettled() ? "settled" : ipoptStatusName(status);
    mesh.regularisation = nlp->torqueRegularisationValue();
    {
      const Eigen::VectorXd widths = nodes.tail(intervals) - nodes.head(intervals);
      mesh.smallestInterval = widths.minCoeff();
      mesh.largestInterval = widths.maxCoeff();
    }
    result.iterations += mesh.iterations;
    const bool solved = isSolved(nlp, status);
    if (!solved) {
      result.meshes.push_back(mesh);
      const bool cancelled = status == Ipopt::User_Requested_Stop ||
                             (options.cancel && options.cancel->load(std::memory_order_relaxed));
      if (converged && !cancelled) {  // a replay mesh failed: the converged mesh stands
        const int iterations = result.iterations;
        std::vector<MeshSolve> meshes = result.meshes;
        result = acceptedBeforeReplay;
        result.iterations = iterations;
        result.meshes = meshes;
        result.message += "; the replay mesh of " + std::to_string(intervals) + " intervals: " + mesh.status;
        break;
      }
      result.ok = false;
      result.status = cancelled                                   ? "cancelled"
                      : status == Ipopt::Maximum_CpuTime_Exceeded ? "time_cap"
                      : result.intervals > 0                      ? "not_converged"
                                                                  : "failed";
      result.message = "IPOPT on " + std::to_string(intervals) + " intervals: " + mesh.status;
      break;
    }
    // Accept this mesh.
    const Eigen::MatrixXd& z = nlp->solutionPoints();
    result.mpLimit = mesh.mp;
    result.intervals = intervals;
    result.meshPoints = 2 * intervals + 1;
    result.t = nlp->pointTimes();
    result.q = z.topRows(n);
    result.qd = z.middleRows(n, n);
    result.U = z.bottomRows(n);
    result.lambda = -nlp->simpsonMultipliers();
    multipliers = nlp->solutionMultipliers();
    const HsInterpolant motion = limitMotion(problem, result);
    const Eigen::VectorXd eps = payloadErrorPerInterval(*model, mesh.mp, motion, result.lambda);  // kg
    mesh.errorEstimate = eps.sum();
    result.errorEstimate = mesh.errorEstimate;
    const double tol = std::max(options.refineTol, options.refineRelTol * std::abs(mesh.mp));  // kg
    char text[200];
    std::vector<bool> split(static_cast<size_t>(intervals), false);
    if (!converged) {
      const bool steady = !std::isnan(previous) && std::abs(mesh.mp - previous) < tol;
      previous = mesh.mp;
      if (steady && mesh.errorEstimate < tol) {
        converged = true;
        result.ok = true;
        result.status = "converged";
        std::snprintf(text, sizeof text,
                      "mesh of %d intervals within %.3g kg of the previous one, error estimate %.3g kg",
                      intervals, tol, mesh.errorEstimate);
        result.message = text;
        acceptedBeforeReplay = result;
        acceptedBeforeReplay.meshes.push_back(mesh);
      } else {
        // Equidistribution: every interval above its share of the tolerance is halved; when
        // the estimate is met but mp still moved, the worst tenth.
        const double share = tol / (2.0 * intervals);
        int count = 0;
        for (int k = 0; k < intervals; ++k) count += (split[static_cast<size_t>(k)] = eps(k) > share) ? 1 : 0;
        if (count == 0) {
          std::vector<int> order(static_cast<size_t>(intervals));
          for (int k = 0; k < intervals; ++k) order[static_cast<size_t>(k)] = k;
          std::sort(order.begin(), order.end(), [&](int a, int b) { return eps(a) > eps(b); });
          for (int r = 0; r < std::max(1, intervals / 10); ++r) split[static_cast<size_t>(order[r])] = true;
        }
        mesh.refinedOn = "error";
        if (meshIndex >= options.maxRefinements) {
          result.meshes.push_back(mesh);
          result.status = "not_converged";
          result.message = "mesh refinement cap reached at " + std::to_string(intervals) + " intervals";
          break;
        }
      }
    }
    if (converged) {
      if (meshIndex > 0 && result.replayRefinements >= options.replayRefinements) {
        result.meshes.push_back(mesh);
        break;
      }
      // The replay: refine where the motion departs.
      LimitReplayOptions ro;
      ro.local = true;
      ro.cancel = options.cancel;
      const LimitReplayResult replay = replayLimit(problem, result, ro);
      mesh.replayDeviation = replay.ok ? replay.maxDeviation() : INFINITY;
      result.replayDeviation = mesh.replayDeviation;
      // Stop when within replayTol, at the cap, or when the last replay mesh did not halve the
      // departure (an unstable arm amplifies any residual open loop: a finer mesh then does
      // not help; the Panda: 298 → 249 rad).
      const bool improved = mesh.replayDeviation < 0.5 * lastReplay;
      lastReplay = std::min(lastReplay, mesh.replayDeviation);
      if (!improved) {  // the mesh before stands
        const int iterations = result.iterations;
        std::vector<MeshSolve> meshes = result.meshes;
        meshes.push_back(mesh);
        result = acceptedBeforeReplay;
        result.iterations = iterations;
        result.meshes = meshes;
        std::snprintf(text, sizeof text,
                      "; the replay mesh of %d intervals does not halve the replay's departure (%.3g): %d "
                      "intervals kept",
                      intervals, mesh.replayDeviation, result.intervals);
        result.message += text;
        break;
      }
      acceptedBeforeReplay = result;
      acceptedBeforeReplay.meshes.push_back(mesh);
      if (result.replayRefinements >= options.replayRefinements ||
          !(mesh.replayDeviation > options.replayTol) || replay.localDeviation.size() != intervals) {
        result.meshes.push_back(mesh);
        if (result.replayRefinements > 0) {
          std::snprintf(text, sizeof text, "; open-loop replay within %.3g after %d replay mesh(es)",
                        mesh.replayDeviation, result.replayRefinements);
          result.message += text;
        }
        break;
      }
      const double worst = replay.localDeviation.maxCoeff();
      for (int k = 0; k < intervals; ++k)
        split[static_cast<size_t>(k)] = replay.localDeviation(k) >= 0.1 * worst || !std::isfinite(worst);
      mesh.refinedOn = "replay";
      ++result.replayRefinements;
    }
    result.meshes.push_back(mesh);
    if (converged) acceptedBeforeReplay.meshes = result.meshes;
    const Eigen::VectorXd finer = splitIntervals(nodes, split);
    if (finer.size() - 1 > options.maxIntervals) {
      if (!converged) {
        result.status = "not_converged";
        result.message = "mesh refinement cap reached at " + std::to_string(intervals) + " intervals (next " +
                         std::to_string(finer.size() - 1) + ")";
      } else {
        result.message += "; the replay mesh would exceed the interval cap";
      }
      break;
    }
    guess = pointsOnMesh(motion, finer);
    mpGuess = mesh.mp;
    // The multipliers are carried only from a mesh whose error estimate is below 15 % of its
    // mp_limit: a coarser solution's active set is not the fine problem's, and its duals can
    // steer IPOPT to another local maximum (the Panda: 19.75 kg instead of 20.20 from 40
    // intervals with an estimate of 4.6 kg, 23 %), where its primal values alone do not; the
    // PUMA's 20 intervals (estimate 11 %) cut the next mesh's iterations from 240 to 39.
    if (!multipliers.empty() && mesh.errorEstimate < 0.15 * std::abs(mesh.mp))
      multipliers = transferMultipliers(multipliers, nodes, finer, n);
    else
      multipliers = NlpMultipliers{};
    nodes = finer;
  }
  result.time_s = seconds(start);
  return result;
}

}  // namespace payload::direct
