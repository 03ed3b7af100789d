#pragma once
// Whole-file read for user inputs; a missing or unreadable file is an
// InputError naming the option that gave it.
#include <fstream>
#include <sstream>
#include <string>

#include "common/input_error.h"

namespace synth {

// Text without a leading UTF-8 byte-order mark (spreadsheets write one
// before a CSV's header).
inline std::string without_utf8_bom(const std::string& text) {
  return text.compare(0, 3, "\xEF\xBB\xBF") == 0 ? text.substr(3) : text;
}

inline std::string read_text_file(const std::string& path, const std::string& option) {
  std::ifstream f(path, std::ios::binary);
  if (!f) throw InputError(option, path, "cannot open file");
  std::ostringstream ss;
  ss << f.rdbuf();
  if (f.bad()) throw InputError(option, path, "read failed");
  return ss.str();
}

}  // namespace synth
