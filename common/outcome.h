#pragma once
// What a solve, a search or a design came to: the one result vocabulary of
// solvers/, problems/ and trainer/. Outcomes are values; only bad input
// that a caller must fix before anything runs is thrown (InputError).
#include <limits>
#include <string>
#include <utility>

#include "common/input_error.h"

namespace synth {

enum class Status {
  kSolved,         // a result meeting every condition asked for
  kInfeasible,     // well posed, but a bound cannot be met (which, and by how much: Outcome)
  kBadInput,       // one case of a batch whose own input is refused (the batch goes on)
  kSolverFailure,  // the solver stopped without an answer either way
};

inline const char* to_string(Status s) {
  switch (s) {
    case Status::kSolved: return "solved";
    case Status::kInfeasible: return "infeasible";
    case Status::kBadInput: return "bad input";
    case Status::kSolverFailure: return "solver failure";
  }
  return "?";
}

struct Outcome {
  Status status = Status::kSolved;
  std::string reason;  // unless solved: in words, naming the bound missed
  // Infeasible at a named check: its name, the value reached and the bound
  // it missed, in the check's own units (a design check's name carries
  // them, as in design.json: pivot_distance_m; a linkage Violation's and
  // a solve's max_violation are SI). Empty and NaN otherwise.
  std::string check;
  double value = std::numeric_limits<double>::quiet_NaN();
  double bound = std::numeric_limits<double>::quiet_NaN();

  bool solved() const { return status == Status::kSolved; }

  static Outcome success() { return {}; }
  static Outcome infeasible(std::string why) { return of(Status::kInfeasible, std::move(why)); }
  static Outcome missed(std::string check, double value, double bound, std::string why) {
    Outcome o = of(Status::kInfeasible, std::move(why));
    o.check = std::move(check);
    o.value = value;
    o.bound = bound;
    return o;
  }
  static Outcome bad_input(std::string why) { return of(Status::kBadInput, std::move(why)); }
  static Outcome solver_failure(std::string why) { return of(Status::kSolverFailure, std::move(why)); }

  // The same outcome with `context: ` before its reason (a stage's name).
  Outcome within(const std::string& context) const {
    Outcome o = *this;
    if (!solved()) o.reason = context + ": " + o.reason;
    return o;
  }

 private:
  static Outcome of(Status status, std::string why) {
    Outcome o;
    o.status = status;
    o.reason = std::move(why);
    return o;
  }
};

// Runs `body`; an InfeasibleError from inside it is the outcome.
template <typename Body>
Outcome outcome_of(Body&& body) {
  try {
    body();
  } catch (const InfeasibleError& e) {
    return Outcome::infeasible(e.what());
  }
  return Outcome::success();
}

}  // namespace synth
