// Solver benchmarks on the paper's case (docs/performance.md): a cold solve, a warm
// re-solve after a 10 % change of W2, and the whole maximum-payload search.
#include "tests/support/LoadProblem.hpp"

#include "core/ocp/MaxPayloadSearch.hpp"
#include "core/ocp/OcpSolver.hpp"

#include <benchmark/benchmark.h>

namespace {

using payload::testing::loadProblem;

void BM_ColdSolvePaperCase(benchmark::State& state) {
  const auto problem = loadProblem("models/twolink/twolink.json");  // mp = 4 kg, W2 = 0
  for (auto _ : state) {
    const payload::OcpResult r = payload::solveOcp(problem, {});
    if (!r.converged()) state.SkipWithError(r.bvp.message.c_str());
    benchmark::DoNotOptimize(r.bvp.y.data());
  }
}
BENCHMARK(BM_ColdSolvePaperCase)->Unit(benchmark::kMillisecond);

void BM_WarmResolveAfterW2Change(benchmark::State& state) {
  // From the solution at W2 = 0.05 to W2 = 0.055 (+10 %), as a slider move does.
  const auto before = loadProblem("models/twolink/twolink.json", {"weights.W2=0.05"});
  const auto after = loadProblem("models/twolink/twolink.json", {"weights.W2=0.055"});
  const payload::OcpResult start = payload::solveOcp(before, {});
  if (!start.converged()) {
    state.SkipWithError("the starting solve did not converge");
    return;
  }
  for (auto _ : state) {
    const payload::OcpResult r = payload::solveFrom(start, after, {});
    if (!r.converged()) state.SkipWithError(r.bvp.message.c_str());
    benchmark::DoNotOptimize(r.bvp.y.data());
  }
}
BENCHMARK(BM_WarmResolveAfterW2Change)->Unit(benchmark::kMillisecond);

void BM_MaxPayloadSearchPaperCase(benchmark::State& state) {
  const auto problem = loadProblem("models/twolink/twolink.json");
  payload::PayloadSearchOptions options;  // mp_min 0, step 0.5 kg, e = 0.01 kg, ε = 1e-3: the project's
  for (auto _ : state) {
    const payload::PayloadSearchResult r = payload::findMaxPayload(problem, options);
    if (!r.found) state.SkipWithError(r.message.c_str());
    state.counters["mp_max"] = r.mpMax;
    state.counters["solves"] = r.solves;
  }
}
BENCHMARK(BM_MaxPayloadSearchPaperCase)->Unit(benchmark::kMillisecond);

}  // namespace

BENCHMARK_MAIN();
