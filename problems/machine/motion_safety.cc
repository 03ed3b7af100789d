#include "problems/machine/motion_safety.h"

#include <boost/math/tools/minima.hpp>

#include <algorithm>
#include <cmath>
#include <limits>

#include "common/units.h"
#include "geometry/leg.h"

namespace synth::problems {
namespace {

constexpr int kBrentBits = 40;
// The margins of an instant whose ankle the leg cannot reach: none (it is
// counted out of reach, and the reach check has failed).
constexpr double kNoMargin = std::numeric_limits<double>::infinity();

struct Instant {
  bool reached = false;
  geometry::Point2 ankle;
  double hip_margin = kNoMargin, knee_margin = kNoMargin;
};

Instant instant_at(const LegConditions& L, const geometry::FourBar& fb, const TimingDocument& t, double x) {
  Instant in;
  const double theta = t.theta_ref + t.direction * deg_to_rad(t.timing(x));
  if (!geometry::coupler_point(fb, theta, &in.ankle.x, &in.ankle.y)) return in;
  double hip = 0, knee = 0;
  if (!geometry::leg_inverse(L.leg, in.ankle.x, in.ankle.y, &hip, &knee)) return in;
  const BandEdges b = band_edges_at(L, x);
  in.reached = true;
  in.hip_margin = std::min(hip - b.hip_lo, b.hip_hi - hip);
  in.knee_margin = std::min(knee - b.knee_lo, b.knee_hi - knee);
  return in;
}

double reach_of_knee(const geometry::LegLengths& leg, double knee) {
  return std::sqrt(geometry::reach2_at_knee(leg, std::clamp(knee, 0.0, kPi)));
}

}  // namespace

BandEdges band_edges_at(const LegConditions& L, double x_deg) {
  const size_t n = L.hip_mean.size();
  const double u = std::fmod(std::fmod(x_deg, 360.0) + 360.0, 360.0) / 360.0 * static_cast<double>(n);
  const size_t i = std::min(static_cast<size_t>(u), n - 1), j = (i + 1) % n;
  const double f = u - static_cast<double>(i);
  const auto lerp = [&](const std::vector<double>& v) { return v[i] + f * (v[j] - v[i]); };
  const double hm = lerp(L.hip_mean), hs = L.band_sd * lerp(L.hip_sd);
  const double km = lerp(L.knee_mean), ks = L.band_sd * lerp(L.knee_sd);
  return {hm - hs, hm + hs, km - ks, km + ks};
}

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

  const double h = 360.0 / instants;
  std::vector<Instant> grid;
  for (int k = 0; k < instants; ++k) {
    const double x = h * k;
    grid.push_back(instant_at(L, fb, t, x));
    const Instant& in = grid.back();
    s.x_deg.push_back(x);
    s.reach_margin_at.push_back(full - std::hypot(in.ankle.x, in.ankle.y));
    const BandEdges b = band_edges_at(L, x);
    s.annuli.push_back({in.ankle, reach_of_knee(L.leg, b.knee_hi), reach_of_knee(L.leg, std::max(0.0, b.knee_lo)), x});
    if (!in.reached) ++s.out_of_reach;
    if (!in.reached || in.hip_margin < 0 || in.knee_margin < 0) ++s.instants_outside;
  }
  s.instants = instants;

  // Each grid minimum of a margin, refined between its neighbours.
  s.hip_band_margin = s.knee_band_margin = std::numeric_limits<double>::infinity();
  const auto refine = [&](double Instant::*margin, double* least, double* where) {
    for (int k = 0; k < instants; ++k) {
      const double prev = grid[static_cast<size_t>((k + instants - 1) % instants)].*margin;
      const double here = grid[static_cast<size_t>(k)].*margin;
      const double next = grid[static_cast<size_t>((k + 1) % instants)].*margin;
      if (here > prev || here > next) continue;
      double x = h * k, value = here;
      if (std::isfinite(here)) {
        const auto f = [&](double xx) { return instant_at(L, fb, t, xx).*margin; };
        const std::pair<double, double> m = boost::math::tools::brent_find_minima(f, x - h, x + h, kBrentBits);
        if (m.second < value) x = m.first, value = m.second;
      }
      if (value < *least) *least = value, *where = std::fmod(x + 360.0, 360.0);
    }
  };
  refine(&Instant::hip_margin, &s.hip_band_margin, &s.hip_band_x_deg);
  refine(&Instant::knee_margin, &s.knee_band_margin, &s.knee_band_x_deg);
  return s;
}

}  // namespace synth::problems
