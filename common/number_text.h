#pragma once
// A number as a message shows it (stream default: 6 significant digits).
#include <sstream>
#include <string>

namespace synth {

inline std::string number_text(double v) {
  std::ostringstream s;
  s << v;
  return s.str();
}

}  // namespace synth
