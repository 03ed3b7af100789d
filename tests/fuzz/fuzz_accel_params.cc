// A `synth accel --params` (and `synth kinematics --params`) document.
#include <nlohmann/json.hpp>

#include "fuzz_common.h"
#include "synth/commands/accel_command.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const std::optional<nlohmann::json> doc = synth::fuzz::json_document(data, size);
  if (!doc) return 0;
  const nlohmann::json& j = *doc;
  return synth::fuzz::expect_input_errors_only([&] { synth::accel_params_from_json(j, "fuzz"); });
}
