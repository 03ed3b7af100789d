// `synth sweep merge` shards: one document, or an array of documents (the
// shards of one merge).
#include <nlohmann/json.hpp>

#include "fuzz_common.h"
#include "synth/sweep_command.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const nlohmann::json j = nlohmann::json::parse(synth::fuzz::text(data, size), nullptr, false);
  if (j.is_discarded()) return 0;
  std::vector<std::pair<std::string, nlohmann::json>> shards;
  if (j.is_array() && !j.empty() && j.size() <= 16) {
    for (size_t i = 0; i < j.size(); ++i) shards.emplace_back("fuzz" + std::to_string(i), j[i]);
  } else {
    shards.emplace_back("fuzz", j);
  }
  return synth::fuzz::expect_input_errors_only([&] { synth::merge_sweep_shards(shards); });
}
