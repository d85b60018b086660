// The direct limit's trajectory on a uniform grid (core/direct/LimitTrajectory): end
// conditions, torque bounds, the arm's dynamics at mp_limit between the collocation points,
// and the costate estimate from IPOPT's multipliers against two conditions of the
// continuous problem (the mp stationarity ∫ λ2ᵀ ∂q̈/∂mp dt = 1 and a constant Hamiltonian).

#include "core/direct/DirectLimit.hpp"
#include "core/direct/LimitTrajectory.hpp"
#include "core/dynamics/ForwardDynamics.hpp"
#include "core/io/TrajectoryCsv.hpp"
#include "tests/support/LoadProblem.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <sstream>
#include <vector>

using namespace payload;

namespace {

constexpr const char* kPaper = "models/twolink/twolink.json";

struct Solved {
  OptimalControlProblem problem;
  direct::LimitResult limit;
};

const Solved& paperLimit() {
  static const Solved s = [] {
    Solved out;
    out.problem = payload::testing::loadProblem(kPaper);
    direct::LimitOptions o;
    o.intervals = 40;
    o.maxRefinements = 1;  // 40 and 80 intervals
    out.limit = direct::findPayloadLimit(out.problem, o);
    return out;
  }();
  return s;
}

TEST(LimitTrajectory, MatchesTheCollocationPointsAndTheTask) {
  const Solved& s = paperLimit();
  ASSERT_GT(s.limit.intervals, 0) << s.limit.message;
  const int N = s.limit.intervals;
  // At the collocation points the interpolants pass through them (the torque unclipped).
  const Trajectory tr = direct::sampleLimitTrajectory(s.problem, s.limit, s.limit.t);
  ASSERT_EQ(tr.t.size(), 2 * N + 1);
  EXPECT_LT((tr.q - s.limit.q).cwiseAbs().maxCoeff(), 1e-9);
  EXPECT_LT((tr.qd - s.limit.qd).cwiseAbs().maxCoeff(), 1e-9);
  EXPECT_LT((tr.U - s.limit.U).cwiseAbs().maxCoeff(), 1e-9);  // N·m
  const int last = static_cast<int>(tr.t.size()) - 1;
  EXPECT_LT((tr.q.col(0) - s.problem.q0).norm(), 1e-9);
  EXPECT_LT((tr.q.col(last) - s.problem.qf).norm(), 1e-9);
  EXPECT_LT(tr.qd.col(0).norm(), 1e-9);
  EXPECT_LT(tr.qd.col(last).norm(), 1e-9);
}

TEST(LimitTrajectory, ObeysTheBoundsAndTheDynamicsAtMpLimitBetweenPoints) {
  const Solved& s = paperLimit();
  ASSERT_GT(s.limit.intervals, 0);
  const int samples = 1001;  // not aligned with the mesh
  const Trajectory tr = direct::sampleLimitTrajectory(s.problem, s.limit, samples);
  const Eigen::VectorXd K1 = s.problem.K1(), K2 = s.problem.K2();
  const int n = s.problem.dof();
  for (int k = 0; k < samples; ++k)
    for (int i = 0; i < n; ++i) EXPECT_NEAR(tr.Uplus(i, k), K1(i) - K2(i) * tr.qd(i, k), 1e-9);  // Eq. 24
  // The transcription holds the motor bounds at its collocation points (the quadratic
  // between them is not clipped: it may pass a bound where a motor switches).
  const Trajectory atPoints = direct::sampleLimitTrajectory(s.problem, s.limit, s.limit.t);
  for (int k = 0; k < atPoints.t.size(); ++k)
    for (int i = 0; i < n; ++i) {
      EXPECT_LE(atPoints.U(i, k), atPoints.Uplus(i, k) + 1e-3 * K1(i)) << "t = " << atPoints.t(k);
      EXPECT_GE(atPoints.U(i, k), atPoints.Uminus(i, k) - 1e-3 * K1(i)) << "t = " << atPoints.t(k);
    }
  // Inverse dynamics at mp_limit with q̈ from central differences of the sampled q̇ must
  // give back the sampled torques (a wrong mp shifts them by ≈ the payload's weight).
  DynamicsWorkspace ws(*s.problem.model);
  Eigen::VectorXd tau(n), tauLight(n);
  const double dt = tr.t(1) - tr.t(0);
  std::vector<double> residual, residualLight;  // of the stall torque
  for (int k = 1; k + 1 < samples; ++k) {
    const Eigen::VectorXd qdd = (tr.qd.col(k + 1) - tr.qd.col(k - 1)) / (2.0 * dt);
    inverseDynamics(ws, tr.q.col(k), tr.qd.col(k), qdd, s.limit.mpLimit, tau);
    inverseDynamics(ws, tr.q.col(k), tr.qd.col(k), qdd, s.limit.mpLimit - 0.5, tauLight);
    residual.push_back(((tau - tr.U.col(k)).cwiseQuotient(K1)).cwiseAbs().maxCoeff());
    residualLight.push_back(((tauLight - tr.U.col(k)).cwiseQuotient(K1)).cwiseAbs().maxCoeff());
  }
  // The piecewise polynomials are exact at the points; in the few intervals where a motor
  // switches bound they are not (the torque jumps inside one interval): a median, not a max.
  auto median = [](std::vector<double> v) {
    std::nth_element(v.begin(), v.begin() + static_cast<long>(v.size() / 2), v.end());
    return v[v.size() / 2];
  };
  const double m = median(residual), mLight = median(residualLight);
  std::printf("dynamics residual, median of the stall torque: %.2e at mp_limit, %.2e at mp_limit - 0.5 kg\n",
              m, mLight);
  EXPECT_LT(m, 1e-3);
  EXPECT_GT(mLight, 0.01);
}

TEST(LimitTrajectory, CostatesSatisfyThePayloadConditionAndKeepHConstant) {
  const Solved& s = paperLimit();
  ASSERT_GT(s.limit.intervals, 0);
  const int n = s.problem.dof();
  ASSERT_EQ(s.limit.lambda.rows(), 2 * n);
  ASSERT_EQ(s.limit.lambda.cols(), s.limit.intervals);
  const int samples = 2001;
  const Trajectory tr = direct::sampleLimitTrajectory(s.problem, s.limit, samples);
  // mp is free in the direct problem (cost −mp): 0 = ∂/∂mp [−mp + ∫ λᵀ (f − ẋ) dt] gives
  // ∫ λ2ᵀ ∂q̈/∂mp dt = 1. ∂q̈/∂mp here by a central difference of forward dynamics in mp.
  DynamicsWorkspace ws(*s.problem.model);
  Eigen::VectorXd ap(n), am(n);
  const double dm = 1e-4;  // kg
  double integral = 0.0;
  const double dt = tr.t(1) - tr.t(0);
  for (int k = 0; k < samples; ++k) {
    const double mp = s.limit.mpLimit;
    forwardDynamics(ws, tr.q.col(k), tr.qd.col(k), tr.U.col(k), mp + dm, ap);
    forwardDynamics(ws, tr.q.col(k), tr.qd.col(k), tr.U.col(k), mp - dm, am);
    const double v = tr.lambda.col(k).tail(n).dot((ap - am) / (2.0 * dm));
    integral += (k == 0 || k == samples - 1 ? 0.5 : 1.0) * v * dt;
  }
  std::printf("integral of lambda2' dqdd/dmp: %.5f\n", integral);
  EXPECT_NEAR(integral, 1.0, 0.03);
  // Autonomous problem, fixed tf: H = λᵀ f is constant along the optimum.
  const double hMax = tr.H.maxCoeff(), hMin = tr.H.minCoeff();
  const double scale = tr.H.cwiseAbs().maxCoeff();
  ASSERT_GT(scale, 0.0);
  std::printf("H from %.6g to %.6g\n", hMin, hMax);
  EXPECT_LT((hMax - hMin) / scale, 0.05) << "H from " << hMin << " to " << hMax;
}

TEST(LimitTrajectory, CsvHasTheSolveHeaderAndOneRowPerSample) {
  const Solved& s = paperLimit();
  ASSERT_GT(s.limit.intervals, 0);
  const std::string csv =
      trajectoryCsv(direct::sampleLimitTrajectory(s.problem, s.limit, 11), s.problem.model.get());
  std::istringstream in(csv);
  std::string header, line;
  std::getline(in, header);
  EXPECT_EQ(header,
            "t [s],q1 [rad],q2 [rad],qd1 [rad/s],qd2 [rad/s],u1 [N*m],u2 [N*m],Uplus1 [N*m],Uplus2 [N*m],"
            "Uminus1 [N*m],Uminus2 [N*m],lambda1,lambda2,lambda3,lambda4,x [m],y [m],z [m]");
  int rows = 0;
  while (std::getline(in, line)) {
    ++rows;
    EXPECT_EQ(std::count(line.begin(), line.end(), ','), 17) << line;
    EXPECT_EQ(line.find("nan"), std::string::npos) << line;
  }
  EXPECT_EQ(rows, 11);
}

}  // namespace
