// A `synth design --config` file.
#include <nlohmann/json.hpp>

#include "fuzz_common.h"
#include "synth/commands/design_command.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const std::optional<nlohmann::json> doc = synth::fuzz::json_document(data, size);
  if (!doc) return 0;
  const nlohmann::json& j = *doc;
  return synth::fuzz::expect_input_errors_only([&] {
    synth::DesignConfig c;
    synth::apply_config_json(j, "fuzz", &c);
  });
}
