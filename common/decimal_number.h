#pragma once
// A whole text as a finite decimal number, read one way by every table
// synth reads (gait, points, patients and recording CSVs): an optional
// sign, digits with an optional point and exponent. Hexadecimal, "inf" and
// "nan" are not numbers here; a value below the smallest normal double
// (1e-320) is read as the subnormal or zero it rounds to.
#include <charconv>
#include <cmath>
#include <cstdlib>
#include <string>
#include <string_view>

namespace synth {

inline bool finite_decimal(std::string_view text, double* v) {
  const char* first = text.data();
  const char* last = text.data() + text.size();
  if (first != last && *first == '+') ++first;  // from_chars takes '-' only
  auto [ptr, ec] = std::from_chars(first, last, *v, std::chars_format::general);
  if (ec == std::errc::result_out_of_range && ptr == last) {
    // strtod rounds an underflow to a subnormal or zero and an overflow
    // to HUGE_VAL, which the finiteness test then refuses.
    *v = std::strtod(std::string(first, last).c_str(), nullptr);
    ec = std::errc();
  }
  return first != last && ec == std::errc() && ptr == last && std::isfinite(*v);
}

}  // namespace synth
