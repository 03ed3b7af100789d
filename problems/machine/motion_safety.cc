#include "problems/machine/motion_safety.h"

#include <algorithm>
#include <cmath>

#include "common/units.h"
#include "geometry/leg.h"

namespace synth::problems {
namespace {

double reach_of_knee(const geometry::LegLengths& leg, double knee) {
  return std::sqrt(geometry::reach2_at_knee(leg, std::clamp(knee, 0.0, kPi)));
}

}  // namespace

MotionSafety motion_safety(const LegConditions& L, const geometry::FourBar& fb, const TimingDocument& t, int instants) {
  MotionSafety s;
  const double full = L.leg.thigh + L.leg.shank;
  s.reach = geometry::coupler_reach(fb, {0.0, 0.0});
  s.reach_margin = full - s.reach.farthest;
  const double c = geometry::knee_cosine(L.leg, s.reach.farthest, 0.0);
  s.knee_min = c > 1.0 ? std::nan("") : std::acos(std::max(-1.0, c));  // past full extension: no knee
  if (!geometry::transmission_range(fb, &s.transmission_min, &s.transmission_max)) {
    s.transmission_min = s.transmission_max = std::nan("");
  }

  const CrankOfTime crank = [&t](double x) { return t.theta_ref + t.direction * deg_to_rad(t.timing(x)); };
  s.bands = motion_bands(L, fb, crank, instants);
  const MotionBands& bands = s.bands;
  for (size_t k = 0; k < bands.ankle.size(); ++k) {
    const geometry::Point2& p = bands.ankle[k];
    s.reach_margin_at.push_back(full - std::hypot(p.x, p.y));
    const BandEdges b = band_edges_at(L, bands.x_deg[k]);
    s.annuli.push_back({p, reach_of_knee(L.leg, b.knee_hi), reach_of_knee(L.leg, std::max(0.0, b.knee_lo)), bands.x_deg[k]});
  }
  return s;
}

}  // namespace synth::problems
