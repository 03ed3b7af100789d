// Cam stage on the shipped H = 1.75 m linkage's follower profile.
//   build/benchmarks/cam_benchmarks
// BM_FollowerStates (the 3600 follower samples the region needs) is the baseline.
#include <benchmark/benchmark.h>

#include "common/read_file.h"
#include "common/units.h"
#include "geometry/cam_region.h"
#include "problems/cam/cam_design.h"
#include "problems/timing/follower_profile.h"
#include "problems/timing/timing_function.h"
#include "problems/timing/timing_map.h"
#include "synth/commands/timing_command.h"

namespace {

using namespace synth;

const problems::CamProfile& follower() {
  static const problems::CamProfile f = [] {
    const std::string path = std::string(SYNTH_TEST_DATA) + "/linkage-H1.75.json";
    const problems::TimingContext ctx = timing_context_from_linkage(read_text_file(path, "fixture"), path, "", nullptr);
    const problems::TimingMap map = problems::timing_map(ctx.linkage, ctx.targets);
    const problems::TimingResult t = problems::fit_timing(ctx, map, problems::TimingOptions{});
    const problems::FollowerResult f = problems::fit_follower(ctx, t, problems::FollowerOptions{});
    problems::CamProfile p;
    p.timing = t.fit.function;
    p.refit = f.fit.fit.function;
    p.shift_deg = f.shift_deg;
    p.rotation_deg = f.rotation_deg;
    return p;
  }();
  return f;
}

problems::CamSpec spec(double alpha_deg, bool cross_check) {
  problems::CamSpec s;
  s.follower = follower();
  s.alpha_max = deg_to_rad(alpha_deg);
  s.cross_check = cross_check;
  return s;
}

void BM_FollowerStates(benchmark::State& state) {
  for (auto _ : state) benchmark::DoNotOptimize(problems::follower_states(follower(), 3600));
}
BENCHMARK(BM_FollowerStates)->Unit(benchmark::kMillisecond);

void BM_PermissibleRegion(benchmark::State& state) {
  const std::vector<geometry::FollowerState> s = problems::follower_states(follower(), 3600);
  for (auto _ : state) {
    benchmark::DoNotOptimize(geometry::permissible_region(1.0, 1, deg_to_rad(55), s, 1000.0, {1.0, 0.0}));
  }
}
BENCHMARK(BM_PermissibleRegion)->Unit(benchmark::kMillisecond);

// Region, optimum, fine re-check and profile at alpha_max = 55 deg (CW);
// argument 1: with the Ipopt cross-check over all 7200 pressure rows.
void BM_DesignCam(benchmark::State& state) {
  const problems::CamSpec s = spec(55.0, state.range(0) != 0);
  for (auto _ : state) benchmark::DoNotOptimize(problems::design_cam(s));
}
BENCHMARK(BM_DesignCam)->Arg(0)->Arg(1)->Unit(benchmark::kMillisecond);

}  // namespace

BENCHMARK_MAIN();
