// Cost of one dynamics evaluation as the optimal-control solver calls it, per arm:
// q̈ alone, q̈ with its first derivatives, and the costate terms (first and second order).
#include "core/dynamics/ForwardDynamics.hpp"
#include "tests/core/dynamics/DynamicsTestModels.hpp"

#include <benchmark/benchmark.h>

#include <array>

#include <random>

using namespace payload;

namespace {

struct State {
  Eigen::VectorXd q, qd, U, lambda2;
};

State randomState(int n) {
  std::mt19937 rng(1);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  State s{Eigen::VectorXd(n), Eigen::VectorXd(n), Eigen::VectorXd(n), Eigen::VectorXd(n)};
  for (int i = 0; i < n; ++i) {
    s.q(i) = 2.0 * u(rng);
    s.qd(i) = u(rng);
    s.U(i) = 5.0 * u(rng);
    s.lambda2(i) = u(rng);
  }
  return s;
}

const RobotModel& arm(const std::string& name) {
  static const RobotModel twolink = testmodels::loadRepoModel("twolink");
  static const RobotModel threelink = testmodels::loadRepoModel("threelink");
  static const RobotModel puma = testmodels::loadRepoModel("puma560");
  if (name == "twolink") return twolink;
  if (name == "threelink") return threelink;
  return puma;
}

// Two states a hair apart, alternated, so that no call finds the workspace's factorisation
// of D(q) from the previous one (it is reused only at a bit-identical state).
std::array<State, 2> alternatingStates(int n) {
  std::array<State, 2> s{randomState(n), randomState(n)};
  s[1].q(0) += 1e-9;
  return s;
}

void BM_ForwardDynamics(benchmark::State& st, const std::string& name) {
  const RobotModel& model = arm(name);
  DynamicsWorkspace ws(model);
  const std::array<State, 2> states = alternatingStates(model.dof());
  int k = 0;
  Eigen::VectorXd qdd(model.dof());
  for (auto _ : st) {
    const State& s = states[static_cast<std::size_t>(k++ & 1)];
    forwardDynamics(ws, s.q, s.qd, s.U, 2.0, qdd);
    benchmark::DoNotOptimize(qdd.data());
  }
}

void BM_ForwardDynamicsDerivatives(benchmark::State& st, const std::string& name) {
  const RobotModel& model = arm(name);
  DynamicsWorkspace ws(model);
  const std::array<State, 2> states = alternatingStates(model.dof());
  int k = 0;
  ForwardDynamicsDerivatives out;
  out.resize(model.dof());
  for (auto _ : st) {
    const State& s = states[static_cast<std::size_t>(k++ & 1)];
    forwardDynamicsDerivatives(ws, s.q, s.qd, s.U, 2.0, out);
    benchmark::DoNotOptimize(out.dqdd_dq.data());
  }
}

void BM_CostateTerms(benchmark::State& st, const std::string& name, bool secondOrder) {
  const RobotModel& model = arm(name);
  DynamicsWorkspace ws(model);
  const std::array<State, 2> states = alternatingStates(model.dof());
  int k = 0;
  CostateTerms out(model.dof());
  for (auto _ : st) {
    const State& s = states[static_cast<std::size_t>(k++ & 1)];
    costateTerms(ws, s.q, s.qd, s.U, s.lambda2, 2.0, out, secondOrder);
    benchmark::DoNotOptimize(out.g.data());
  }
}

// q̈ and the costate gradient only (one reverse sweep): what a right-hand side without a
// Jacobian costs.
void BM_CostateGradient(benchmark::State& st, const std::string& name) {
  const RobotModel& model = arm(name);
  DynamicsWorkspace ws(model);
  const std::array<State, 2> states = alternatingStates(model.dof());
  int k = 0;
  Eigen::VectorXd qdd(model.dof()), g(2 * model.dof());
  for (auto _ : st) {
    const State& s = states[static_cast<std::size_t>(k++ & 1)];
    costateGradient(ws, s.q, s.qd, s.U, s.lambda2, 2.0, qdd, g);
    benchmark::DoNotOptimize(g.data());
  }
}

}  // namespace

BENCHMARK_CAPTURE(BM_ForwardDynamics, twolink, std::string("twolink"));
BENCHMARK_CAPTURE(BM_ForwardDynamics, threelink, std::string("threelink"));
BENCHMARK_CAPTURE(BM_ForwardDynamics, puma560, std::string("puma560"));
BENCHMARK_CAPTURE(BM_ForwardDynamicsDerivatives, twolink, std::string("twolink"));
BENCHMARK_CAPTURE(BM_ForwardDynamicsDerivatives, threelink, std::string("threelink"));
BENCHMARK_CAPTURE(BM_ForwardDynamicsDerivatives, puma560, std::string("puma560"));
BENCHMARK_CAPTURE(BM_CostateTerms, twolink_first, std::string("twolink"), false);
BENCHMARK_CAPTURE(BM_CostateTerms, threelink_first, std::string("threelink"), false);
BENCHMARK_CAPTURE(BM_CostateTerms, puma560_first, std::string("puma560"), false);
BENCHMARK_CAPTURE(BM_CostateGradient, twolink, std::string("twolink"));
BENCHMARK_CAPTURE(BM_CostateGradient, threelink, std::string("threelink"));
BENCHMARK_CAPTURE(BM_CostateGradient, puma560, std::string("puma560"));
BENCHMARK_CAPTURE(BM_CostateTerms, twolink_second, std::string("twolink"), true);
BENCHMARK_CAPTURE(BM_CostateTerms, threelink_second, std::string("threelink"), true);
BENCHMARK_CAPTURE(BM_CostateTerms, puma560_second, std::string("puma560"), true);

BENCHMARK_MAIN();
