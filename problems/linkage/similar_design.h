#pragma once
// Similar synthesis problems (sweeps over patient height): with the leg's
// proportions fixed, the ankle path at one height is the path at another
// scaled about the hip, every bound of the linkage problem scales with it
// and every other condition is an angle or lies in the cam's own plane, so
// the best linkage is the other height's scaled, with the same crank angles
// (and so the same timing and cam).
#include "problems/linkage/path_synthesis_problem.h"

namespace synth::problems {

// Whether `spec` is `anchor` scaled by `factor` about the origin: targets,
// link and pivot bounds, size centre, pivot region and length scale scaled
// (to the relative tolerance `rel_tol`, in units of the path's size), and
// everything else (weights, leg bands and margins, transmission, crank
// step, lag limit, cam proxy) the same.
bool is_scaled_problem(const SynthesisSpec& anchor, const SynthesisSpec& spec, double factor, double rel_tol = 1e-9);

// The design scaled by `factor` about the origin: lengths and pivots
// scaled; angles, crank angles, direction, lag bounds and the cam proxy's
// state (in units of the follower length) unchanged.
LinkageState scaled_design(const LinkageState& state, double factor);

}  // namespace synth::problems
