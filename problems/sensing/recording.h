#pragma once
// Processing an ergometer recording (thesis §4.2-4.3): time, crank and pedal
// encoder angles, eight accelerometer channels per sample, at any sample
// rate. Integrity first (§4.2.3 checked its acquisition for missed trigger
// pulses): timestamp gaps and encoder jumps are found and reported with
// their sample numbers; then encoder angles are differentiated by a local
// quadratic least-squares fit over a window (a Savitzky-Golay filter for
// non-uniform times), and the inverse model gives the limb kinematics per
// sample. omega's sign: continued from sample to sample by integrating the
// measured alpha, and fixed for the whole series by the sign under which
// d omega / dt agrees with alpha.
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "geometry/limb_accel.h"

namespace synth::problems {

struct RecordingSample {
  double time = 0;                 // s
  double crank = 0, pedal = 0;     // rad (unwrapped), pedal relative to the crank
  geometry::Readings<double> readings;
  bool has_truth = false;
  double theta03_true = 0, theta04_true = 0;  // rad, from simulated recordings
  double omega3_true = 0, omega4_true = 0;    // rad/s
};

struct IntegrityIssue {
  int sample = 0;       // 1-based sample number (the later of the pair)
  std::string kind;     // "time_gap" | "encoder_jump"
  double value = 0;     // the gap (s) or the jump (rad)
  double bound = 0;
};

struct IntegrityOptions {
  double gap_factor = 1.5;       // gaps beyond this times the median period
  double max_encoder_step = 0.0;  // rad per sample; 0: 10x the median |step| plus 4 counts
  double counts_per_rev = 2048;
};

std::vector<IntegrityIssue> check_integrity(const std::vector<RecordingSample>& samples, const IntegrityOptions& o);

// Inserts samples at the median period into every time gap, interpolating
// linearly (angles and readings), and replaces encoder jumps by the linear
// interpolation of their neighbours. Throws InputError naming the row when
// the gaps would hold more samples than the recording (at least
// kMinFillAllowance are allowed).
constexpr double kMinFillAllowance = 1e4;
std::vector<RecordingSample> fill_gaps(const std::vector<RecordingSample>& samples, const std::vector<IntegrityIssue>& issues,
                                       const IntegrityOptions& o);

struct KinematicsSample {
  double time = 0;
  double theta1 = 0, omega1 = 0, alpha1 = 0, theta2 = 0, omega2 = 0, alpha2 = 0;
  double omega3 = 0, alpha3 = 0, theta03 = 0, omega4 = 0, alpha4 = 0, theta04 = 0;
  geometry::Vec2<double> knee{0, 0}, hip{0, 0};
};

// Local quadratic least-squares fit of v(t) over the samples within
// half_window seconds of each one (at least 2 on each side; shifted at the
// ends): first and second derivative at every sample. A window in time, not
// in samples, so quantized encoders give the same accuracy at any rate.
void smooth_derivatives(const std::vector<double>& t, const std::vector<double>& v, double half_window,
                        std::vector<double>* d1, std::vector<double>* d2);

std::vector<KinematicsSample> process_recording(const geometry::AccelParams& params,
                                                const std::vector<RecordingSample>& samples, double half_window);

// RMS errors of the processed calf and thigh angles (wrapped to within
// +-pi, rad) and rates (rad/s) against the truth of the `samples` that carry
// it (simulated recordings); `kinematics` is process_recording of them.
// nullopt when no sample carries the truth.
struct TruthErrors {
  double theta03 = 0, theta04 = 0, omega3 = 0, omega4 = 0;
  int samples = 0;
};
std::optional<TruthErrors> truth_errors(const std::vector<RecordingSample>& samples,
                                        const std::vector<KinematicsSample>& kinematics);

// A recording of the pedalling model (for end-to-end tests): `rate` Hz for
// `seconds`, reading noise sigma = noise * |a_i|, encoders quantized to
// counts_per_rev. Truth angles are kept.
struct SimulatedRecordingOptions {
  double rate = 200, seconds = 5, noise = 0.01, counts_per_rev = 2048;
  uint64_t seed = 1;
};
struct PedallingSetup;
std::vector<RecordingSample> simulate_recording(const PedallingSetup& setup, const SimulatedRecordingOptions& o);

}  // namespace synth::problems
