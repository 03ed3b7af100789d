// A `synth accel --params` (and `synth kinematics --params`) document.
#include <nlohmann/json.hpp>

#include "fuzz_common.h"
#include "synth/commands/accel_command.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const nlohmann::json j = nlohmann::json::parse(synth::fuzz::text(data, size), nullptr, false);
  if (j.is_discarded()) return 0;
  return synth::fuzz::expect_input_errors_only([&] { synth::accel_params_from_json(j, "fuzz"); });
}
