#pragma once
// Ordered matching of target points to a sampled closed curve: every target
// gets a curve sample, and going round the targets in order goes round the
// curve once in one direction (no jumps where the curve folds near itself).
#include <vector>

namespace synth::geometry {

struct Point2 {
  double x = 0.0, y = 0.0;
};

struct OrderedMatch {
  std::vector<int> sample;  // curve sample index for each target
  int direction = 1;        // +1: targets follow increasing sample index, -1: decreasing
  double cost = 0.0;        // sum of squared distances
  bool ok = false;          // false if no valid ordered assignment exists
};

// Dynamic programme over the sampled curve (samples are equally spaced in the
// curve parameter and closed: sample M follows M-1). Minimizes the sum of
// squared distances subject to strictly monotone, once-round indices.
// Invalid samples (nullptr-valid mask false) are never used. Both directions
// are tried; `start_candidates` limits the samples tried for the first
// target to its nearest ones (0 = all, exact).
OrderedMatch match_in_order(const std::vector<Point2>& curve, const std::vector<bool>& valid,
                            const std::vector<Point2>& targets, int start_candidates = 0);

// Plain nearest-sample matching (for comparison: may jump across folds).
std::vector<int> match_nearest(const std::vector<Point2>& curve, const std::vector<bool>& valid,
                               const std::vector<Point2>& targets);

}  // namespace synth::geometry
