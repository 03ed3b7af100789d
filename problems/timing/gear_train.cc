#include "problems/timing/gear_train.h"

#include <cmath>

namespace synth::problems {

std::vector<GearOption> gear_options(int crank_direction) {
  std::vector<GearOption> out;
  const double carrier = crank_direction >= 0 ? 1.0 : -1.0;  // Eq. 3.26, in the crank's direction
  const double sun = 0.0;
  for (int rel : {1, -1}) {
    GearOption g;
    g.cam_relative = rel;
    g.carrier_speed = carrier;
    g.cam_speed = rel + carrier;                             // Eq. 3.27 (Eq. 3.28: 2 or 0)
    g.ns_over_np = (g.cam_speed - carrier) / (sun - carrier);  // Eq. 3.29
    const bool same_way = g.ns_over_np > 0;
    g.idlers = same_way ? "odd (1 idler)" : "even (0: sun and planet in direct mesh)";
    g.pulleys_possible = same_way;  // Eq. 3.30: R_S / R_P > 0
    out.push_back(g);
  }
  return out;
}

std::vector<GearPitch> gear_layout(const GearOption& g, double pivot_distance) {
  const double ratio = std::abs(g.ns_over_np);  // r_sun / r_planet
  if (g.ns_over_np < 0) {
    // sun + planet = the pivot distance
    const double planet = pivot_distance / (ratio + 1);
    return {{"sun", 0.0, ratio * planet}, {"planet", pivot_distance, planet}};
  }
  // sun + 2 idler + planet, the idler as large as the planet
  const double planet = pivot_distance / (ratio + 3);
  return {{"sun", 0.0, ratio * planet}, {"idler", (ratio + 1) * planet, planet}, {"planet", pivot_distance, planet}};
}

}  // namespace synth::problems
