#pragma once
// Calf and thigh angle uncertainty from accelerometer precision (thesis
// §3.4), over a whole crank cycle of the pedalling model: by linearization
// with exact derivatives (Ceres Jets through the inverse model) and by a
// seeded Monte Carlo of the same noise.
#include <cstdint>
#include <vector>

#include "problems/sensing/pedalling_motion.h"

namespace synth::problems {

enum class PrecisionBasis { kRelative, kFullScale };

struct SensorErrorOptions {
  double precision = 0.05;  // delta: 0.05 = 5 %
  PrecisionBasis basis = PrecisionBasis::kRelative;  // sigma_i = delta |a_i|, or delta * full_scale
  double full_scale = 2 * 9.81;                      // m/s^2, with kFullScale
  int crank_samples = 360;
  int monte_carlo = 2000;  // draws per crank sample (0: none)
  uint64_t seed = 1;
};

struct SegmentError {
  // Standard uncertainty of the segment angle (deg) at each crank sample.
  std::vector<double> linear_deg, monte_carlo_deg;
  std::vector<double> thesis_form_deg;  // the thesis's k = sin(theta) route (Eq. 3.67 to Eq. 3.75), calf only
  std::vector<double> bound_deg;        // worst case of the linearization: sum |d theta / d a_i| sigma_i
  double max_linear = 0, mean_linear = 0;
  double max_bound = 0;
  double max_monte_carlo = 0, mean_monte_carlo = 0;
  double max_thesis_form = 0;
};

struct SensorError {
  std::vector<double> crank_deg;
  SegmentError calf, thigh;
};

// The linearized uncertainties (rad) at one crank angle.
struct AngleUncertainty {
  double calf = 0, thigh = 0;              // RSS
  double calf_bound = 0, thigh_bound = 0;  // worst-case sum
  double calf_thesis_form = 0;             // via k = sin(theta03)
};
AngleUncertainty linear_uncertainty(const PedallingSetup& setup, double theta1, const SensorErrorOptions& options);

// Throws InputError for precision <= 0 or coincident accelerometers.
SensorError sensor_error(const PedallingSetup& setup, const SensorErrorOptions& options);

}  // namespace synth::problems
