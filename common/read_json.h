#pragma once
// JSON from user input: any parse failure (syntax, a number too large for a
// double, ...) is an InputError naming the field (option or file) and value.
#include <string>

#include <nlohmann/json.hpp>

#include "common/input_error.h"
#include "common/read_file.h"

namespace synth {

inline nlohmann::json parse_json_text(const std::string& text, const std::string& field, const std::string& value) {
  try {
    return nlohmann::json::parse(text);
  } catch (const nlohmann::json::exception& e) {
    throw InputError(field, value, std::string("not valid JSON: ") + e.what());
  }
}

// The file at `path`, given by `option`.
inline nlohmann::json read_json_file(const std::string& path, const std::string& option) {
  return parse_json_text(read_text_file(path, option), option, path);
}

}  // namespace synth
