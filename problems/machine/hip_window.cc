#include "problems/machine/hip_window.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace synth::problems {
namespace {

constexpr double kBoundaryTol = 1e-7;  // m: a ray stops this close to the boundary
constexpr int kMaxSteps = 500;  // a ray grazing a boundary creeps; it stops there

struct Slack {
  double value = std::numeric_limits<double>::infinity();
  bool outer = false;  // the r_hi side
  size_t instant = 0;
};

Slack slack_at(const std::vector<LegAnnulus>& path, geometry::Point2 h) {
  Slack s;
  for (size_t k = 0; k < path.size(); ++k) {
    const double r = std::hypot(path[k].ankle.x - h.x, path[k].ankle.y - h.y);
    if (path[k].r_hi - r < s.value) s = {path[k].r_hi - r, true, k};
    if (r - path[k].r_lo < s.value) s = {r - path[k].r_lo, false, k};
  }
  return s;
}

WindowSide side_of(const std::vector<LegAnnulus>& path, const Slack& s, double extent, double full) {
  WindowSide w;
  w.extent = extent;
  const LegAnnulus& a = path[s.instant];
  w.bound = !s.outer ? "knee band upper edge" : a.r_hi >= full ? "full reach" : "knee band lower edge";
  w.x_deg = a.x_deg;
  return w;
}

}  // namespace

HipWindow hip_window(const std::vector<LegAnnulus>& path, int rays, double reach_limit) {
  HipWindow w;
  if (path.empty()) return w;
  double full = 0;
  for (const LegAnnulus& a : path) full = std::max(full, a.r_hi);
  const Slack at0 = slack_at(path, {0.0, 0.0});
  w.slack_at_design = at0.value;
  w.contains_design = at0.value >= 0;
  for (int k = 0; k < rays; ++k) {
    const double angle = 2.0 * M_PI * k / rays;
    const double ux = std::cos(angle), uy = std::sin(angle);
    w.ray_angle.push_back(angle);
    if (!w.contains_design) {
      w.rays.push_back(side_of(path, at0, 0.0, full));
      continue;
    }
    // The slack falls by at most the step: a step of the slack keeps inside.
    double t = 0;
    Slack s = at0;
    for (int step = 0; step < kMaxSteps && s.value > kBoundaryTol && t < reach_limit; ++step) {
      t = std::min(reach_limit, t + s.value);
      s = slack_at(path, {t * ux, t * uy});
    }
    WindowSide side = side_of(path, s, t, full);
    if (t >= reach_limit && s.value > kBoundaryTol) side.bound = "none";
    w.rays.push_back(side);
  }
  const auto along = [&](double angle) {
    const int k = static_cast<int>(std::lround(angle / (2.0 * M_PI) * rays)) % rays;
    return w.rays[static_cast<size_t>(k)];
  };
  w.forward = along(0.0);
  w.up = along(M_PI / 2);
  w.back = along(M_PI);
  w.down = along(3 * M_PI / 2);
  // A square of half-width s meets the ray at s / max(|ux|, |uy|).
  w.box_half_width = std::numeric_limits<double>::infinity();
  for (size_t k = 0; k < w.rays.size(); ++k) {
    const double c = std::max(std::abs(std::cos(w.ray_angle[k])), std::abs(std::sin(w.ray_angle[k])));
    w.box_half_width = std::min(w.box_half_width, w.rays[k].extent * c);
  }
  return w;
}

}  // namespace synth::problems
