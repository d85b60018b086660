// The direct limit's exported trajectory (`payload-cli limit --trajectory-csv`) replays: its
// torques, read back from the CSV text and interpolated linearly between its rows, drive an
// independent model of the arm (orocos-kdl's ChainDynParam: q̈ = M⁻¹(U − C q̇ − G)) integrated
// by classical RK4, and the motion follows the CSV's q, q̇; and the replay the `limit` JSON
// reports (core/direct/LimitReplay: CVODE on the exact quadratic torques and core's dynamics)
// agrees with this one.

#include "core/direct/DirectLimit.hpp"
#include "core/direct/LimitReplay.hpp"
#include "core/direct/LimitTrajectory.hpp"
#include "core/dynamics/ForwardDynamics.hpp"
#include "core/io/TrajectoryCsv.hpp"
#include "tests/support/KdlChain.hpp"
#include "tests/support/LoadProblem.hpp"

#include <gtest/gtest.h>
#include <kdl/chaindynparam.hpp>
#include <kdl/jntarray.hpp>
#include <kdl/jntspaceinertiamatrix.hpp>

#include <Eigen/Dense>

#include <cmath>
#include <cstdio>
#include <sstream>
#include <string>
#include <vector>

using namespace payload;

namespace {

struct CsvColumns {
  std::vector<double> t;
  std::vector<Eigen::VectorXd> q, qd, u;
};

// t, q1…qn, qd1…qn, u1…un: the first 1 + 3n columns of the trajectory CSV (TrajectoryCsv).
CsvColumns readCsv(const std::string& text, int n) {
  CsvColumns out;
  std::istringstream in(text);
  std::string line;
  std::getline(in, line);  // header
  while (std::getline(in, line)) {
    std::istringstream row(line);
    std::string cell;
    std::vector<double> v;
    while (std::getline(row, cell, ',')) v.push_back(std::stod(cell));
    out.t.push_back(v[0]);
    out.q.push_back(Eigen::Map<Eigen::VectorXd>(v.data() + 1, n));
    out.qd.push_back(Eigen::Map<Eigen::VectorXd>(v.data() + 1 + n, n));
    out.u.push_back(Eigen::Map<Eigen::VectorXd>(v.data() + 1 + 2 * n, n));
  }
  return out;
}

TEST(LimitReplayKdl, ExportedTrajectoryReplaysThroughKdlAndAgreesWithTheReportedReplay) {
  const OptimalControlProblem p = payload::testing::loadProblem("models/twolink/twolink.json");
  const int n = p.dof();
  for (const Joint& j : p.model->joints) ASSERT_EQ(j.armature, 0.0) << "KDL has no rotor inertia";
  ASSERT_EQ(p.gravityScale, 1.0);
  direct::LimitOptions o;
  o.intervals = 20;
  o.refineTol = 0.005;  // kg: payload-cli's e/2
  const direct::LimitResult limit = direct::findPayloadLimit(p, o);
  ASSERT_TRUE(limit.ok) << limit.message;
  const std::string text = trajectoryCsv(
      direct::sampleLimitTrajectory(p, limit, direct::limitSampleTimes(limit, 4001)), p.model.get());
  const CsvColumns csv = readCsv(text, n);
  ASSERT_GT(csv.t.size(), 4u * limit.intervals);

  // KDL at mp_limit; RK4 with 2 steps between rows, torque linear between rows.
  const KDL::Chain chain = payload::testing::toKdlChain(*p.model, limit.mpLimit);
  KDL::ChainDynParam dyn(chain, payload::testing::toKdl(p.model->gravity));
  KDL::JntArray qk(n), qdk(n), c(n), g(n);
  KDL::JntSpaceInertiaMatrix M(n);
  auto f = [&](const Eigen::VectorXd& x, const Eigen::VectorXd& u) {
    qk.data = x.head(n);
    qdk.data = x.tail(n);
    dyn.JntToMass(qk, M);
    dyn.JntToCoriolis(qk, qdk, c);
    dyn.JntToGravity(qk, g);
    Eigen::VectorXd dx(2 * n);
    dx << x.tail(n), M.data.ldlt().solve(u - c.data - g.data);
    return dx;
  };
  Eigen::VectorXd x(2 * n);
  // The peer's dynamics are the same arm's: q̈ at the first rows against core's.
  DynamicsWorkspace ws(*p.model);
  Eigen::VectorXd qdd(n);
  for (size_t r = 0; r < 5; ++r) {
    x << csv.q[r * 7], csv.qd[r * 7];
    forwardDynamics(ws, csv.q[r * 7], csv.qd[r * 7], csv.u[r * 7], limit.mpLimit, qdd);
    EXPECT_LT((f(x, csv.u[r * 7]).tail(n) - qdd).cwiseAbs().maxCoeff(), 1e-8 * (1.0 + qdd.norm()));
  }
  x << p.q0, p.qd0;
  double devQ = 0.0, devQd = 0.0;  // rad, rad/s
  for (size_t r = 0; r + 1 < csv.t.size(); ++r) {
    const int sub = 2;
    const double dt = (csv.t[r + 1] - csv.t[r]) / sub;
    for (int s = 0; s < sub; ++s) {
      auto u = [&](double w) { return ((1.0 - w) * csv.u[r] + w * csv.u[r + 1]).eval(); };
      const double w0 = static_cast<double>(s) / sub, w1 = (s + 1.0) / sub, wm = 0.5 * (w0 + w1);
      const Eigen::VectorXd k1 = f(x, u(w0)), k2 = f(x + 0.5 * dt * k1, u(wm)),
                            k3 = f(x + 0.5 * dt * k2, u(wm)), k4 = f(x + dt * k3, u(w1));
      x += dt / 6.0 * (k1 + 2.0 * k2 + 2.0 * k3 + k4);
    }
    devQ = std::max(devQ, (x.head(n) - csv.q[r + 1]).cwiseAbs().maxCoeff());
    devQd = std::max(devQd, (x.tail(n) - csv.qd[r + 1]).cwiseAbs().maxCoeff());
  }
  const direct::LimitReplayResult reported = direct::replayLimit(p, limit);
  ASSERT_TRUE(reported.ok) << reported.message;
  std::printf(
      "KDL + RK4 on the CSV: %.3g rad, %.3g rad/s; reported replay: %.3g rad, %.3g rad/s (%d intervals)\n",
      devQ, devQd, reported.maxDeviationQ, reported.maxDeviationQd, limit.intervals);
  // The stated bound (docs/solvers.md): 1e-3 rad and 1e-2 rad/s on this arm.
  EXPECT_LT(devQ, 1e-3);
  EXPECT_LT(devQd, 1e-2);
  // The two replays measure the same departure: `--samples 4001` makes the rows dense enough
  // (2.5e-4 s apart, besides the 16 per mesh interval) that the linear torque between them
  // adds little to the quadratic's (with the default 201 the KDL replay's deviation is
  // 3.7e-4 rad, 4.3e-3 rad/s on this arm).
  EXPECT_NEAR(devQ, reported.maxDeviationQ, 0.3 * reported.maxDeviationQ + 2e-5);
  EXPECT_NEAR(devQd, reported.maxDeviationQd, 0.3 * reported.maxDeviationQd + 2e-4);
  // And the product's verdict agrees with the independent replay: within 0.01 rad and rad/s.
  EXPECT_TRUE(reported.followsOpenLoop());
}

TEST(LimitReplayKdl, CsvTorqueIsTheHermiteSimpsonQuadraticUnclipped) {
  const OptimalControlProblem p = payload::testing::loadProblem("models/twolink/twolink.json");
  direct::LimitOptions o;
  o.intervals = 20;
  o.maxRefinements = 0;
  const direct::LimitResult limit = direct::findPayloadLimit(p, o);
  ASSERT_GT(limit.intervals, 0) << limit.message;
  // At the quarter points σ = ¼, ¾ the quadratic through U_a, U_m, U_b is
  // (3U_a + 6U_m − U_b)/8 and (−U_a + 6U_m + 3U_b)/8 (Lagrange basis), whatever the bounds.
  Eigen::VectorXd times(2 * limit.intervals);
  for (int k = 0; k < limit.intervals; ++k) {
    const double a = limit.t(2 * k), h = limit.t(2 * k + 2) - a;
    times(2 * k) = a + 0.25 * h;
    times(2 * k + 1) = a + 0.75 * h;
  }
  const Trajectory tr = direct::sampleLimitTrajectory(p, limit, times);
  double worst = 0.0;
  for (int k = 0; k < limit.intervals; ++k) {
    const Eigen::VectorXd Ua = limit.U.col(2 * k), Um = limit.U.col(2 * k + 1), Ub = limit.U.col(2 * k + 2);
    worst = std::max(worst, (tr.U.col(2 * k) - (3.0 * Ua + 6.0 * Um - Ub) / 8.0).cwiseAbs().maxCoeff());
    worst = std::max(worst, (tr.U.col(2 * k + 1) - (-Ua + 6.0 * Um + 3.0 * Ub) / 8.0).cwiseAbs().maxCoeff());
  }
  EXPECT_LT(worst, 1e-9);  // N·m
}

}  // namespace
