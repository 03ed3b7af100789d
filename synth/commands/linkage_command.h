#pragma once
// `synth linkage`: the linkage stage on the command line's options, its
// document written and its design printed.
#include <iosfwd>
#include <string>

#include "trainer/linkage_stage.h"

namespace synth {

struct LinkageCommandOptions : LinkageStageOptions {
  std::string output_file;
  bool json_stdout = false;
};

// Returns the process exit status: 0 design found, 3 no design meets every
// condition (the closest is still reported). Throws InputError on bad input.
int run_linkage(const LinkageCommandOptions& o, std::ostream& out, std::ostream& err);

}  // namespace synth
