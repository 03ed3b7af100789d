#pragma once
// Planetary train that turns the cam once per cycle relative to the carrier
// (dissertation §3.5.2, Eq. 3.26 to Eq. 3.30, Table 3.4). The carrier turns with
// the crank pivot at unit speed in the crank's direction; the sun is fixed.
// Speeds are in carrier turns per cycle, + CCW.
#include <string>
#include <vector>

namespace synth::problems {

struct GearOption {
  int cam_relative = 1;        // cam rotation relative to the carrier: +1 CCW, -1 CW
  double carrier_speed = 1.0;  // omega_C
  double cam_speed = 0.0;      // omega_P = omega_cam, absolute (Eq. 3.27)
  double ns_over_np = 0.0;     // (omega_P - omega_C) / (omega_S - omega_C), Eq. 3.29
  // Sun and planet turn the same way relative to the carrier iff the ratio
  // is positive: an odd number of idlers between them (external gears) or
  // an open belt; negative: direct mesh or an even number of idlers.
  std::string idlers;
  bool pulleys_possible = false;  // open belt and pulleys (Eq. 3.30, same direction only)
};

// Both cam directions for a crank turning in `crank_direction` (+1 CCW, -1 CW).
std::vector<GearOption> gear_options(int crank_direction);

// One gear's pitch circle, its centre on the carrier line at `from_pivot`
// from the crank pivot (the carrier's axis) towards the cam centre.
struct GearPitch {
  std::string name;  // "sun" (fixed, on the input shaft), "idler", "planet" (carries the cam)
  double from_pivot = 0;    // m
  double pitch_radius = 0;  // m
};

// A layout of the train on a carrier with the cam centre at
// `pivot_distance` from the crank pivot: sun and planet with radii in the
// ratio |N_S/N_P|, in direct mesh, or with one idler (as large as the
// planet) between them, every centre on the carrier line; neighbours touch.
std::vector<GearPitch> gear_layout(const GearOption& g, double pivot_distance);

}  // namespace synth::problems
