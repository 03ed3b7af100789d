#pragma once
// Shared by the libFuzzer targets: a parser may reject its input only with
// synth::InputError (what the CLI turns into one line and exit 2); any other
// exception, crash or sanitizer report is a finding.
#include <cstddef>
#include <cstdint>
#include <string>

#include "common/input_error.h"

namespace synth::fuzz {

inline std::string text(const uint8_t* data, size_t size) { return std::string(reinterpret_cast<const char*>(data), size); }

template <typename F>
int expect_input_errors_only(F&& f) {
  try {
    f();
  } catch (const synth::InputError&) {
  }
  return 0;
}

}  // namespace synth::fuzz
