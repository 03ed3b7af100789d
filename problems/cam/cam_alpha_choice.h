#pragma once
// The pressure-angle limit as a result rather than an input: the smallest
// alpha_max whose cam fits a size bound (the trade of cam size against
// maximum pressure angle, dissertation Table 3.6, turned round).
#include "common/outcome.h"
#include "problems/cam/cam_design.h"

namespace synth::problems {

struct AlphaChoice {
  // Infeasible: no alpha_max up to the upper limit fits the size bound
  // (check pivot_distance_m: the smallest cam at the upper limit, when one
  // exists, and the bound).
  Outcome outcome = Outcome::solver_failure("not searched");
  double alpha = 0;           // rad, on the grid, when solved
  int designs = 0;            // cams designed by the search
};

// Smallest alpha_max on the grid k * step (k integer) in (half the follower
// amplitude, upper] for which design_cam(spec with that alpha_max) is
// feasible with its pivot distance at most max_pivot_distance (m). The
// screening bisection runs on the pressure-only problem (whose cam is never
// larger), then the full spec confirms, stepping up if the undercut
// condition makes the cam larger. Cam size falls as alpha_max rises (the
// region only grows), which is what makes bisection valid.
AlphaChoice smallest_alpha_within(const CamSpec& spec, double max_pivot_distance, double upper, double step);

}  // namespace synth::problems
