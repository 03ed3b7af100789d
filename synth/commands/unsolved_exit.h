#pragma once
// The command line's answer to a request with no solution.
#include <iosfwd>

#include "common/outcome.h"

namespace synth {

// Exit status of a run that produced no design (README.md: 0 done, 1 internal
// error, 2 bad input, 3 no solution).
constexpr int kUnsolvedExit = 3;

// "synth: infeasible: REASON" (or "solver failure", "bad input") on `err`;
// returns kUnsolvedExit.
int unsolved_exit(const Outcome& outcome, std::ostream& err);

}  // namespace synth
