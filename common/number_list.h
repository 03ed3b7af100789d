#pragma once
// Strict parsing of option values such as "A:B:STEP" or "X0,X1,Y0,Y1":
// every field a finite number, nothing else, exactly `count` fields.
#include <cmath>
#include <sstream>
#include <string>
#include <vector>

#include "common/input_error.h"

namespace synth {

inline std::vector<double> parse_number_list(const std::string& text, char separator, size_t count,
                                             const std::string& option, const std::string& expected) {
  std::vector<double> v;
  std::stringstream ss(text);
  std::string cell;
  while (std::getline(ss, cell, separator)) {
    size_t used = 0;
    double x = 0;
    try {
      x = std::stod(cell, &used);
    } catch (const std::exception&) {
      used = 0;
    }
    if (used == 0 || used != cell.size() || !std::isfinite(x)) throw InputError(option, text, "expected " + expected);
    v.push_back(x);
  }
  if (v.size() != count || (!text.empty() && text.back() == separator)) throw InputError(option, text, "expected " + expected);
  return v;
}

}  // namespace synth
