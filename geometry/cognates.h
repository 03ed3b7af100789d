#pragma once
// Roberts-Chebyshev cognates: the two other four-bars that trace the same
// coupler curve. With z = (P - B) / (C - B) (complex), the third fixed pivot
// is O = A + z (D - A).
//  - The crank cognate pivots at O and D; its input link OH turns with the
//    original crank (same angular speed, constant phase offset), so it is
//    driven exactly like the original and keeps the design's timing.
//  - The coupler cognate pivots at A and O; its input link AE turns with the
//    original coupler, so for a crank-rocker it oscillates.
#include "geometry/fourbar.h"

namespace synth::geometry {

struct Cognate {
  FourBar linkage;
  // Input angle of the cognate = original crank angle + phase (crank cognate),
  // or = original coupler angle + phase (coupler cognate).
  double phase = 0.0;
  bool follows_crank = false;  // true for the crank cognate
};

struct CognatePair {
  Cognate crank_cognate;    // pivots O, D
  Cognate coupler_cognate;  // pivots A, O
};

// Builds both cognates. theta_ref is a crank angle at which the original
// closes; it is used to pick each cognate's assembly branch.
CognatePair roberts_cognates(const FourBar& fb, double theta_ref);

// Input angle of a cognate when the original is at crank angle theta.
// Returns false where the original does not close.
bool cognate_input_angle(const FourBar& original, const Cognate& cognate, double theta, double* input);

}  // namespace synth::geometry
