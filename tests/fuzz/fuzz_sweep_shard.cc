// `synth sweep merge` shards: one document, or an array of documents (the
// shards of one merge).
#include <nlohmann/json.hpp>

#include "fuzz_common.h"
#include "synth/commands/sweep_command.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const nlohmann::json j = nlohmann::json::parse(synth::fuzz::text(data, size), nullptr, false);
  if (j.is_discarded()) return 0;
  return synth::fuzz::expect_input_errors_only([&] { synth::merge_sweep_shards(synth::fuzz::shard_files(j)); });
}
