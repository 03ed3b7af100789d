#include "fuzz_common.h"
#include "problems/gait/gait_data.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  return synth::fuzz::expect_input_errors_only([&] { synth::problems::parse_gait_json(synth::fuzz::text(data, size), "fuzz"); });
}
