// Accelerometer kinematics throughput.
//   build/benchmarks/accel_benchmarks
// BM_Forward (readings of one state) is the baseline; items/s are samples/s.
#include <benchmark/benchmark.h>

#include <vector>

#include "common/units.h"
#include "geometry/limb_accel.h"
#include "problems/sensing/pedalling_motion.h"
#include "problems/sensing/sensor_error.h"

namespace {

using namespace synth;

std::vector<geometry::LimbState<double>> cycle(int n) {
  const problems::PedallingSetup s = problems::thesis_setup(0.3, problems::MotionMode::kConsistent);
  std::vector<geometry::LimbState<double>> out;
  for (int i = 0; i < n; ++i) out.push_back(problems::pedalling_state(s, kTwoPi * i / n));
  return out;
}

void BM_Forward(benchmark::State& state) {
  const auto states = cycle(1024);
  const geometry::AccelParams p = problems::thesis_setup(0.3, problems::MotionMode::kConsistent).params;
  size_t i = 0;
  for (auto _ : state) benchmark::DoNotOptimize(geometry::accelerometer_readings(p, states[i++ & 1023]));
  state.SetItemsProcessed(state.iterations());
}
BENCHMARK(BM_Forward);

void BM_Inverse(benchmark::State& state) {
  const auto states = cycle(1024);
  const geometry::AccelParams p = problems::thesis_setup(0.3, problems::MotionMode::kConsistent).params;
  std::vector<geometry::Readings<double>> readings;
  for (const auto& s : states) readings.push_back(geometry::accelerometer_readings(p, s));
  size_t i = 0;
  geometry::OmegaContinuity sign;
  for (auto _ : state) {
    const size_t k = i++ & 1023;
    const auto& s = states[k];
    geometry::LimbSolution<double> sol;
    geometry::limb_inverse(p, s.theta1, s.omega1, s.alpha1, s.theta2, s.omega2, s.alpha2, readings[k], &sol);
    benchmark::DoNotOptimize(sign.next(sol.calf.omega2));
  }
  state.SetItemsProcessed(state.iterations());
}
BENCHMARK(BM_Inverse);

// The whole error analysis of one separation and precision: 360 crank angles, 2000 draws each.
void BM_SensorError(benchmark::State& state) {
  problems::SensorErrorOptions o;
  for (auto _ : state) {
    benchmark::DoNotOptimize(problems::sensor_error(problems::thesis_setup(0.3, problems::MotionMode::kThesis), o));
  }
}
BENCHMARK(BM_SensorError)->Unit(benchmark::kMillisecond);

}  // namespace

BENCHMARK_MAIN();
