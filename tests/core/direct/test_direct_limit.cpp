// The direct maximum payload (core/direct): the transcription's derivatives against finite
// differences, the limit against the indirect method's payloads (paper's case, Table 3
// weights), mesh convergence, starts, cancel; the parameter sweep serial against parallel.

#include "core/direct/DirectLimit.hpp"
#include "core/direct/HermiteSimpsonNlp.hpp"
#include "core/direct/ParameterSweep.hpp"
#include "core/io/ProjectOptions.hpp"
#include "core/ocp/JointLimits.hpp"
#include "core/ocp/OcpResult.hpp"
#include "tests/support/LoadProblem.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <memory>
#include <set>
#include <string>

using namespace payload;

namespace {

constexpr const char* kPaper = "models/twolink/twolink.json";

// A point of the transcription near, not on, a solution: the inverse-dynamics guess, bent.
Eigen::VectorXd trialPoint(direct::HermiteSimpsonNlp& nlp, const OptimalControlProblem& p, int intervals) {
  const direct::WarmStart g = direct::inverseDynamicsGuess(p, 2.0, 2 * intervals + 1);
  Eigen::VectorXd x(nlp.variables());
  const int n = p.dof();
  for (int j = 0; j < 2 * intervals + 1; ++j) {
    for (int i = 0; i < n; ++i) {
      x(j * 3 * n + i) = g.q(i, j) + 0.1 * std::sin(1.0 + j + i);
      x(j * 3 * n + n + i) = g.qd(i, j) + 0.2 * std::cos(2.0 * j - i);
      x(j * 3 * n + 2 * n + i) = g.U(i, j) + 5.0 * std::sin(0.5 * j + i);
    }
  }
  x(nlp.variables() - 1) = 2.5;  // kg
  return x;
}

TEST(DirectTranscription, JacobianMatchesCentralDifferences) {
  const OptimalControlProblem p = payload::testing::loadProblem(kPaper);
  const int N = 4;
  const direct::WarmStart g = direct::inverseDynamicsGuess(p, 0.0, 2 * N + 1);
  Eigen::MatrixXd guess(3 * p.dof(), 2 * N + 1);
  guess << g.q, g.qd, g.U;
  direct::HermiteSimpsonNlp nlp(p, N, guess, 0.0, nullptr, nullptr);
  Eigen::VectorXd x = trialPoint(nlp, p, N);
  const int m = nlp.constraints();
  nlp.evaluate(x.data());
  Eigen::MatrixXd J = Eigen::MatrixXd::Zero(m, nlp.variables());
  std::set<std::pair<int, int>> seen;
  nlp.jacobianEntries([&](int r, int c, double v) {
    EXPECT_TRUE(seen.insert({r, c}).second) << "duplicate entry " << r << "," << c;
    J(r, c) = v;
  });
  Eigen::VectorXd gp(m), gm(m);
  double worst = 0.0;
  for (int c = 0; c < nlp.variables(); ++c) {
    const double step = 1e-6 * std::max(1.0, std::abs(x(c)));
    Eigen::VectorXd xp = x, xm = x;
    xp(c) += step;
    xm(c) -= step;
    nlp.evaluate(xp.data());
    nlp.constraintValues(gp.data());
    nlp.evaluate(xm.data());
    nlp.constraintValues(gm.data());
    const Eigen::VectorXd fd = (gp - gm) / (2.0 * step);
    for (int r = 0; r < m; ++r) {
      worst = std::max(worst, std::abs(fd(r) - J(r, c)) / (1.0 + std::abs(fd(r))));
      if (std::abs(fd(r)) > 1e-9) {
        EXPECT_TRUE(seen.count({r, c})) << "missing entry " << r << "," << c;
      }
    }
  }
  EXPECT_LT(worst, 1e-6);
}

TEST(DirectTranscription, HessianMatchesDifferencesOfTheJacobian) {
  const OptimalControlProblem p = payload::testing::loadProblem(kPaper);
  const int N = 3;
  const direct::WarmStart g = direct::inverseDynamicsGuess(p, 0.0, 2 * N + 1);
  Eigen::MatrixXd guess(3 * p.dof(), 2 * N + 1);
  guess << g.q, g.qd, g.U;
  direct::HermiteSimpsonNlp nlp(p, N, guess, 0.0, nullptr, nullptr);
  const int nv = nlp.variables();
  const int m = nlp.constraints();
  Eigen::VectorXd x = trialPoint(nlp, p, N);
  Eigen::VectorXd lambda(m);
  for (int r = 0; r < m; ++r) lambda(r) = std::sin(0.7 * r + 0.3);
  // ∇x(λᵀ g) from the (tested) Jacobian.
  auto gradient = [&](const Eigen::VectorXd& at) {
    nlp.evaluate(at.data());
    Eigen::VectorXd out = Eigen::VectorXd::Zero(nv);
    nlp.jacobianEntries([&](int r, int c, double v) { out(c) += lambda(r) * v; });
    return out;
  };
  Eigen::MatrixXd H = Eigen::MatrixXd::Zero(nv, nv);
  nlp.hessianEntries(x.data(), lambda.data(), [&](int r, int c, double v) {
    EXPECT_GE(r, c);
    H(r, c) += v;
    if (r != c) H(c, r) += v;
  });
  double worst = 0.0;
  for (int c = 0; c < nv; ++c) {
    const double step = 1e-5 * std::max(1.0, std::abs(x(c)));
    Eigen::VectorXd xp = x, xm = x;
    xp(c) += step;
    xm(c) -= step;
    const Eigen::VectorXd fd = (gradient(xp) - gradient(xm)) / (2.0 * step);
    for (int r = 0; r < nv; ++r) worst = std::max(worst, std::abs(fd(r) - H(r, c)) / (1.0 + std::abs(fd(r))));
  }
  EXPECT_LT(worst, 1e-5);
}

direct::LimitOptions coarseOptions() {
  direct::LimitOptions o;
  o.intervals = 20;
  o.maxIntervals = 160;
  o.timeCap = 50.0;
  o.refineTol = 1e-3;  // kg, absolute only: the refinement tests below hold it
  o.refineRelTol = 0.0;
  return o;
}

// The limit the arm can carry is no smaller than what any penalty choice of the indirect
// method finds (Table 3's W2, both formulations), up to the search accuracy e = 0.01 kg.
TEST(DirectLimit, BoundsEveryIndirectMaximumPayload) {
  const OptimalControlProblem base = payload::testing::loadProblem(kPaper);
  const direct::LimitResult limit = direct::findPayloadLimit(base, coarseOptions());
  ASSERT_TRUE(limit.ok) << limit.message;
  std::vector<direct::SweepJob> jobs;
  for (const char* w2 : {"0", "0.005", "0.05", "0.25"}) {
    for (const char* f : {"paper", "exact"}) {
      const Project project =
          loadProjectFile(std::string(PAYLOAD_SOURCE_DIR) + "/" + kPaper,
                          {std::string("weights.W2=") + w2, std::string("solver.costates=\"") + f + "\""});
      direct::SweepJob job;
      job.label = std::string(w2) + " " + f;
      job.problem = payload::testing::loadProblem(
          kPaper, {std::string("weights.W2=") + w2, std::string("solver.costates=\"") + f + "\""});
      job.search = payloadSearchOptionsFrom(project.solver);
      jobs.push_back(job);
    }
  }
  const auto outcomes = direct::runSweep(jobs, 0);
  for (size_t i = 0; i < jobs.size(); ++i) {
    ASSERT_TRUE(outcomes[i].found) << jobs[i].label;
    EXPECT_GE(limit.mpLimit, outcomes[i].mpMax - 0.01) << jobs[i].label;
  }
  // And the indirect method with exact costates is near it (docs/reproduction.md: 6.00 kg).
  EXPECT_NEAR(limit.mpLimit, outcomes[1].mpMax, 0.02);
}

TEST(DirectLimit, ConvergesUnderMeshRefinementFromEitherStart) {
  const OptimalControlProblem p = payload::testing::loadProblem(kPaper);
  const direct::LimitResult cold = direct::findPayloadLimit(p, coarseOptions());
  ASSERT_TRUE(cold.ok) << cold.message;
  ASSERT_GE(cold.meshes.size(), 3u);
  const auto& last = cold.meshes.back();
  const auto& before = cold.meshes[cold.meshes.size() - 2];
  // Refined where the error estimate is (some intervals halved, not all), and converged.
  EXPECT_GT(last.intervals, before.intervals);
  EXPECT_LE(last.intervals, 2 * before.intervals);
  EXPECT_LT(std::abs(last.mp - before.mp), 1e-3);
  EXPECT_LT(cold.errorEstimate, 1e-3);
  EXPECT_LT(last.largestDefect, 1e-6);
  EXPECT_EQ(cold.meshPoints, 2 * cold.intervals + 1);
  // The trajectory at the limit: the end conditions (Eq. 25) and U− ≤ U ≤ U+ (Eq. 24).
  const Eigen::VectorXd K1 = p.K1(), K2 = p.K2();
  EXPECT_LT((cold.q.col(0) - p.q0).norm(), 1e-12);
  EXPECT_LT((cold.q.rightCols(1) - p.qf).norm(), 1e-12);
  for (int j = 0; j < cold.t.size(); ++j)
    for (int i = 0; i < p.dof(); ++i)
      EXPECT_LE(std::abs(cold.U(i, j) + K2(i) * cold.qd(i, j)), K1(i) * (1 + 1e-6));
  // From the indirect solution instead: the same limit.
  PayloadSearchOptions search;
  const PayloadSearchResult indirect = findMaxPayload(p, search);
  ASSERT_TRUE(indirect.final());
  const direct::WarmStart warm = direct::warmStartFrom(*indirect.final());
  const direct::LimitResult warmed = direct::findPayloadLimit(p, coarseOptions(), &warm);
  ASSERT_TRUE(warmed.ok) << warmed.message;
  EXPECT_NEAR(warmed.mpLimit, cold.mpLimit, 1e-3);
}

// The settled stop (LimitOptions::settleFraction): on the PUMA 560 from the indirect
// solution IPOPT's own test crawls at the end of the first mesh; the settled stop ends it
// sooner with the same mp_limit to a fraction of the tolerance and the defects held.
TEST(DirectLimit, SettledStopEndsTheCrawlWithTheSameLimit) {
  const OptimalControlProblem p = payload::testing::loadProblem("models/puma560/puma560.json");
  const PayloadSearchResult indirect = findMaxPayload(p, PayloadSearchOptions{});
  ASSERT_TRUE(indirect.final());
  const direct::WarmStart warm = direct::warmStartFrom(*indirect.final());
  direct::LimitOptions o;
  o.intervals = 20;
  o.maxRefinements = 0;
  o.timeCap = 120.0;
  o.settleFraction = 0.0;
  const direct::LimitResult own = direct::findPayloadLimit(p, o, &warm);
  o.settleFraction = 0.02;
  const direct::LimitResult settled = direct::findPayloadLimit(p, o, &warm);
  ASSERT_EQ(own.meshes.size(), 1u);
  ASSERT_EQ(settled.meshes.size(), 1u);
  EXPECT_NE(own.meshes[0].status, "settled");
  EXPECT_EQ(settled.meshes[0].status, "settled");
  EXPECT_LT(settled.iterations, own.iterations);
  const double tol = std::max(o.refineTol, o.refineRelTol * own.mpLimit);  // kg
  EXPECT_NEAR(settled.mpLimit, own.mpLimit, 0.1 * tol);
  EXPECT_LE(settled.meshes[0].largestDefect, 1e-8);
}

TEST(DirectLimit, LongerTaskCarriesMore) {
  // Independent of any number we computed: more time for the same move cannot lower the limit.
  const direct::LimitResult one =
      direct::findPayloadLimit(payload::testing::loadProblem(kPaper), coarseOptions());
  const direct::LimitResult longer =
      direct::findPayloadLimit(payload::testing::loadProblem(kPaper, {"task.tf=1.2"}), coarseOptions());
  ASSERT_TRUE(one.ok && longer.ok);
  EXPECT_GT(longer.mpLimit, one.mpLimit);
}

// constraints.jointVelocity and constraints.torque: with the URDF's speed and effort limits
// set below what the unconstrained limit's motion uses, the constrained motion stays inside
// them at every collocation point and carries less.
TEST(DirectLimit, EnforcesTheUrdfSpeedAndEffortLimits) {
  const OptimalControlProblem free = payload::testing::loadProblem(kPaper);
  direct::LimitOptions options;
  options.maxRefinements = 0;  // one 20-interval mesh: the bounds hold on any mesh
  const direct::LimitResult unconstrained = direct::findPayloadLimit(free, options);
  ASSERT_EQ(unconstrained.intervals, 20) << unconstrained.message;
  const double peakSpeed = unconstrained.qd.cwiseAbs().maxCoeff();  // rad/s
  const double peakTorque = unconstrained.U.cwiseAbs().maxCoeff();  // N·m

  for (const char* which : {"velocity", "torque"}) {
    OptimalControlProblem bounded = free;
    auto model = std::make_shared<RobotModel>(*free.model);
    for (auto& joint : model->joints) {
      if (std::string(which) == "velocity") joint.velocity = 0.8 * peakSpeed;
      else joint.effort = 0.8 * peakTorque;
    }
    bounded.model = model;
    bounded.constraints.jointVelocity = std::string(which) == "velocity";
    bounded.constraints.torque = std::string(which) == "torque";
    const direct::LimitResult r = direct::findPayloadLimit(bounded, options);
    ASSERT_EQ(r.intervals, 20) << which << ": " << r.message;
    const auto violations = limitViolations(*model, r.q, r.qd, r.U);
    for (const auto& v : violations) {
      if (bounded.constraints.jointVelocity) {
        EXPECT_LT(v.velocity, 1e-4) << which << " " << v.joint;  // deg/s
      }
      if (bounded.constraints.torque) {
        EXPECT_LT(v.torque, 1e-4) << which << " " << v.joint;  // N·m
      }
    }
    if (std::string(which) == "velocity") EXPECT_LE(r.qd.cwiseAbs().maxCoeff(), 0.8 * peakSpeed + 1e-6);
    else EXPECT_LE(r.U.cwiseAbs().maxCoeff(), 0.8 * peakTorque + 1e-6);
    EXPECT_LT(r.mpLimit, unconstrained.mpLimit - 1e-3) << which << ": the bound binds, so it costs payload";
  }
}

TEST(DirectLimit, CancelStopsAtOnce) {
  std::atomic<bool> cancel{true};
  direct::LimitOptions o = coarseOptions();
  o.cancel = &cancel;
  const direct::LimitResult r = direct::findPayloadLimit(payload::testing::loadProblem(kPaper), o);
  EXPECT_EQ(r.status, "cancelled");
  EXPECT_FALSE(r.ok);
  EXPECT_LE(r.iterations, 1);
}

TEST(ParameterSweep, ParallelEqualsSerialExactly) {
  std::vector<direct::SweepJob> jobs;
  for (const char* w2 : {"0", "0.005", "0.05"}) {
    const std::vector<std::string> overrides = {std::string("weights.W2=") + w2};
    const Project project = loadProjectFile(std::string(PAYLOAD_SOURCE_DIR) + "/" + kPaper, overrides);
    direct::SweepJob job;
    job.problem = payload::testing::loadProblem(kPaper, overrides);
    job.search = payloadSearchOptionsFrom(project.solver);
    jobs.push_back(job);
  }
  jobs[2].limit = true;
  jobs[2].limitOptions = coarseOptions();
  const auto serial = direct::runSweep(jobs, 1);
  const auto parallel = direct::runSweep(jobs, 2);
  ASSERT_EQ(serial.size(), parallel.size());
  for (size_t i = 0; i < jobs.size(); ++i) {
    EXPECT_TRUE(serial[i].found);
    EXPECT_EQ(serial[i].mpMax, parallel[i].mpMax) << i;  // bitwise
    EXPECT_EQ(serial[i].solves, parallel[i].solves) << i;
    EXPECT_EQ(serial[i].status, parallel[i].status) << i;
  }
  EXPECT_TRUE(parallel[2].hasLimit);
  EXPECT_EQ(serial[2].limit.mpLimit, parallel[2].limit.mpLimit);
  // Table 3's trend in the paper formulation: mp_max rises with W2 (5.53, 5.70, 5.95 kg).
  EXPECT_LT(serial[0].mpMax, serial[1].mpMax);
  EXPECT_LT(serial[1].mpMax, serial[2].mpMax);
}

TEST(ParameterSweep, ParallelForRunsEachIndexOnceAndRethrows) {
  std::vector<int> hits(37, 0);
  direct::parallelFor(37, 4, [&](int i) { hits[static_cast<size_t>(i)] += 1; });
  for (int h : hits) EXPECT_EQ(h, 1);
  EXPECT_THROW(direct::parallelFor(10, 2,
                                   [](int i) {
                                     if (i == 3) throw std::invalid_argument("point 3");
                                   }),
               std::invalid_argument);
}

}  // namespace
