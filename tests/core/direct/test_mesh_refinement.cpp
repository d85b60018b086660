// Refinement of the direct limit's mesh on its error estimate (core/direct/MeshRefinement):
// the transcription on a non-uniform mesh against finite differences, the payload error
// estimate against the true change of mp_limit under refinement, local refinement against
// uniform doubling, the multiplier warm start, and the regularised objective's derivatives.

#include "core/direct/DirectLimit.hpp"
#include "core/direct/HermiteSimpsonNlp.hpp"
#include "core/direct/MeshRefinement.hpp"
#include "tests/support/LoadProblem.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

using namespace payload;

namespace {

constexpr const char* kPaper = "models/twolink/twolink.json";

// An irregular mesh on [0, tf] with N intervals.
Eigen::VectorXd irregularNodes(double tf, int N) {
  Eigen::VectorXd nodes(N + 1);
  for (int k = 0; k <= N; ++k) {
    const double s = static_cast<double>(k) / N;
    nodes(k) = tf * (s + 0.08 * std::sin(3.0 * M_PI * s) / (3.0 * M_PI));  // increasing
  }
  nodes(N) = tf;
  return nodes;
}

Eigen::VectorXd trialPoint(const direct::HermiteSimpsonNlp& nlp, const OptimalControlProblem& p) {
  const int n = p.dof(), P = nlp.points();
  const direct::WarmStart g = direct::inverseDynamicsGuess(p, 2.0, P);
  Eigen::VectorXd x(nlp.variables());
  for (int j = 0; j < P; ++j)
    for (int i = 0; i < n; ++i) {
      x(j * 3 * n + i) = g.q(i, j) + 0.1 * std::sin(1.0 + j + i);
      x(j * 3 * n + n + i) = g.qd(i, j) + 0.2 * std::cos(2.0 * j - i);
      x(j * 3 * n + 2 * n + i) = g.U(i, j) + 5.0 * std::sin(0.5 * j + i);
    }
  x(nlp.variables() - 1) = 2.5;  // kg
  return x;
}

TEST(MeshRefinement, NonUniformTranscriptionMatchesCentralDifferences) {
  const OptimalControlProblem p = payload::testing::loadProblem(kPaper);
  const int N = 4, n = p.dof();
  const Eigen::VectorXd nodes = irregularNodes(p.tf, N);
  direct::HermiteSimpsonNlp nlp(p, nodes, Eigen::MatrixXd::Zero(3 * n, 2 * N + 1), 0.0, nullptr, nullptr);
  nlp.setTorqueRegularisation(0.3);  // kg/s
  const Eigen::VectorXd x = trialPoint(nlp, p);
  const int m = nlp.constraints(), nv = nlp.variables();
  nlp.evaluate(x.data());
  Eigen::MatrixXd J = Eigen::MatrixXd::Zero(m, nv);
  nlp.jacobianEntries([&](int r, int c, double v) { J(r, c) += v; });
  Eigen::VectorXd gp(m), gm(m), grad(nv);
  nlp.eval_grad_f(nv, x.data(), true, grad.data());
  double worstJ = 0.0, worstGrad = 0.0;
  for (int c = 0; c < nv; ++c) {
    const double step = 1e-6 * std::max(1.0, std::abs(x(c)));
    Eigen::VectorXd xp = x, xm = x;
    xp(c) += step;
    xm(c) -= step;
    nlp.evaluate(xp.data());
    nlp.constraintValues(gp.data());
    nlp.evaluate(xm.data());
    nlp.constraintValues(gm.data());
    const Eigen::VectorXd fd = (gp - gm) / (2.0 * step);
    for (int r = 0; r < m; ++r)
      worstJ = std::max(worstJ, std::abs(fd(r) - J(r, c)) / (1.0 + std::abs(fd(r))));
    const double fdf = (nlp.objectiveValue(xp.data()) - nlp.objectiveValue(xm.data())) / (2.0 * step);
    worstGrad = std::max(worstGrad, std::abs(fdf - grad(c)));
  }
  EXPECT_LT(worstJ, 1e-6);
  EXPECT_LT(worstGrad, 1e-7);
  // The Hessian's objective part: objFactor·∇²f = (H(objFactor 1) − H(objFactor 0)), against
  // differences of the gradient.
  const Eigen::VectorXd lambda = Eigen::VectorXd::Zero(m);
  Eigen::MatrixXd H1 = Eigen::MatrixXd::Zero(nv, nv), H0 = H1;
  nlp.hessianEntries(
      x.data(), lambda.data(), [&](int r, int c, double v) { H1(r, c) += v; }, 1.0);
  nlp.hessianEntries(
      x.data(), lambda.data(), [&](int r, int c, double v) { H0(r, c) += v; }, 0.0);
  double worstH = 0.0;
  Eigen::VectorXd gradP(nv), gradM(nv);
  for (int c = 0; c < nv; ++c) {
    Eigen::VectorXd xp = x, xm = x;
    xp(c) += 1e-4;
    xm(c) -= 1e-4;
    nlp.eval_grad_f(nv, xp.data(), true, gradP.data());
    nlp.eval_grad_f(nv, xm.data(), true, gradM.data());
    const Eigen::VectorXd fd = (gradP - gradM) / 2e-4;
    for (int r = c; r < nv; ++r) worstH = std::max(worstH, std::abs(fd(r) - (H1(r, c) - H0(r, c))));
  }
  EXPECT_LT(worstH, 1e-8);
}

TEST(MeshRefinement, SplitsOnlyTheMarkedIntervals) {
  const Eigen::VectorXd nodes = (Eigen::VectorXd(4) << 0.0, 0.2, 0.7, 1.0).finished();  // s
  const Eigen::VectorXd finer = direct::splitIntervals(nodes, {true, false, true});
  ASSERT_EQ(finer.size(), 6);
  const Eigen::VectorXd expected = (Eigen::VectorXd(6) << 0.0, 0.1, 0.2, 0.7, 0.85, 1.0).finished();
  EXPECT_LT((finer - expected).cwiseAbs().maxCoeff(), 1e-15);
}

TEST(MeshRefinement, MultipliersCarryOverUnchangedWithoutASplit) {
  const int n = 2, N = 3;
  const Eigen::VectorXd nodes = irregularNodes(1.0, N);
  direct::NlpMultipliers m;
  const int vars = (2 * N + 1) * 3 * n + 1, cons = N * 4 * n + (2 * N + 1) * n;
  m.zL = Eigen::VectorXd::LinSpaced(vars, 0.1, 2.0);
  m.zU = Eigen::VectorXd::LinSpaced(vars, 3.0, 1.0);
  m.lambda = Eigen::VectorXd::LinSpaced(cons, -1.0, 1.0);
  const direct::NlpMultipliers same = direct::transferMultipliers(m, nodes, nodes, n);
  EXPECT_LT((same.zL - m.zL).cwiseAbs().maxCoeff(), 1e-12);
  EXPECT_LT((same.zU - m.zU).cwiseAbs().maxCoeff(), 1e-12);
  EXPECT_LT((same.lambda - m.lambda).cwiseAbs().maxCoeff(), 1e-12);
  // Every interval halved: Simpson rows (costates) copied, Hermite rows halved, the bound
  // multipliers of a node that stays a node scaled by its new Simpson weight (here the
  // first point: h_0/6 → h_0/12).
  const Eigen::VectorXd finer = direct::splitIntervals(nodes, std::vector<bool>(N, true));
  const direct::NlpMultipliers half = direct::transferMultipliers(m, nodes, finer, n);
  for (int r = 0; r < 2 * n; ++r) {
    EXPECT_NEAR(half.lambda(r), 0.5 * m.lambda(r), 1e-12);                    // interval 0, Hermite
    EXPECT_NEAR(half.lambda(4 * n + 2 * n + r), m.lambda(2 * n + r), 1e-12);  // interval 1, Simpson
  }
  EXPECT_NEAR(half.zL(0), 0.5 * m.zL(0), 1e-12);
}

// The twolink arm's limit on 20 uniform intervals, with its error estimate, and the limit
// on a fine uniform mesh (320 intervals) as the reference.
struct Reference {
  OptimalControlProblem problem;
  direct::LimitResult coarse, fine;
};

const Reference& reference() {
  static const Reference r = [] {
    Reference out;
    out.problem = payload::testing::loadProblem(kPaper);
    direct::LimitOptions o;
    o.intervals = 20;
    o.maxRefinements = 0;
    out.coarse = direct::findPayloadLimit(out.problem, o);
    o.intervals = 320;
    out.fine = direct::findPayloadLimit(out.problem, o);
    return out;
  }();
  return r;
}

TEST(MeshRefinement, ErrorEstimateBoundsTheCoarseMeshError) {
  const Reference& r = reference();
  ASSERT_GT(r.coarse.intervals, 0) << r.coarse.message;
  ASSERT_GT(r.fine.intervals, 0) << r.fine.message;
  const double error = std::abs(r.fine.mpLimit - r.coarse.mpLimit);  // kg
  std::printf("20 intervals: mp %.6f kg, estimate %.4g kg; 320 intervals: %.6f kg (error %.4g kg)\n",
              r.coarse.mpLimit, r.coarse.errorEstimate, r.fine.mpLimit, error);
  EXPECT_GE(r.coarse.errorEstimate, error);
  EXPECT_LT(r.coarse.errorEstimate, 10.0 * error);  // an estimate, not a blanket bound
  EXPECT_LT(r.fine.errorEstimate, r.coarse.errorEstimate / 20.0);
}

TEST(MeshRefinement, LocalRefinementReachesTheFineMeshLimitWithFewerIntervals) {
  const Reference& r = reference();
  direct::LimitOptions o;
  o.intervals = 20;
  o.refineTol = 0.005;  // kg: payload-cli's e/2 for e = 0.01
  const direct::LimitResult refined = direct::findPayloadLimit(r.problem, o);
  ASSERT_TRUE(refined.ok) << refined.message;
  const double tol = std::max(o.refineTol, o.refineRelTol * refined.mpLimit);
  EXPECT_LT(std::abs(refined.mpLimit - r.fine.mpLimit), tol);
  EXPECT_LT(refined.errorEstimate, tol);
  EXPECT_LT(refined.intervals, 80);  // uniform doubling needs 20 → 40 → 80
  ASSERT_GE(refined.meshes.size(), 2u);
  const direct::MeshSolve& last = refined.meshes.back();
  EXPECT_LT(last.smallestInterval, 0.9 * last.largestInterval);  // not uniform
}

TEST(MeshRefinement, MultiplierWarmStartCutsIterations) {
  const Reference& r = reference();
  direct::LimitOptions o;
  o.intervals = 20;
  o.refineTol = 0.005;
  const direct::LimitResult dual = direct::findPayloadLimit(r.problem, o);
  o.warmMultipliers = false;
  const direct::LimitResult primal = direct::findPayloadLimit(r.problem, o);
  ASSERT_TRUE(dual.ok && primal.ok);
  ASSERT_EQ(dual.meshes.size(), primal.meshes.size());  // the same meshes (same solutions to tol)
  int withDual = 0, withPrimal = 0;
  for (size_t i = 1; i < dual.meshes.size(); ++i) {
    withDual += dual.meshes[i].iterations;
    withPrimal += primal.meshes[i].iterations;
  }
  std::printf("iterations on the refined meshes: %d with multipliers, %d without\n", withDual, withPrimal);
  EXPECT_LT(withDual, withPrimal);
  EXPECT_NEAR(dual.mpLimit, primal.mpLimit, 1e-3);
}

}  // namespace
