#include "problems/cam/cam_figures.h"

#include <algorithm>
#include <cmath>

#include "common/units.h"
#include "problems/cam/cam_peaks.h"

namespace synth::problems {
namespace {

using geometry::FollowerState;
using geometry::Point2;

double wrap_deg(double rad) {
  double d = std::fmod(rad_to_deg(rad), 360.0);
  return d < 0 ? d + 360.0 : d;
}

// Refinement may add near-duplicates: one entry per kind within 0.5 deg.
std::vector<CamActive> one_per_place(const std::vector<CamActive>& active) {
  std::vector<CamActive> unique;
  for (const CamActive& a : active) {
    const bool seen = std::any_of(unique.begin(), unique.end(), [&](const CamActive& u) {
      return u.kind == a.kind && std::abs(std::remainder(u.cam_deg - a.cam_deg, 360.0)) < 0.5;
    });
    if (!seen) unique.push_back(a);
  }
  return unique;
}

}  // namespace

void measure_cam(const UnitCamProblem& p, const CamProfile& follower, const CamSamples& fine, Point2 c, double L,
                 int crank_direction, CamDesign* d) {
  const geometry::CamSetup cam = p.cam(c);
  const double rr = p.roller_ratio;
  d->center_design = {c.x * L, c.y * L};
  d->center = to_physical(d->center_design, crank_direction);
  d->pivot_distance = std::hypot(c.x, c.y) * L;
  d->prime_radius = std::hypot(c.x - p.b0.x, c.y - p.b0.y) * L;
  d->base_radius = d->prime_radius - rr * L;
  d->min_pitch_radius = d->min_profile_radius = INFINITY;
  d->max_profile_radius = 0;
  d->max_pressure_angle = 0;
  d->min_convex_pitch_rho = INFINITY;
  for (size_t i = 0; i < fine.state.size(); ++i) {
    const FollowerState& s = fine.state[i];
    const double a = std::abs(geometry::pressure_angle(cam, s));
    if (a > d->max_pressure_angle) {
      d->max_pressure_angle = a;
      d->max_pressure_at_deg = wrap_deg(fine.theta[i]);
    }
    const Point2 pitch = geometry::pitch_point(cam, fine.theta[i], s);
    const Point2 q = geometry::profile_point(cam, fine.theta[i], s);
    d->min_pitch_radius = std::min(d->min_pitch_radius, std::hypot(pitch.x, pitch.y) * L);
    d->min_profile_radius = std::min(d->min_profile_radius, std::hypot(q.x, q.y) * L);
    d->max_profile_radius = std::max(d->max_profile_radius, std::hypot(q.x, q.y) * L);
    const double rho = geometry::pitch_radius(cam, s);
    if (rho >= 0 && rho < d->min_convex_pitch_rho) {  // convex, or where the pitch curve stops
      d->min_convex_pitch_rho = rho;
      d->min_convex_pitch_at_deg = wrap_deg(fine.theta[i]);
    }
  }
  for (const CamPeak& k : pressure_peaks(cam, follower, fine)) {
    if (k.value > d->max_pressure_angle) {
      d->max_pressure_angle = k.value;
      d->max_pressure_at_deg = wrap_deg(k.theta);
    }
  }
  for (const CamPeak& k : curvature_peaks(cam, follower, fine)) {
    if (k.value > 0 && 1 / k.value < d->min_convex_pitch_rho) {
      d->min_convex_pitch_rho = 1 / k.value;
      d->min_convex_pitch_at_deg = wrap_deg(k.theta);
    }
  }
  d->min_convex_profile_rho = d->min_convex_pitch_rho - rr;
  d->undercut = d->min_convex_pitch_rho <= rr;
  d->positive_base = d->base_radius > 0;
  d->min_convex_pitch_rho *= L;
  d->min_convex_profile_rho *= L;
  d->max_pressure_angle = std::min(d->max_pressure_angle, kPi);
}

std::vector<CamActive> binding_constraints(const UnitCamProblem& p, const geometry::PermissibleRegion& region,
                                           bool same_problem, const CamSamples& pressure, const CamSamples& curvature,
                                           Point2 c) {
  const auto pressure_kind = [](const FollowerState& s) { return s.dpsi >= 0 ? "pressure_rise" : "pressure_return"; };
  std::vector<CamActive> active;
  if (same_problem) {
    for (const geometry::RegionLine& t : region.closest.active) {
      if (t.sample < 0) {
        active.push_back({"clip_box", 0.0});
      } else {
        const size_t i = static_cast<size_t>(t.sample);
        active.push_back({pressure_kind(pressure.state[i]), wrap_deg(pressure.theta[i])});
      }
    }
    return one_per_place(active);
  }
  const geometry::CamSetup cam = p.cam(c);
  for (size_t i = 0; i < pressure.state.size(); ++i) {
    if (std::abs(std::abs(geometry::pressure_angle(cam, pressure.state[i])) - p.alpha_max) < 1e-7) {
      active.push_back({pressure_kind(pressure.state[i]), wrap_deg(pressure.theta[i])});
    }
  }
  for (size_t i = 0; i < curvature.state.size(); ++i) {
    if (std::abs(geometry::pitch_curvature(cam, curvature.state[i]) - p.kappa_max) < 1e-6 * p.kappa_max) {
      active.push_back({"undercut", wrap_deg(curvature.theta[i])});
    }
  }
  return one_per_place(active);
}

void draw_cam(const UnitCamProblem& p, const CamSamples& samples, Point2 c, double L, int crank_direction, CamDesign* d) {
  for (const FollowerState& s : samples.state) {
    if (std::abs(s.dpsi) < 1e-6) continue;
    const int sign = p.sigma * s.dpsi > 0 ? 1 : -1;
    const Point2 e = geometry::pressure_envelope(1.0, p.sigma, p.alpha_max, sign, s);
    if (!(std::abs(e.x) < p.box && std::abs(e.y) < p.box)) continue;
    (s.dpsi > 0 ? d->rise_envelope : d->return_envelope).push_back({e.x * L, e.y * L});
  }
  const geometry::CamSetup cam = p.cam(c);
  for (size_t i = 0; i < samples.state.size(); ++i) {
    const Point2 pitch = geometry::pitch_point(cam, samples.theta[i], samples.state[i]);
    const Point2 q = geometry::profile_point(cam, samples.theta[i], samples.state[i]);
    d->pitch_curve.push_back(to_physical({pitch.x * L, pitch.y * L}, crank_direction));
    d->profile.push_back(to_physical({q.x * L, q.y * L}, crank_direction));
  }
}

}  // namespace synth::problems
