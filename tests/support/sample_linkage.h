#pragma once
// A crank-rocker near the shipped H = 1.75 m design, for geometry tests.
#include "common/units.h"
#include "geometry/fourbar.h"

namespace synth::geometry {

inline FourBar sample_linkage() {
  FourBar fb;
  fb.p = {0.25, -0.22, 0.12, 0.22, 0.30, 0.33, deg_to_rad(140.0), 0.69, deg_to_rad(42.0)};
  fb.branch = 1;
  return fb;
}

}  // namespace synth::geometry
