// A `synth timing` document (or design.json) as `synth cam` reads it, on to
// the displacement profile the cam is built for (both sources).
#include <nlohmann/json.hpp>

#include "fuzz_common.h"
#include "problems/timing/timing_json.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const std::optional<nlohmann::json> doc = synth::fuzz::json_document(data, size);
  if (!doc) return 0;
  const nlohmann::json& j = *doc;
  return synth::fuzz::expect_input_errors_only([&] {
    const synth::problems::TimingDocument t = synth::problems::timing_document_from_json(j, "fuzz");
    synth::problems::cam_profile(t, synth::problems::CamProfile::Source::kTiming);
    synth::problems::cam_profile(t, synth::problems::CamProfile::Source::kRefit);
  });
}
