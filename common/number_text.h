#pragma once
// A number as a message shows it (stream default: 6 significant digits).
#include <charconv>
#include <sstream>
#include <string>

namespace synth {

inline std::string number_text(double v) {
  std::ostringstream s;
  s << v;
  return s.str();
}

// The shortest text that reads back as v: a value refused for being out of
// range is shown as given (10.0000000001 is not "10").
inline std::string exact_number_text(double v) {
  char buf[32];
  const auto r = std::to_chars(buf, buf + sizeof buf, v);
  return std::string(buf, r.ptr);
}

}  // namespace synth
