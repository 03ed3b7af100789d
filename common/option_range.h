#pragma once
// A numeric option (or field) within its documented range: an InputError
// naming it otherwise, "must be a finite number" for NaN and infinity.
#include <cmath>
#include <string>

#include "common/input_error.h"
#include "common/number_text.h"

namespace synth {

inline double require_in_range(const std::string& option, double v, double lo, double hi, const std::string& unit) {
  if (!std::isfinite(v)) throw InputError(option, number_text(v), "must be a finite number");
  if (v < lo || v > hi) {
    throw InputError(option, number_text(v), "must be in [" + number_text(lo) + ", " + number_text(hi) + "]" + (unit.empty() ? "" : " " + unit));
  }
  return v;
}

}  // namespace synth
