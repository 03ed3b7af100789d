#pragma once
// Shared by the libFuzzer targets: a parser may reject its input only with
// synth::InputError (what the CLI turns into one line and exit 2); any other
// exception, crash or sanitizer report is a finding.
#include <cstddef>
#include <cstdint>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include <nlohmann/json.hpp>

#include "common/input_error.h"
#include "common/read_json.h"

namespace synth::fuzz {

inline std::string text(const uint8_t* data, size_t size) { return std::string(reinterpret_cast<const char*>(data), size); }

// The input as synth reads every JSON document (depth limit, repeated keys
// refused); none if it refuses it.
inline std::optional<nlohmann::json> json_document(const uint8_t* data, size_t size) {
  try {
    return synth::parse_json_text(text(data, size), "fuzz", "");
  } catch (const synth::InputError&) {
    return std::nullopt;
  }
}

// A JSON input as shard files: an array of up to 16 documents, or one.
inline std::vector<std::pair<std::string, nlohmann::json>> shard_files(const nlohmann::json& j) {
  std::vector<std::pair<std::string, nlohmann::json>> files;
  if (j.is_array() && !j.empty() && j.size() <= 16) {
    for (size_t i = 0; i < j.size(); ++i) files.emplace_back("fuzz" + std::to_string(i), j[i]);
  } else {
    files.emplace_back("fuzz", j);
  }
  return files;
}

template <typename F>
int expect_input_errors_only(F&& f) {
  try {
    f();
  } catch (const synth::InputError&) {
  }
  return 0;
}

}  // namespace synth::fuzz
