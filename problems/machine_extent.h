#pragma once
// How much room one leg's mechanism takes: the bounding box, in the hip
// frame, of every moving part over the cycle, and the cam's size next to it.
#include "geometry/fourbar.h"

namespace synth::problems {

struct MachineExtent {
  double x_min = 0, x_max = 0, y_min = 0, y_max = 0;  // m
  double cam_max_radius = 0;  // m: the largest radius of the cam profile about its centre
  double cam_swept_radius = 0;  // m: about the crank pivot, as the carrier turns the cam round it
  double width() const { return x_max - x_min; }
  double height() const { return y_max - y_min; }
};

// Both fixed pivots, the crank and rocker joints and the coupler point at
// `samples` crank angles over the turn, and the disc the cam sweeps: the
// carrier turns about the crank pivot with the cam centre at
// cam_pivot_distance from it, so the cam stays within cam_pivot_distance +
// cam_max_radius of the crank pivot. False if the loop fails to close.
bool machine_extent(const geometry::FourBar& fb, double cam_pivot_distance, double cam_max_radius, int samples,
                    MachineExtent* out);

}  // namespace synth::problems
