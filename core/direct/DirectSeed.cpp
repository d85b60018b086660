#include "core/direct/DirectSeed.hpp"

#include "core/ocp/MaxPayloadSearch.hpp"

#include "core/direct/HermiteSimpsonNlp.hpp"
#include "core/direct/IpoptSolve.hpp"
#include "core/direct/PathLimitCache.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <memory>
#include <mutex>
#include <vector>
#include <stdexcept>

namespace payload::direct {

namespace {

using Clock = std::chrono::steady_clock;

double seconds(Clock::time_point since) { return std::chrono::duration<double>(Clock::now() - since).count(); }

// The start's samples at the 2N+1 collocation points (linear interpolation in time).
Eigen::MatrixXd pointsFrom(const WarmStart& w, int n, int intervals, double tf) {
  Eigen::MatrixXd stacked(3 * n, w.t.size());
  stacked << w.q, w.qd, w.U;
  const int points = 2 * intervals + 1;
  Eigen::MatrixXd out(3 * n, points);
  const int last = static_cast<int>(w.t.size()) - 1;
  for (int j = 0; j < points; ++j) {
    const double t = tf * j / (2.0 * intervals);  // s
    if (t <= w.t(0)) {
      out.col(j) = stacked.col(0);
    } else if (t >= w.t(last)) {
      out.col(j) = stacked.col(last);
    } else {
      const int k = static_cast<int>(std::upper_bound(w.t.data(), w.t.data() + last + 1, t) - w.t.data()) - 1;
      const double a = (t - w.t(k)) / (w.t(k + 1) - w.t(k));
      out.col(j) = (1.0 - a) * stacked.col(k) + a * stacked.col(k + 1);
    }
  }
  return out;
}

// The scaled costates at the points from the defect multipliers (DirectSeed.hpp).
Eigen::MatrixXd costatesAtPoints(const Eigen::MatrixXd& simpson, const Eigen::MatrixXd& hermite) {
  const int N = static_cast<int>(simpson.cols());
  Eigen::MatrixXd nu = Eigen::MatrixXd::Zero(simpson.rows(), 2 * N + 1);
  Eigen::VectorXd shares = Eigen::VectorXd::Zero(2 * N + 1);
  for (int k = 0; k < N; ++k) {
    const Eigen::VectorXd mid = -simpson.col(k);
    const Eigen::VectorXd half = 0.75 * hermite.col(k);  // (h/2)·dν/dt
    nu.col(2 * k + 1) = mid;
    nu.col(2 * k) += mid - half;
    nu.col(2 * k + 2) += mid + half;
    shares(2 * k) += 1.0;
    shares(2 * k + 2) += 1.0;
  }
  for (int k = 0; k <= N; ++k) nu.col(2 * k) /= shares(2 * k);
  return nu;
}

}  // namespace

FixedPayloadResult solveFixedPayload(const OptimalControlProblem& problem, const FixedPayloadOptions& options,
                                     const WarmStart* warm, const WarmStart* second) {
  const auto start = Clock::now();
  const int n = problem.dof();
  const int N = options.intervals;
  if (N < 1) throw std::invalid_argument("fixed-payload transcription: at least one interval");
  FixedPayloadResult out;
  out.intervals = N;
  out.status = "failed";
  if (std::string why = nonFiniteValue(problem); !why.empty()) {
    out.message = "not attempted: " + why;
    return out;
  }
  std::vector<WarmStart> starts;
  if (warm) starts.push_back(*warm);
  if (second) starts.push_back(*second);
  starts.push_back(inverseDynamicsGuess(problem, problem.mp));
  int infeasibleStarts = 0;
  for (const WarmStart& s : starts) {
    const double left = options.timeCap - seconds(start);
    if (left <= 0.0 || (options.cancel && options.cancel->load())) break;
    if (s.t.size() < 2 || s.q.rows() != n) continue;
    Ipopt::SmartPtr<HermiteSimpsonNlp> nlp =
        new HermiteSimpsonNlp(problem, N, pointsFrom(s, n, N, problem.tf), problem.mp, options.cancel, nullptr,
                              true, HermiteSimpsonNlp::Objective::RunningCost);
    const Ipopt::ApplicationReturnStatus status =
        solveWithIpopt(nlp, IpoptSettings{options.tol, options.maxIterations, left, true});
    ++out.starts;
    out.iterations += nlp->iterations();
    out.status = ipoptStatusName(status);
    if (status == Ipopt::Infeasible_Problem_Detected) ++infeasibleStarts;
    if (status == Ipopt::User_Requested_Stop || status == Ipopt::Maximum_CpuTime_Exceeded) break;
    if (status != Ipopt::Solve_Succeeded && status != Ipopt::Solved_To_Acceptable_Level) continue;
    const Eigen::MatrixXd& z = nlp->solutionPoints();
    out.solved = true;
    out.costateScale = nlp->costScale();
    out.t = Eigen::VectorXd::LinSpaced(2 * N + 1, 0.0, problem.tf);
    out.q = z.topRows(n);
    out.qd = z.middleRows(n, n);
    out.U = z.bottomRows(n);
    out.nu = costatesAtPoints(nlp->simpsonMultipliers(), nlp->hermiteMultipliers());
    out.largestDefect = nlp->largestDefect();
    std::vector<double> x(static_cast<size_t>(nlp->variables()));
    for (int j = 0; j < 2 * N + 1; ++j)
      for (int r = 0; r < 3 * n; ++r) x[static_cast<size_t>(j * 3 * n + r)] = z(r, j);
    x.back() = problem.mp;
    out.cost = nlp->costScale() * nlp->objectiveValue(x.data());  // J = ρ·(J/ρ)
    break;
  }
  out.infeasible = !out.solved && out.starts > 0 && infeasibleStarts == out.starts;
  char text[160];
  std::snprintf(text, sizeof text, "IPOPT, %d intervals, %d start%s, %d iterations: %s", N, out.starts,
                out.starts == 1 ? "" : "s", out.iterations, out.status.c_str());
  out.message = text;
  out.time_s = seconds(start);
  return out;
}

OcpResult indirectStartFrom(const OptimalControlProblem& problem, const FixedPayloadResult& direct) {
  OcpResult r;
  r.problem = problem;
  r.start = "direct";
  r.costateScale = direct.costateScale;
  const int n = problem.dof();
  r.bvp.t = direct.t;
  r.bvp.y.resize(4 * n, direct.t.size());
  r.bvp.y << direct.q, direct.qd, direct.nu;
  return r;
}

namespace {

// The direct method's payload limit on the seed mesh, computed once per arm, task and motors
// (MaxPayloadSearch tries many payloads of one problem).
struct Frontier {
  std::mutex mutex;
  const RobotModel* model = nullptr;
  std::vector<double> key;
  bool known = false;
  double mpLimit = NAN;  // kg, the better of the two starts' limits; NaN when neither found one
  double nearLimit = NAN;  // kg, from the neighbouring indirect solution
  int intervals = 0;
  bool otherClass = false;  // the inverse-dynamics start reached a higher limit than the neighbour's
  WarmStart best;           // the motion at mpLimit (collocation points)
};

// The direct limit on one mesh from one start (nullptr: the inverse-dynamics path at mp = 0).
LimitResult limitOnMesh(const OptimalControlProblem& problem, const FixedPayloadOptions& o, const WarmStart* start,
                        double timeCap_s) {
  LimitOptions lo;
  lo.intervals = o.intervals;
  lo.maxRefinements = 0;
  lo.maxIterations = o.maxIterations;
  lo.timeCap = timeCap_s;
  lo.cancel = o.cancel;
  if (o.frontierSettle_kg > 0.0) {  // FixedPayloadOptions::frontierSettle_kg
    lo.settleSpread_kg = o.frontierSettle_kg;
    lo.settleMu = 1e-5;
    lo.settleDefect = 1e-6;  // rad, rad/s: far below the seed mesh's own discretisation error
  }
  return start ? findPayloadLimit(problem, lo, start) : pathLimit(problem, lo);  // PathLimitCache.hpp
}

// The seed mesh for `problem`: a longer task gets proportionally more intervals (h of the
// default mesh at tf = 1 s).
FixedPayloadOptions seedMeshOptions(const FixedPayloadOptions& options, const OptimalControlProblem& problem,
                                    double timeCap_s, const std::atomic<bool>* cancel) {
  FixedPayloadOptions o = options;
  o.timeCap = std::min(o.timeCap, timeCap_s);
  o.cancel = cancel;
  o.intervals = std::max(options.intervals, static_cast<int>(std::ceil(options.intervals * problem.tf)));
  return o;
}

// The direct method's limit on the seed mesh, from the neighbour's motion (when there is
// one) and from the inverse-dynamics path (the payload problem has local maxima, one per
// homotopy class of motions; two starts find the better one more often than one), unless
// `f` holds it for this arm, task and motors already. The caller holds f.mutex. False when
// cancelled (f is then left unknown).
bool ensureFrontier(Frontier& f, const OptimalControlProblem& problem, const FixedPayloadOptions& o,
                    const WarmStart* warm, Clock::time_point start) {
  const std::vector<double> key = feasibilityKey(problem);
  if (f.known && f.key == key && f.model == problem.model.get()) return true;
  f.known = true;
  f.key = key;
  f.model = problem.model.get();
  f.intervals = o.intervals;
  f.mpLimit = f.nearLimit = NAN;
  f.otherClass = false;
  LimitResult fromNear;
  if (warm) {
    fromNear = limitOnMesh(problem, o, warm, o.timeCap - seconds(start));
    if (fromNear.intervals > 0) f.nearLimit = fromNear.mpLimit;
  }
  LimitResult fromPath = limitOnMesh(problem, o, nullptr, o.timeCap - seconds(start));
  const bool pathBetter = fromPath.intervals > 0 && !(fromPath.mpLimit <= f.nearLimit);
  const LimitResult& best = pathBetter ? fromPath : fromNear;
  if (best.intervals > 0) {
    f.mpLimit = best.mpLimit;
    f.best = WarmStart{best.t, best.q, best.qd, best.U, best.mpLimit};
    f.otherClass = warm && pathBetter;
  }
  if (o.cancel && o.cancel->load()) {
    f.known = false;
    return false;
  }
  return true;
}

SeedProvider seedProviderOn(const FixedPayloadOptions& options, const std::shared_ptr<Frontier>& frontier) {
  return [options, frontier](const OptimalControlProblem& problem, const OcpResult* near, double timeCap_s,
                             const std::atomic<bool>* cancel) {
    const auto start = Clock::now();
    FixedPayloadOptions o = seedMeshOptions(options, problem, timeCap_s, cancel);
    WarmStart warm;
    const bool haveWarm = near && near->bvp.nodes() >= 2 && near->dof() == problem.dof();
    if (haveWarm) warm = warmStartFrom(*near);
    WarmStart second;  // the better class's motion at the limit, when it is not the neighbour's
    Seed seed;
    char text[300];
    if (o.frontier) {
      // Above the direct method's limit on the same mesh no seed is attempted: at once,
      // instead of IPOPT's slow search for a motion that is not there.
      std::lock_guard<std::mutex> lock(frontier->mutex);
      if (!ensureFrontier(*frontier, problem, o, haveWarm ? &warm : nullptr, start)) {
        seed.message = "cancelled";
        return seed;
      }
      if (std::isfinite(frontier->mpLimit) && problem.mp > frontier->mpLimit) {
        seed.outcome = Seed::Outcome::Failed;
        std::snprintf(text, sizeof text,
                      "mp = %.5g kg is above the direct limit %.5g kg on the seed mesh (%d intervals, best of two "
                      "starts): no seed",
                      problem.mp, frontier->mpLimit, frontier->intervals);
        seed.message = text;
        return seed;
      }
      if (frontier->otherClass) second = frontier->best;
    }
    o.timeCap = std::max(1e-3, o.timeCap - seconds(start));
    const FixedPayloadResult d =
        solveFixedPayload(problem, o, haveWarm ? &warm : nullptr, second.t.size() >= 2 ? &second : nullptr);
    seed.message = d.message;
    if (d.solved) {
      seed.outcome = Seed::Outcome::Made;
      seed.start = indirectStartFrom(problem, d);
    } else {
      seed.outcome = d.infeasible ? Seed::Outcome::Infeasible : Seed::Outcome::Failed;
    }
    return seed;
  };
}

}  // namespace

SeedProvider directSeedProvider(FixedPayloadOptions options) {
  return seedProviderOn(options, std::make_shared<Frontier>());
}

void useDirectSeed(OcpSolveOptions& options, const FixedPayloadOptions& fixed) {
  options.seed = directSeedProvider(fixed);
}

void useDirectSeed(PayloadSearchOptions& options, const FixedPayloadOptions& given) {
  FixedPayloadOptions fixed = given;
  if (fixed.frontierSettle_kg == 0.0) fixed.frontierSettle_kg = kFrontierSettle * options.accuracy;  // kg
  auto frontier = std::make_shared<Frontier>();
  options.solve.seed = seedProviderOn(fixed, frontier);
  if (!fixed.frontier) return;
  options.limitGuess = [fixed, frontier](const OptimalControlProblem& problem, const OcpResult& first,
                                         const std::atomic<bool>* cancel) {
    const auto start = Clock::now();
    const FixedPayloadOptions o = seedMeshOptions(fixed, problem, fixed.timeCap, cancel);
    const bool haveWarm = first.bvp.nodes() >= 2 && first.dof() == problem.dof();
    const WarmStart warm = haveWarm ? warmStartFrom(first) : WarmStart{};
    std::lock_guard<std::mutex> lock(frontier->mutex);
    if (!ensureFrontier(*frontier, problem, o, haveWarm ? &warm : nullptr, start)) return double(NAN);
    return frontier->mpLimit;
  };
}

}  // namespace payload::direct
