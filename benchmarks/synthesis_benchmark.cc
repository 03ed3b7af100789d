// Wall time of the default synthesis (H = 1.75 m) and of its pieces.
//   build/benchmarks/synth_benchmarks --benchmark_min_time=1
// BM_OrderedMatch is the baseline: ratios are reported against it.
#include <benchmark/benchmark.h>

#include "geometry/ordered_match.h"
#include "problems/linkage/path_synthesis_search.h"
#include "synth/commands/linkage_command.h"

namespace {

using namespace synth;

const problems::SynthesisSpec& default_spec() {
  static const problems::SynthesisSpec spec = linkage_spec(LinkageStageOptions{}, nullptr);
  return spec;
}

const problems::LinkageState& default_design() {
  static const problems::LinkageState design = [] {
    problems::SearchOptions o;
    o.starts = 30;
    o.refine = 1;
    return problems::synthesize_path(default_spec(), o).design;
  }();
  return design;
}

void BM_OrderedMatch(benchmark::State& state) {
  problems::LinkageState s = default_design();
  for (auto _ : state) benchmark::DoNotOptimize(problems::match_targets(default_spec(), 720, &s));
}
BENCHMARK(BM_OrderedMatch)->Unit(benchmark::kMillisecond);

void BM_LocalSolveAllConstraints(benchmark::State& state) {
  const solvers::Backend backend = state.range(0) ? solvers::Backend::kIpopt : solvers::Backend::kCeres;
  for (auto _ : state) {
    problems::LinkageState s = default_design();
    s.linkage.p[geometry::kCrank] *= 1.03;
    benchmark::DoNotOptimize(problems::solve_local(default_spec(), problems::Objective::kDistance,
                                                   problems::ConstraintSet::kAll, backend, &s));
  }
  state.SetLabel(backend == solvers::Backend::kIpopt ? "ipopt" : "ceres");
}
BENCHMARK(BM_LocalSolveAllConstraints)->Arg(0)->Arg(1)->Unit(benchmark::kMillisecond);

void BM_DefaultSynthesis(benchmark::State& state) {
  const LinkageStageOptions defaults;
  for (auto _ : state) {
    problems::SearchOptions o;
    o.seed = defaults.seed;
    o.starts = defaults.starts;
    o.refine = defaults.refine;
    benchmark::DoNotOptimize(problems::synthesize_path(default_spec(), o));
  }
}
// Three runs, median reported: single runs on these shared machines vary by up to 50 %.
BENCHMARK(BM_DefaultSynthesis)->Unit(benchmark::kSecond)->Iterations(1)->Repetitions(3)->ReportAggregatesOnly(true);

}  // namespace

BENCHMARK_MAIN();
