// A `synth linkage` document as `synth timing` reads it.
#include <nlohmann/json.hpp>

#include "fuzz_common.h"
#include "problems/timing/timing_json.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const std::optional<nlohmann::json> doc = synth::fuzz::json_document(data, size);
  if (!doc) return 0;
  const nlohmann::json& j = *doc;  // not JSON: the CLI reports the parse error itself
  return synth::fuzz::expect_input_errors_only([&] { synth::problems::timing_context_from_json(j, "fuzz", "", nullptr); });
}
