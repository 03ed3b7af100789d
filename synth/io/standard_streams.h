#pragma once
// What synth writes to stdout is output like any file: its loss is an
// error, never a silent exit 0.
#include <string>

namespace synth {

// At start: a closed stdin, stdout or stderr is held by a placeholder that
// refuses writes, so that no file the command opens later takes its
// number (a closed stdout must not turn an output file into stdout).
// SIGXFSZ (ulimit -f) is ignored, so an oversized write fails as a write
// and its temporary is removed.
void guard_standard_streams();

// At the end: everything written to stdout flushed; "" if it all got
// there, else why not (a closed stdout, a full device).
std::string stdout_failure();

}  // namespace synth
