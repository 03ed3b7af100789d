#pragma once
// Crank angles of target points on a sampled coupler curve (dissertation
// §3.3): the targets matched to samples in order round the curve
// (match_in_order), and the matched samples' crank angles unwrapped into
// one turn in the direction of travel.
#include <vector>

#include "geometry/fourbar.h"
#include "geometry/ordered_match.h"

namespace synth::geometry {

struct CrankMatch {
  bool ok = false;            // false if no ordered assignment exists
  int direction = 1;          // +1: the crank turns CCW while the targets are visited
  std::vector<int> sample;    // matched sample index per target
  // rad: theta[0] is the first target's sample angle, then each step to the
  // next target's sample, taken in `direction` and within one turn.
  std::vector<double> theta;
  // Samples from the first target's to target i's, in `direction`
  // (0 = steps(0) < steps(1) < ... < the number of samples).
  int steps(size_t i, int samples) const;
};

// `curve`: sample_coupler_curve(linkage, M), equally spaced over one turn;
// `start_candidates` as in match_in_order.
CrankMatch match_crank_angles(const std::vector<CurveSample>& curve, const std::vector<Point2>& targets,
                              int start_candidates);

}  // namespace synth::geometry
