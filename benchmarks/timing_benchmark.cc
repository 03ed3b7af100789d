// Timing stage on the shipped H = 1.75 m linkage (tests/data).
//   build/benchmarks/timing_benchmarks
// BM_SingleFit (one degree-11 Chebyshev fit, no joints) is the baseline.
#include <benchmark/benchmark.h>

#include "common/read_file.h"
#include "problems/timing/follower_profile.h"
#include "problems/timing/timing_function.h"
#include "problems/timing/timing_map.h"
#include "synth/commands/timing_command.h"

namespace {

using namespace synth;

const problems::TimingContext& context() {
  static const problems::TimingContext ctx = [] {
    const std::string path = std::string(SYNTH_TEST_DATA) + "/linkage-H1.75.json";
    return timing_context_from_linkage(read_text_file(path, "fixture"), path, "", nullptr);
  }();
  return ctx;
}

const problems::TimingMap& map() {
  static const problems::TimingMap m = problems::timing_map(context().linkage, context().targets);
  return m;
}

void BM_SingleFit(benchmark::State& state) {
  const problems::CycleFitSpec spec = problems::timing_fit_spec(map(), problems::TimingOptions{}, 11);
  for (auto _ : state) benchmark::DoNotOptimize(problems::fit_cycle(spec));
}
BENCHMARK(BM_SingleFit)->Unit(benchmark::kMicrosecond);

void BM_TimingDegreeSweep(benchmark::State& state) {
  for (auto _ : state) benchmark::DoNotOptimize(problems::fit_timing(context(), map(), problems::TimingOptions{}));
}
BENCHMARK(BM_TimingDegreeSweep)->Unit(benchmark::kMillisecond);

void BM_FollowerDegreeSweep(benchmark::State& state) {
  const problems::TimingResult t = problems::fit_timing(context(), map(), problems::TimingOptions{});
  for (auto _ : state) benchmark::DoNotOptimize(problems::fit_follower(context(), t, problems::FollowerOptions{}));
}
BENCHMARK(BM_FollowerDegreeSweep)->Unit(benchmark::kMillisecond);

void BM_TimingMap(benchmark::State& state) {
  for (auto _ : state) benchmark::DoNotOptimize(problems::timing_map(context().linkage, context().targets));
}
BENCHMARK(BM_TimingMap)->Unit(benchmark::kMillisecond);

}  // namespace

BENCHMARK_MAIN();
