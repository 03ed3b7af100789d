#pragma once
// How much room one leg's machine takes: the bounding box, in the hip
// frame, of every moving part over the cycle, and the cam's size next to it.
#include "problems/machine/machine_layout.h"

namespace synth::problems {

struct MachineExtent {
  double x_min = 0, x_max = 0, y_min = 0, y_max = 0;  // m
  double cam_max_radius = 0;  // m: the largest radius of the cam profile about its centre
  double cam_swept_radius = 0;  // m: about the crank pivot, as the carrier turns the cam round it
  double width() const { return x_max - x_min; }
  double height() const { return y_max - y_min; }
};

// Both fixed pivots, the input shaft, and at `samples` crank angles over the
// turn the crank and rocker joints, the coupler point and the roller (a disc
// at the follower length along the crank; the arm runs from the pivot to
// it), and at `samples` gait times over the cycle the cam profile where the
// carrier has it; the gears' pitch circles as the rings they sweep about
// the crank pivot (the carrier turns once a cycle). The cam stays within
// cam_swept_radius of the crank pivot. False if the loop fails to close.
bool machine_extent(const MachineLayout& m, int samples, MachineExtent* out);

}  // namespace synth::problems
