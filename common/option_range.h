#pragma once
// A numeric option (or field) within its documented range: an InputError
// naming it otherwise, "must be a finite number" for NaN and infinity.
// require_in_range for a closed range [lo, hi], require_above_up_to for (lo, hi].
#include <cmath>
#include <string>

#include "common/input_error.h"
#include "common/number_text.h"

namespace synth {

inline double require_in_range(const std::string& option, double v, double lo, double hi, const std::string& unit) {
  if (!std::isfinite(v)) throw InputError(option, number_text(v), "must be a finite number");
  if (v < lo || v > hi) {
    throw InputError(option, exact_number_text(v), "must be in [" + number_text(lo) + ", " + number_text(hi) + "]" + (unit.empty() ? "" : " " + unit));
  }
  return v;
}

// The same for a range open below, (lo, hi]: a length, a density, a factor above 1.
inline double require_above_up_to(const std::string& option, double v, double lo, double hi, const std::string& unit) {
  if (!std::isfinite(v)) throw InputError(option, number_text(v), "must be a finite number");
  if (!(v > lo) || v > hi) {
    throw InputError(option, exact_number_text(v), "must be in (" + number_text(lo) + ", " + number_text(hi) + "]" + (unit.empty() ? "" : " " + unit));
  }
  return v;
}

}  // namespace synth
