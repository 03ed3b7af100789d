#include "problems/linkage/design_continuation.h"

#include <algorithm>
#include <optional>
#include <utility>

#include "problems/linkage/linkage_evaluation.h"
#include "problems/linkage/path_synthesis_search.h"

namespace synth::problems {

bool continue_design(const std::function<SynthesisSpec(double t)>& spec_at, const ContinuationOptions& options,
                     LinkageState* state, std::string* status) {
  double t = 0, step = 1.0 / std::max(1, options.steps);
  int halvings = 0, rescreens = 0;
  // The distances that weight a step's targets are the design's own, in the
  // problem it was solved for (against the next problem's targets they
  // would measure how far the targets moved).
  std::optional<LinkageEvaluation> own;
  if (options.towards_sum) own = evaluate_linkage(spec_at(0.0), *state);
  while (t < 1.0 - 1e-12) {
    const double next_t = t + step > 1.0 - 1e-12 ? 1.0 : t + step;  // the last step is spec_at(1) itself
    const SynthesisSpec s = spec_at(next_t);
    const SynthesisSpec solved = own ? reweighted_for_sum(s, *own) : s;
    LinkageState next = *state;
    const solvers::SolveResult sr = solve_local(solved, Objective::kDistance, ConstraintSet::kAll, options.backend, &next, options.max_iterations);
    std::string last = sr.status;
    LinkageEvaluation ev = evaluate_linkage(s, next);
    // The points that carry conditions were chosen at the step's start: a
    // step that converges and misses is solved again from its result, whose
    // near-active points are chosen anew (one that did not converge,
    // infeasible or out of iterations, is halved instead).
    if (!ev.feasible() && sr.converged && rescreens < options.rescreens) {
      ++rescreens;
      last = solve_local(solved, Objective::kDistance, ConstraintSet::kAll, options.backend, &next, options.max_iterations).status;
      ev = evaluate_linkage(s, next);
    }
    if (ev.feasible()) {
      *state = next;
      if (own) own = std::move(ev);
      if (status) *status = last;
      t = next_t;
      if (options.on_step) options.on_step(t, s, *state);
      continue;
    }
    if (++halvings > options.max_halvings) return false;
    step *= 0.5;
  }
  return true;
}

}  // namespace synth::problems
