// Solver benchmarks on the paper's case (docs/performance.md): a cold solve, a warm
// re-solve after a 10 % change of W2, and the whole maximum-payload search, each with the
// collocation solver on 1 and 2 threads (the argument; solver.threads). Wall time.
#include "tests/support/LoadProblem.hpp"

#include "core/ocp/MaxPayloadSearch.hpp"
#include "core/ocp/OcpSolver.hpp"

#include <benchmark/benchmark.h>

namespace {

using payload::testing::loadProblem;

payload::OcpSolveOptions withThreads(const benchmark::State& state) {
  payload::OcpSolveOptions options;
  options.threads = static_cast<int>(state.range(0));
  return options;
}

void BM_ColdSolvePaperCase(benchmark::State& state) {
  const auto problem = loadProblem("models/twolink/twolink.json");  // mp = 4 kg, W2 = 0
  const payload::OcpSolveOptions options = withThreads(state);
  for (auto _ : state) {
    const payload::OcpResult r = payload::solveOcp(problem, options);
    if (!r.converged()) state.SkipWithError(r.bvp.message.c_str());
    benchmark::DoNotOptimize(r.bvp.y.data());
  }
}
BENCHMARK(BM_ColdSolvePaperCase)->Arg(1)->Arg(2)->UseRealTime()->Unit(benchmark::kMillisecond);

void BM_WarmResolveAfterW2Change(benchmark::State& state) {
  // From the solution at W2 = 0.05 to W2 = 0.055 (+10 %), as a slider move does.
  const auto before = loadProblem("models/twolink/twolink.json", {"weights.W2=0.05"});
  const auto after = loadProblem("models/twolink/twolink.json", {"weights.W2=0.055"});
  const payload::OcpResult start = payload::solveOcp(before, {});
  if (!start.converged()) {
    state.SkipWithError("the starting solve did not converge");
    return;
  }
  const payload::OcpSolveOptions options = withThreads(state);
  for (auto _ : state) {
    const payload::OcpResult r = payload::solveFrom(start, after, options);
    if (!r.converged()) state.SkipWithError(r.bvp.message.c_str());
    benchmark::DoNotOptimize(r.bvp.y.data());
  }
}
BENCHMARK(BM_WarmResolveAfterW2Change)->Arg(1)->Arg(2)->UseRealTime()->Unit(benchmark::kMillisecond);

void BM_MaxPayloadSearchPaperCase(benchmark::State& state) {
  const auto problem = loadProblem("models/twolink/twolink.json");
  payload::PayloadSearchOptions options;  // mp_min 0, step 0.5 kg, e = 0.01 kg, ε = 1e-3: the project's
  options.solve = withThreads(state);
  for (auto _ : state) {
    const payload::PayloadSearchResult r = payload::findMaxPayload(problem, options);
    if (!r.found) state.SkipWithError(r.message.c_str());
    state.counters["mp_max"] = r.mpMax;
    state.counters["solves"] = r.solves;
  }
}
BENCHMARK(BM_MaxPayloadSearchPaperCase)->Arg(1)->Arg(2)->UseRealTime()->Unit(benchmark::kMillisecond);

}  // namespace

BENCHMARK_MAIN();
