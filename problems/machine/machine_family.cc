#include "problems/machine/machine_family.h"

#include <algorithm>
#include <string>

namespace synth::problems {

LinkageState scaled_linkage(const LinkageState& s, double factor) {
  LinkageState out = s;
  for (int k : {geometry::kPivotX, geometry::kPivotY, geometry::kCrank, geometry::kCoupler, geometry::kRocker,
                geometry::kFrame, geometry::kPointDistance}) {
    out.linkage.p[k] *= factor;
  }
  return out;
}

SizeCover greedy_cover(int count, const std::function<int(int, int)>& served_through) {
  SizeCover cover;
  std::vector<SizeInterval>& sizes = cover.sizes;
  for (int first = 0; first < count;) {
    // good: the last index known served; bad: the first known not served.
    int good = first - 1, bad = count;
    auto ask = [&](int last) {
      good = std::max(good, served_through(first, last));
      if (good < last) bad = std::min(bad, last);
      return good >= last;
    };
    if (!ask(first)) {
      cover.outcome = Outcome::infeasible("no size serves height " + std::to_string(first + 1) + " of the range");
      return cover;
    }
    for (int len = 2; first + len - 1 < count && bad == count; len *= 2) {
      if (first + len - 1 > good) ask(first + len - 1);
    }
    if (bad == count && good < count - 1) ask(count - 1);
    while (bad - good > 1) ask(good + (bad - good) / 2);
    sizes.push_back({first, good});
    first = good + 1;
  }
  return cover;
}

}  // namespace synth::problems
