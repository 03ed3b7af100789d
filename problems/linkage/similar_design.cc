#include "problems/linkage/similar_design.h"

#include <cmath>

#include "geometry/fourbar.h"

namespace synth::problems {
namespace {

bool near(double scaled, double value, double tol) {
  if (std::isinf(scaled) || std::isinf(value)) return scaled == value;
  return std::abs(scaled - value) <= tol;
}

bool same_cam(const CamProxy& a, const CamProxy& b) {
  const bool shaft = (std::isnan(a.min_shaft_clearance) && std::isnan(b.min_shaft_clearance)) ||
                     a.min_shaft_clearance == b.min_shaft_clearance;
  const bool interpolation = (!a.interpolation && !b.interpolation) ||
                             (a.interpolation && b.interpolation && a.interpolation->samples == b.interpolation->samples &&
                              a.interpolation->harmonics == b.interpolation->harmonics &&
                              a.interpolation->points == b.interpolation->points);
  return shaft && interpolation && a.alpha_max == b.alpha_max && a.cam_direction == b.cam_direction &&
         a.follower_length == b.follower_length && a.roller_ratio == b.roller_ratio &&
         a.undercut_margin_ratio == b.undercut_margin_ratio && a.max_pivot_distance == b.max_pivot_distance &&
         a.max_prime_radius == b.max_prime_radius && a.shaft_radius == b.shaft_radius &&
         a.full_follower_state == b.full_follower_state;
}

bool same_leg_bands(const LegConditions& a, const LegConditions& b) {
  return a.hip_mean == b.hip_mean && a.hip_sd == b.hip_sd && a.knee_mean == b.knee_mean && a.knee_sd == b.knee_sd &&
         a.band_sd == b.band_sd && a.knee_min == b.knee_min;
}

// The reach margin is a length: a scaled problem scales it too.
bool scaled_reach_margin(const LegConditions& a, const LegConditions& b, double factor, double tol) {
  return std::abs(factor * a.reach_margin - b.reach_margin) <= tol;
}

}  // namespace

bool is_scaled_problem(const SynthesisSpec& anchor, const SynthesisSpec& spec, double factor, double rel_tol) {
  if (!(factor > 0) || anchor.targets.size() != spec.targets.size() || anchor.closed != spec.closed ||
      anchor.weights != spec.weights || anchor.min_transmission != spec.min_transmission ||
      anchor.min_crank_step != spec.min_crank_step || anchor.max_lag_range != spec.max_lag_range ||
      anchor.leg.has_value() != spec.leg.has_value() || anchor.cam.has_value() != spec.cam.has_value()) {
    return false;
  }
  if (anchor.leg && !same_leg_bands(*anchor.leg, *spec.leg)) return false;
  if (anchor.leg && !scaled_reach_margin(*anchor.leg, *spec.leg, factor, rel_tol * spec.length_scale)) return false;
  if (std::abs(factor * anchor.reach_tolerance - spec.reach_tolerance) > rel_tol * spec.length_scale) return false;
  if (anchor.cam && !same_cam(*anchor.cam, *spec.cam)) return false;
  const double tol = rel_tol * spec.length_scale;
  for (size_t i = 0; i < spec.targets.size(); ++i) {
    if (!near(factor * anchor.targets[i].x, spec.targets[i].x, tol) || !near(factor * anchor.targets[i].y, spec.targets[i].y, tol)) {
      return false;
    }
  }
  const PivotRegion& a = anchor.region;
  const PivotRegion& r = spec.region;
  return near(factor * anchor.length_scale, spec.length_scale, tol) && near(factor * anchor.min_link, spec.min_link, tol) &&
         near(factor * anchor.max_link, spec.max_link, tol) &&
         near(factor * anchor.max_pivot_radius, spec.max_pivot_radius, tol) &&
         near(factor * anchor.size_center.x, spec.size_center.x, tol) &&
         near(factor * anchor.size_center.y, spec.size_center.y, tol) && near(factor * a.x_min, r.x_min, tol) &&
         near(factor * a.x_max, r.x_max, tol) && near(factor * a.y_min, r.y_min, tol) && near(factor * a.y_max, r.y_max, tol);
}

LinkageState scaled_design(const LinkageState& state, double factor) {
  LinkageState out = state;
  out.linkage = geometry::transformed(state.linkage, factor, 0.0);
  return out;
}

}  // namespace synth::problems
