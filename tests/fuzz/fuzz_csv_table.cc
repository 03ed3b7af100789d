#include "fuzz_common.h"
#include "synth/io/csv_table.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  return synth::fuzz::expect_input_errors_only([&] { synth::parse_csv_table(synth::fuzz::text(data, size), "fuzz"); });
}
