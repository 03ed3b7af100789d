#include "synth/commands/unsolved_exit.h"

#include <ostream>

namespace synth {

int unsolved_exit(const Outcome& outcome, std::ostream& err) {
  err << "synth: " << to_string(outcome.status) << ": " << outcome.reason << "\n";
  return kUnsolvedExit;
}

}  // namespace synth
