#pragma once
// Follower (crank) compensation profile (dissertation §3.5.3, App. C): what
// the cam must add to a crank dragged round at constant speed by the
// carrier. psi(x) = C x - Y(x) with C = 360 deg per cycle; shifted so its
// minimum is 0 and rotated so the cycle starts there (cam angle x_c = 0 is
// the base circle); the 50 discrete samples of the timing map, shifted and
// rotated the same way, are fitted with P(0) = P(360) = 0 and
// P'(0) = P'(360) = P0'. Degrees in and out.
#include <optional>
#include <vector>

#include "problems/gait/cycle_fit.h"
#include "problems/timing/timing_function.h"

namespace synth::problems {

struct FollowerOptions {
  TimingBasis basis = TimingBasis::kPolynomial;
  DegreeRange range{5, 20};
  std::optional<int> degree;
  int continuity = 1;
  double p0_slope = 0.0;          // P0' (deg/deg)
  double pin_start_weight = 0.0;  // > 0: weight of the gait-start sample in a second, pinned fit
};

// The discrete profile: gait sample index (0-based), its cam angle and value.
struct FollowerSample {
  int gait_sample = 0;
  double cam_deg = 0, value_deg = 0;
};

// How one fitted profile does.
struct FollowerFitReport {
  int degree = 0;
  CycleFit fit;
  double amplitude_deg = 0;         // max - min of P over the cycle (dense)
  double min_deg = 0, max_deg = 0;  // min < 0 is a negative excursion
  double min_at_cam_deg = 0;
  double max_fit_error_deg = 0;     // largest |P - discrete|
  int max_fit_error_sample = 0;     // 0-based gait sample
  double max_fit_error_cam_deg = 0;
  double start_fitted_deg = 0;      // P at the gait-start sample
  double start_crank_lead_deg = 0;  // discrete - fitted there: how far the crank is ahead of theta_ref
  double gait_start_x_deg = 0;      // gait time at which the crank actually reaches theta_ref, in [0, 360)
  double objective_unpinned_deg2 = 0;  // F2 with equal weights (for the pinned fit: its price)
  JointFit joints;
};

struct FollowerResult {
  double shift_deg = 0;     // added so that min psi = 0
  double rotation_deg = 0;  // gait time x at the minimum: x_c = x - rotation (mod 360)
  double theta_ref2_deg = 0;  // crank angle (absolute, deg) where the cam is on its base circle
  std::vector<FollowerSample> samples;  // sorted by cam angle
  std::vector<DegreeRow> table;          // Table 3.5 analogue (objective F2 and the joints it gives)
  std::string selection;
  FollowerFitReport fit;                 // at the selected degree
  std::optional<FollowerFitReport> pinned;  // the pinned-start fit, when asked
  std::optional<double> c1_objective_deg2;  // with continuity > 1: F2 of the continuity-1 fit, same degree
  // The profile the cam must produce, psi(x_c) = P(x_c); also as the crank
  // rotation from theta_ref at gait time x: crank_out(x) = x - P(x - rotation) + shift.
  double crank_out(const geometry::FittedFunction& p, double x) const;
};

// The displacement a cam is built for, P(x_c) (deg) at cam angle x_c (deg,
// from the base circle), with derivatives up to order 3:
//  - kTiming: straight from the timing function, P = x - Y(x) + shift with
//    x = x_c + rotation: a cam built on it makes the crank follow Y itself.
//    Smooth to the timing fit's seam continuity.
//  - kRefit: the dissertation's refit of the discrete samples (§3.5.3).
struct CamProfile {
  enum class Source { kTiming, kRefit };
  Source source = Source::kTiming;
  geometry::FittedFunction timing;  // Y(x)
  geometry::FittedFunction refit;   // P(x_c)
  double shift_deg = 0, rotation_deg = 0;
  double operator()(double x_c, int order = 0) const;
};
const char* to_string(CamProfile::Source s);

CycleFitSpec follower_fit_spec(const FollowerResult& base, const FollowerOptions& o, int degree, double start_weight);

FollowerResult fit_follower(const TimingContext& ctx, const TimingResult& timing, const FollowerOptions& o);

}  // namespace synth::problems
