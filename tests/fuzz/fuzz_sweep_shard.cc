// `synth sweep merge` shards: one document, or an array of documents (the
// shards of one merge).
#include <nlohmann/json.hpp>

#include "fuzz_common.h"
#include "synth/commands/sweep_command.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const std::optional<nlohmann::json> doc = synth::fuzz::json_document(data, size);
  if (!doc) return 0;
  const nlohmann::json& j = *doc;
  return synth::fuzz::expect_input_errors_only([&] { synth::merge_sweep_shards(synth::fuzz::shard_files(j)); });
}
