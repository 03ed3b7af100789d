#include "problems/machine_family.h"

#include <algorithm>
#include <string>

#include "common/input_error.h"

namespace synth::problems {

LinkageState scaled_linkage(const LinkageState& s, double factor) {
  LinkageState out = s;
  for (int k : {geometry::kPivotX, geometry::kPivotY, geometry::kCrank, geometry::kCoupler, geometry::kRocker,
                geometry::kFrame, geometry::kPointDistance}) {
    out.linkage.p[k] *= factor;
  }
  return out;
}

std::vector<SizeInterval> greedy_cover(int count, const std::function<bool(int, int)>& serves) {
  std::vector<SizeInterval> sizes;
  for (int first = 0; first < count;) {
    if (!serves(first, first)) throw InfeasibleError("no size serves height " + std::to_string(first + 1) + " of the range");
    // good: the last index known served; bad: the first known not served.
    int good = first, bad = count;
    for (int len = 2; first + len - 1 < count; len *= 2) {
      if (!serves(first, first + len - 1)) {
        bad = first + len - 1;
        break;
      }
      good = first + len - 1;
    }
    if (bad == count && good < count - 1) {
      if (serves(first, count - 1)) {
        good = count - 1;
      } else {
        bad = count - 1;
      }
    }
    while (bad - good > 1) {
      const int mid = good + (bad - good) / 2;
      (serves(first, mid) ? good : bad) = mid;
    }
    sizes.push_back({first, good});
    first = good + 1;
  }
  return sizes;
}

}  // namespace synth::problems
