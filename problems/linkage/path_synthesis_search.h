#pragma once
// Seeded multistart global search for the path synthesis problem: no atlas
// and no user guess. Stage 1 explores: random crank-rocker shapes, placed on
// the targets by ordered matching + similarity fit, then a local fit with
// the linkage and order constraints. Stage 2 refines the best distinct
// stage-1 designs, and their crank cognates, with every constraint.
#include <cstdint>
#include <functional>
#include <string>

#include "problems/linkage/linkage_evaluation.h"
#include "problems/linkage/path_synthesis_problem.h"
#include "solvers/constrained_lsq.h"

namespace synth::problems {

struct SearchOptions {
  uint64_t seed = 1;
  int starts = 100;        // stage-1 random starts
  int refine = 4;          // distinct stage-1 designs refined in stage 2
  solvers::Backend backend = solvers::Backend::kCeres;
  Objective objective = Objective::kDistance;
  std::function<void(const std::string&)> progress;  // stderr lines; may be empty
};

struct SearchResult {
  // Solved: `design` passes every check. Infeasible: none did; `design` is
  // the least infeasible, at its first violation (linkage_outcome).
  Outcome outcome = Outcome::infeasible("no design found");
  bool found() const { return outcome.solved(); }
  LinkageState design;         // the best feasible design, else the least infeasible
  LinkageEvaluation evaluation;
  std::string solver_status;   // of the local solve that produced `design`
  bool from_cognate = false;   // stage 2 started from a stage-1 design's crank cognate
  int starts = 0, local_solves = 0, feasible_designs = 0;
  // With a cam proxy: every design that met every condition, the proxy's
  // included, best first (`design` is the first); the exact cam stage
  // judges them in this order.
  std::vector<LinkageState> ranked;
  // Of each ranked design, which design of the search without the cam it
  // was walked from (0: that search's best): designs of one start are of
  // one basin, walked with the cam in either direction.
  std::vector<int> ranked_start;
  // With a cam proxy and no design: the nearest any walk came (its last
  // step that met every condition), for the message that names it.
  struct CamReach {
    bool any = false;
    double alpha_max = 0, max_pivot_distance = 0, max_prime_radius = 0;  // rad, m, m
    LinkageState design;  // the linkage of that step, for the exact stages to judge
  } cam_reach;
};

SearchResult synthesize_path(const SynthesisSpec& spec, const SearchOptions& options);

// Crank angles for a given linkage by ordered matching on its sampled curve.
// Returns false if no ordered assignment exists.
bool match_targets(const SynthesisSpec& spec, int samples, LinkageState* state);

// One local solve of the problem with the chosen backend.
solvers::SolveResult solve_local(const SynthesisSpec& spec, Objective objective, ConstraintSet constraints,
                                 solvers::Backend backend, LinkageState* state, int max_iterations = 200);

// Eq. 2.16 with weights w_i / d_i, d_i the distances of `ev` (floored at a
// twentieth of their mean so no weight runs away): at its fixed point its
// optimum is the sum of distances J's.
SynthesisSpec reweighted_for_sum(const SynthesisSpec& spec, const LinkageEvaluation& ev);

// The search polishes its designs for the sum objective this far.
constexpr int kSearchPolishRounds = 8;
constexpr double kSearchPolishGain = 1e-5;

// Lowers the sum of distances J of a feasible design by local solves with
// every constraint (iteratively reweighted Eq. 2.16), at most `rounds`,
// each kept only if the design stays feasible and J falls by more than
// `min_gain` (relative); `status` gets the last kept solve's. Returns
// whether J fell.
bool polish_sum_of_distances(const SynthesisSpec& spec, solvers::Backend backend, int rounds, double min_gain, LinkageState* state,
                             std::string* status = nullptr);

}  // namespace synth::problems
