// The dynamics stage on the shipped H = 1.75 m linkage's timing and its cam
// (CW, alpha_max 58 deg), at the stage's 3600 instants.
//   build/benchmarks/dynamics_benchmarks
// BM_CamSimulation (the simulation synth design runs before it) is the baseline.
#include <benchmark/benchmark.h>

#include <cmath>
#include <vector>

#include "common/units.h"
#include "problems/cam/cam_simulation.h"
#include "tests/support/timing_fixture.h"
#include "trainer/dynamics_stage.h"

namespace {

using namespace synth;

struct Machine {
  problems::TimingDocument timing = fixture_timing();
  problems::CamSpec spec;
  problems::CamDesign cam;
  problems::MachineLayout layout;
  Machine() {
    timing.context.linkage = geometry::transformed(timing.context.linkage, 0.998, 0.0);
    spec.follower = problems::cam_profile(timing, problems::CamProfile::Source::kTiming);
    spec.crank_direction = timing.direction;
    spec.alpha_max = deg_to_rad(58);
    spec.cross_check = false;
    const problems::CamSpec free = spec;
    cam = problems::cam_on_gears(free, problems::design_cam(free), 2e-3, 1.0, &spec);
    layout = problems::machine_layout(timing, spec, cam, 0.015, 2e-3, "module");
  }
};
const Machine& machine() {
  static const Machine m;
  return m;
}

void BM_CamSimulation(benchmark::State& state) {
  const Machine& m = machine();
  for (auto _ : state) benchmark::DoNotOptimize(problems::simulate_cam(m.timing, m.spec, m.cam, 0.015));
}
BENCHMARK(BM_CamSimulation)->Unit(benchmark::kMillisecond);

void BM_DynamicsStage(benchmark::State& state) {
  const Machine& m = machine();
  int instants = 0;
  for (auto _ : state) instants = dynamics_stage(DynamicsOptions{}, 1.75, m.timing, m.spec, m.cam, m.layout).drive.leg.x_deg.size();
  state.counters["instants"] = instants;
}
BENCHMARK(BM_DynamicsStage)->Unit(benchmark::kMillisecond);

// Its two parts at 3600 instants: the leg's dynamics and the cam's closure.
void BM_DriveDynamics(benchmark::State& state) {
  const Machine& m = machine();
  problems::DriveSpec d;
  d.linkage = m.timing.context.linkage;
  d.leg = m.timing.context.leg;
  d.inertia = problems::leg_inertia(75.0, 1.75, d.leg);
  d.crank = problems::crank_of_cam(m.timing, m.spec);
  for (auto _ : state) benchmark::DoNotOptimize(problems::drive_dynamics(d));
}
BENCHMARK(BM_DriveDynamics)->Unit(benchmark::kMillisecond);

void BM_CamClosure(benchmark::State& state) {
  const Machine& m = machine();
  std::vector<double> x, torque;
  for (int k = 0; k < 3600; ++k) {
    x.push_back(0.1 * k);
    torque.push_back(std::sin(deg_to_rad(x.back())));
  }
  for (auto _ : state) benchmark::DoNotOptimize(problems::cam_closure(m.spec, m.cam, x, torque, problems::ClosureOptions{}));
}
BENCHMARK(BM_CamClosure)->Unit(benchmark::kMillisecond);

}  // namespace

BENCHMARK_MAIN();
