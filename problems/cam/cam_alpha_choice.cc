#include "problems/cam/cam_alpha_choice.h"

#include <cmath>
#include <sstream>

#include "common/units.h"
#include "solvers/threshold_search.h"

namespace synth::problems {

AlphaChoice smallest_alpha_within(const CamSpec& spec, double max_pivot_distance, double upper, double step) {
  AlphaChoice choice;
  CamSpec screen = spec;
  screen.allow_undercut = true;
  screen.cross_check = false;
  screen.check_factor = 1;
  screen.samples = std::max(360, spec.samples / 5);
  CamSpec full = spec;
  full.cross_check = false;
  double last_size = NAN;
  auto fits = [&](const CamSpec& s, int k) {
    CamSpec at = s;
    at.alpha_max = k * step;
    const CamDesign d = design_cam(at);
    ++choice.designs;
    if (d.feasible()) last_size = d.pivot_distance;
    return d.feasible() && d.pivot_distance <= max_pivot_distance;
  };
  const int k_hi = static_cast<int>(std::floor(upper / step + 1e-9));
  // Below half the follower amplitude no cam exists at all.
  CamSpec probe = screen;
  probe.alpha_max = k_hi * step;
  const CamDesign top = design_cam(probe);
  ++choice.designs;
  const int k_lo = std::max(1, static_cast<int>(std::floor(top.half_amplitude / step)) + 1);
  auto fail = [&](const std::string& what, double smallest) {
    std::ostringstream m;
    m << "no alpha_max up to " << rad_to_deg(k_hi * step) << " deg gives a cam within the pivot distance bound "
      << max_pivot_distance << " m" << what;
    choice.outcome = std::isfinite(smallest) ? Outcome::missed("pivot_distance_m", smallest, max_pivot_distance, m.str())
                                             : Outcome::infeasible(m.str());
    return choice;
  };
  if (!top.feasible()) return fail(" (" + top.outcome.reason + ")", NAN);
  if (top.pivot_distance > max_pivot_distance) {
    std::ostringstream m;
    m << " (at " << rad_to_deg(k_hi * step) << " deg the smallest is " << top.pivot_distance << " m)";
    return fail(m.str(), top.pivot_distance);
  }
  const int k_screen = solvers::first_true(k_lo, k_hi - 1, [&](int k) { return fits(screen, k); });
  // The undercut condition can only make the cam larger: step up from the
  // screening answer only if the full problem misses the bound there.
  int k = k_screen;
  if (!fits(full, k)) k = solvers::first_true_near(k_screen + 1, k_hi, [&](int j) { return fits(full, j); });
  if (k > k_hi) {
    std::ostringstream m;
    m << " with a convex pitch radius of at least " << 1 + full.undercut_margin_ratio << " x the roller's (at "
      << rad_to_deg(k_hi * step) << " deg it is " << last_size << " m)";
    return fail(m.str(), last_size);
  }
  choice.outcome = Outcome::success();
  choice.alpha = k * step;
  return choice;
}

}  // namespace synth::problems
