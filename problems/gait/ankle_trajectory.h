#pragma once
// Ankle path relative to the hip (dissertation §2.4, Eq. 2.5) and the
// per-sample joint bands that a synthesized path must respect.
#include <vector>

#include "geometry/leg.h"
#include "geometry/ordered_match.h"
#include "problems/gait/gait_data.h"

namespace synth::problems {

// Winter's segment ratios: thigh and shank over body height.
constexpr double kThighOverHeight = 0.245, kShankOverHeight = 0.246;
// Winter's leg of a height: thigh kThighOverHeight H, shank kShankOverHeight H.
geometry::LegLengths leg_from_height(double height_m);
// The thigh and shank lengths a design accepts, m.
constexpr double kMinSegmentLength = 0.1, kMaxSegmentLength = 1.0;
// The height whose Winter leg has this thigh + shank.
double height_from_leg(const geometry::LegLengths& leg);

struct GaitSample {
  geometry::Point2 ankle;            // m, hip at the origin
  double hip_mean = 0, hip_sd = 0;   // rad
  double knee_mean = 0, knee_sd = 0; // rad
};

struct AnklePath {
  geometry::LegLengths leg;
  // The distinct samples of a closed table (its last sample equals the
  // first and is left out): 50 for the dissertation's 51-sample table.
  std::vector<GaitSample> samples;
};

// Requires a closed table (see close_cycle).
AnklePath ankle_path(const GaitTable& table, const geometry::LegLengths& leg);

}  // namespace synth::problems
