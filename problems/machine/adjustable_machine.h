#pragma once
// One machine for several patient heights. The machine is one four-bar and
// one timing (the crank angle theta_i of every gait sample, hence one cam);
// each height has its own settings of the chosen adjustments:
//   hip:            the patient's hip relative to the machine (seat or
//                   harness height and fore-aft) = the crank pivot (x, y),
//                   the hip being the origin;
//   crank:          a slotted crank = the crank length;
//   coupler-point:  an adjustable coupler point = its distance and angle.
// Every other linkage parameter, and the theta_i, are shared by all heights.
// The problem is solved as one constrained problem over every height.
#include <string>
#include <vector>

#include "problems/linkage/linkage_evaluation.h"
#include "problems/linkage/path_synthesis_problem.h"
#include "solvers/constrained_lsq.h"

namespace synth::problems {

enum Adjustment : unsigned { kAdjustNone = 0, kAdjustHip = 1, kAdjustCrank = 2, kAdjustCouplerPoint = 4 };

// "none", or a comma list of hip, crank, coupler-point; InputError naming `option`.
unsigned parse_adjustments(const std::string& text, const std::string& option);
std::string adjustments_text(unsigned adjust);
// The linkage parameters set per height (FourBarParam indices).
std::vector<int> adjusted_parameters(unsigned adjust);

// The mean of the points: where the hip setting starts a new height from
// its neighbour's (moved by the shift of the targets' centroid).
geometry::Point2 centroid(const std::vector<geometry::Point2>& q);

struct AdjustableProblem {
  std::vector<double> heights;        // m
  std::vector<SynthesisSpec> specs;   // one per height, same number of targets
  unsigned adjust = kAdjustNone;
};

// The machine at every height with that height's settings applied: every
// state has the same theta, direction, branch and shared parameters.
using AdjustableMachine = std::vector<LinkageState>;

// Every height's shared parameters (those no adjustment sets) set to their
// mean over the heights: one machine, whatever a solve that stopped short
// left of the equalities tying them (exact when they are already equal).
void share_parameters(unsigned adjust, AdjustableMachine* machine);

struct AdjustableSolve {
  std::vector<LinkageEvaluation> evaluations;  // exact, per height
  int violations = 0;                          // over every height
  double objective = 0;                        // sum over heights of J_h / length_scale_h
  int rounds = 0;                              // solves accepted
  std::string status;                          // of the last accepted solve
  bool feasible() const { return violations == 0; }
};

// Solves for the shared parameters and every height's settings with the
// theta_i fixed (the machine's cam stays the one it has), with every
// single-height condition at every height as a constraint (Ipopt). The
// objective is the sum over heights of J_h / length_scale_h (J: the sum of
// distances, Eq. 2.16's square root per target; length_scale: the path's
// diagonal, proportional to the height), reached as `synth design` reaches
// J: from Eq. 2.16 summed over heights (each over its length_scale^2) by
// up to `options.sum_rounds` iteratively reweighted rounds. A round is kept only if
// it lowers the number of violated checks, or keeps it and lowers the
// objective, so a machine that is already the optimum comes back unchanged.
// `shape_frozen`: the shared parameters stay as they are (settings only).
constexpr int kSumRounds = 8;
struct AdjustableSolveOptions {
  int sum_rounds = kSumRounds;
  // Ipopt's per solve. A solve that stops at it is judged as it stands
  // (the family's probes stop early: a served interval converges in tens).
  int max_iterations = solvers::IpoptOptions{}.max_iterations;
};
AdjustableSolve solve_adjustable(const AdjustableProblem& p, bool shape_frozen, AdjustableMachine* machine,
                                 const AdjustableSolveOptions& options = {});

// The same by continuation from the heights lo..hi (indices), whose states
// `machine` holds (the others are placed from them): windows growing by
// doubling on both sides, each solved from the last, the heights new to a
// window placed from their nearest solved neighbour (a window short of the
// whole range only made feasible, by Eq. 2.16). A far height started
// from the nominal machine can lead the whole solve into a basin where
// every band is met with a poor path; growing the range keeps the machine
// in the nominal's.
AdjustableSolve solve_adjustable_from(const AdjustableProblem& p, size_t lo, size_t hi, bool shape_frozen,
                                      AdjustableMachine* machine, const AdjustableSolveOptions& options = {});

// The exact evaluation of the machine at every height, and the objective.
AdjustableSolve evaluate_adjustable(const AdjustableProblem& p, const AdjustableMachine& machine);

}  // namespace synth::problems
