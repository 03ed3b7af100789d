#include "problems/gait/ankle_trajectory.h"

#include <stdexcept>

#include "common/units.h"

namespace synth::problems {

geometry::LegLengths leg_from_height(double height_m) {
  return {kThighOverHeight * height_m, kShankOverHeight * height_m};
}

double height_from_leg(const geometry::LegLengths& leg) { return (leg.thigh + leg.shank) / (kThighOverHeight + kShankOverHeight); }

AnklePath ankle_path(const GaitTable& table, const geometry::LegLengths& leg) {
  if (!table.closed) throw std::logic_error("ankle_path needs a closed gait table");
  AnklePath out;
  out.leg = leg;
  const size_t n = table.samples() - 1;
  for (size_t i = 0; i < n; ++i) {
    GaitSample s;
    s.hip_mean = deg_to_rad(table.hip.mean_deg[i]);
    s.hip_sd = deg_to_rad(table.hip.sd_deg[i]);
    s.knee_mean = deg_to_rad(table.knee.mean_deg[i]);
    s.knee_sd = deg_to_rad(table.knee.sd_deg[i]);
    geometry::leg_forward(leg, s.hip_mean, s.knee_mean, &s.ankle.x, &s.ankle.y);
    out.samples.push_back(s);
  }
  return out;
}

}  // namespace synth::problems
