#pragma once
// `synth timing`: a linkage file in, the timing stage's document out and printed.
#include <iosfwd>
#include <string>

#include "trainer/timing_stage.h"

namespace synth {

struct TimingCommandOptions : TimingStageOptions {
  std::string output_file;
  bool json_stdout = false;
};

// Returns the exit status (0, or 3 when no timing exists: unsolved_exit). Throws InputError.
int run_timing(const TimingCommandOptions& o, std::ostream& out, std::ostream& err);

}  // namespace synth
