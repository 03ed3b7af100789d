#pragma once
// Strict parsing of option values such as "A:B:STEP" or "X0,X1,Y0,Y1":
// every field a finite decimal number (common/decimal_number.h), nothing
// else, exactly `count` fields.
#include <sstream>
#include <string>
#include <vector>

#include "common/decimal_number.h"
#include "common/input_error.h"

namespace synth {

inline std::vector<double> parse_number_list(const std::string& text, char separator, size_t count,
                                             const std::string& option, const std::string& expected) {
  std::vector<double> v;
  std::stringstream ss(text);
  std::string cell;
  while (std::getline(ss, cell, separator)) {
    double x = 0;
    if (!finite_decimal(cell, &x)) throw InputError(option, text, "expected " + expected);
    v.push_back(x);
  }
  if (v.size() != count || (!text.empty() && text.back() == separator)) throw InputError(option, text, "expected " + expected);
  return v;
}

}  // namespace synth
