#include "fuzz_common.h"
#include "synth/commands/patients_file.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  return synth::fuzz::expect_input_errors_only([&] { synth::parse_patients_csv(synth::fuzz::text(data, size), "fuzz"); });
}
