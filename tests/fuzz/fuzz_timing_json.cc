// A `synth timing` document as `synth cam` reads it.
#include <nlohmann/json.hpp>

#include "fuzz_common.h"
#include "problems/timing/timing_json.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const nlohmann::json j = nlohmann::json::parse(synth::fuzz::text(data, size), nullptr, false);
  if (j.is_discarded()) return 0;
  return synth::fuzz::expect_input_errors_only([&] { synth::problems::timing_document_from_json(j, "fuzz"); });
}
