// A `synth design --config` file.
#include <nlohmann/json.hpp>

#include "fuzz_common.h"
#include "synth/commands/design_command.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const nlohmann::json j = nlohmann::json::parse(synth::fuzz::text(data, size), nullptr, false);
  if (j.is_discarded()) return 0;
  return synth::fuzz::expect_input_errors_only([&] {
    synth::DesignConfig c;
    synth::apply_config_json(j, "fuzz", &c);
  });
}
