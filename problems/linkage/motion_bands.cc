#include "problems/linkage/motion_bands.h"

#include <boost/math/tools/minima.hpp>

#include <algorithm>
#include <cmath>
#include <limits>

#include "common/input_error.h"
#include "common/units.h"
#include "geometry/leg.h"
#include "problems/gait/cycle_fit.h"

namespace synth::problems {
namespace {

constexpr int kBrentBits = 40;
// The margins of an instant whose ankle the leg cannot reach: none (it is
// counted out of reach, and the reach check fails it).
constexpr double kNoMargin = std::numeric_limits<double>::infinity();

struct Instant {
  bool reached = false;
  geometry::Point2 ankle;
  double hip_margin = kNoMargin, knee_margin = kNoMargin;
};

Instant instant_at(const LegConditions& L, const geometry::FourBar& fb, const CrankOfTime& crank, double x) {
  Instant in;
  if (!geometry::coupler_point(fb, crank(x), &in.ankle.x, &in.ankle.y)) return in;
  in.reached = hip_knee_margins(L, in.ankle, x, &in.hip_margin, &in.knee_margin);
  return in;
}

}  // namespace

bool hip_knee_margins(const LegConditions& L, geometry::Point2 ankle, double x_deg, double* hip_margin, double* knee_margin) {
  double hip = 0, knee = 0;
  if (!geometry::leg_inverse(L.leg, ankle.x, ankle.y, &hip, &knee)) return false;
  const BandEdges b = band_edges_at(L, x_deg);
  *hip_margin = std::min(hip - b.hip_lo, b.hip_hi - hip);
  *knee_margin = std::min(knee - b.knee_lo, b.knee_hi - knee);
  return true;
}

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

CrankOfTime fitted_crank_of_time(const SynthesisSpec& spec, const LinkageState& state) {
  if (!spec.cam || !spec.cam->interpolation) throw InputError("linkage.cam_aware", "false", "the timing between the samples is the cam proxy's");
  const size_t n = state.theta.size();
  CycleFitSpec s = proxy_fit_spec(static_cast<int>(n), spec.cam->interpolation->harmonics);
  for (size_t i = 0; i <= n; ++i) {
    s.value.push_back(i == n ? 360.0 : rad_to_deg(state.direction * (state.theta[i] - state.theta[0])));
  }
  const CycleFit fit = fit_cycle(s);
  if (!fit.ok) throw InputError("linkage.cam_harmonics", std::to_string(s.degree), fit.message);
  const double theta0 = state.theta[0];
  const int d = state.direction;
  return [f = fit.function, theta0, d](double x) { return theta0 + d * deg_to_rad(f(x)); };
}

MotionBands motion_bands(const SynthesisSpec& spec, const LinkageState& state) {
  return motion_bands(*spec.leg, state.linkage, fitted_crank_of_time(spec, state));
}

MotionBands motion_bands(const LegConditions& L, const geometry::FourBar& fb, const CrankOfTime& crank, int instants) {
  MotionBands s;
  const double h = 360.0 / instants;
  std::vector<Instant> grid;
  for (int k = 0; k < instants; ++k) {
    const double x = h * k;
    grid.push_back(instant_at(L, fb, crank, x));
    const Instant& in = grid.back();
    s.x_deg.push_back(x);
    s.ankle.push_back(in.ankle);
    if (!in.reached) ++s.out_of_reach;
    if (!in.reached || in.hip_margin < 0 || in.knee_margin < 0) ++s.instants_outside;
  }
  s.instants = instants;

  // Each grid minimum of a margin, refined between its neighbours.
  s.hip_margin = s.knee_margin = std::numeric_limits<double>::infinity();
  const auto refine = [&](double Instant::*margin, double* least, double* where) {
    for (int k = 0; k < instants; ++k) {
      const double prev = grid[static_cast<size_t>((k + instants - 1) % instants)].*margin;
      const double here = grid[static_cast<size_t>(k)].*margin;
      const double next = grid[static_cast<size_t>((k + 1) % instants)].*margin;
      if (here > prev || here > next) continue;
      double x = h * k, value = here;
      if (std::isfinite(here)) {
        const auto f = [&](double xx) { return instant_at(L, fb, crank, xx).*margin; };
        const std::pair<double, double> m = boost::math::tools::brent_find_minima(f, x - h, x + h, kBrentBits);
        if (m.second < value) x = m.first, value = m.second;
      }
      if (value < *least) *least = value, *where = std::fmod(x + 360.0, 360.0);
    }
  };
  refine(&Instant::hip_margin, &s.hip_margin, &s.hip_x_deg);
  refine(&Instant::knee_margin, &s.knee_margin, &s.knee_x_deg);
  return s;
}

}  // namespace synth::problems
