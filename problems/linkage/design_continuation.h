#pragma once
// Continuation between synthesis problems: a design of one problem is
// carried to another along a path of problems between them, spec_at(t)
// for t from 0 to 1, each step a local solve with every constraint from
// the last step's design, judged feasible by the step's own problem; a
// step that misses is halved. The search walks its designs to tight limits
// and to the cam this way; sweeps carry a design across leg proportions.
#include <functional>
#include <string>

#include "problems/linkage/path_synthesis_problem.h"
#include "solvers/constrained_lsq.h"

namespace synth::problems {

struct ContinuationOptions {
  int steps = 1;             // equal steps in t to begin with
  int max_halvings = 0;      // a missed step is halved, at most this often in all
  int rescreens = 0;         // a step that converged but missed is solved again from its result, at most this often in all
  solvers::Backend backend = solvers::Backend::kIpopt;
  int max_iterations = 200;  // per solve, in solve_local's unit
  // Every step solves Eq. 2.16 reweighted by the last step's design's
  // distances in its own problem (reweighted_for_sum): a design at J's
  // optimum stays near it.
  bool towards_sum = false;
  // Called after every step that met its problem, with the step's t.
  std::function<void(double t, const SynthesisSpec&, const LinkageState&)> on_step;
};

// Walks `state` from spec_at(0) to spec_at(1). True when every step met its
// problem (`state` then meets spec_at(1)); `status` gets the last kept
// solve's. On false `state` is the last step's design that met its problem.
bool continue_design(const std::function<SynthesisSpec(double t)>& spec_at, const ContinuationOptions& options,
                     LinkageState* state, std::string* status = nullptr);

}  // namespace synth::problems
