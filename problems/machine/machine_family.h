#pragma once
// The fewest sizes of a machine that serve a range of patient heights.
#include <functional>
#include <vector>

#include "common/outcome.h"
#include "problems/linkage/path_synthesis_problem.h"

namespace synth::problems {

// The linkage scaled by s about the hip (the origin): every length and both
// pivots times s, the angles and the crank angles theta_i as they are (so
// the timing, and the cam, are the same).
LinkageState scaled_linkage(const LinkageState& s, double factor);

// Heights first..last (indices into the range, inclusive) served by one size.
struct SizeInterval {
  int first = 0, last = 0;
};

// The fewest intervals covering 0..count-1, assuming that a size serving an
// interval serves every interval inside it (then the greedy cover from the
// bottom, each interval as long as it can be, is optimal). Each interval is
// extended by doubling its length and then bisecting its upper end.
// `served_through(first, last)` is asked of intervals that start at
// `first`: it returns `last` when first..last is served, else the highest k
// below it for which first..k is known served by what it tried (first - 1
// if none), which the search takes as served without asking again. It must
// serve first..first, or the cover is infeasible there (the intervals
// found below it kept). The next interval starts one above the last.
struct SizeCover {
  Outcome outcome;
  std::vector<SizeInterval> sizes;
};
SizeCover greedy_cover(int count, const std::function<int(int first, int last)>& served_through);

}  // namespace synth::problems
