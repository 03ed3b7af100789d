#include "problems/timing/follower_profile.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "common/input_error.h"
#include "common/units.h"
#include "solvers/scalar_minimize.h"

namespace synth::problems {
namespace {

constexpr double kCycle = 360.0;
constexpr int kDense = 3600;
constexpr double kNegativeTolerance = 1e-9;  // deg  // samples per cycle for extremes (then refined)

double wrap_cycle(double x) {
  double v = std::fmod(x, kCycle);
  if (v < 0) v += kCycle;
  return v;
}

// Global minimizer of f over [0, 360]: dense scan, then a golden refinement.
template <typename F>
double cycle_argmin(const F& f) {
  const double h = kCycle / kDense;
  int best = 0;
  double fb = f(0.0);
  for (int k = 1; k <= kDense; ++k) {
    const double v = f(k * h);
    if (v < fb) {
      fb = v;
      best = k;
    }
  }
  const double x = solvers::golden_section_min(f, std::max(0.0, (best - 1) * h), std::min(kCycle, (best + 1) * h));
  return f(x) <= fb ? x : best * h;
}

}  // namespace

const char* to_string(CamProfile::Source s) { return s == CamProfile::Source::kRefit ? "refit" : "timing"; }

double CamProfile::operator()(double x_c, int order) const {
  if (source == Source::kRefit) return refit(wrap_cycle(x_c), order);
  const double x = wrap_cycle(x_c + rotation_deg);
  switch (order) {
    case 0: return x - timing(x) + shift_deg;
    case 1: return 1.0 - timing(x, 1);
    default: return -timing(x, order);
  }
}

double FollowerResult::crank_out(const geometry::FittedFunction& p, double x) const {
  return x - (p(wrap_cycle(x - rotation_deg)) - shift_deg);
}

CycleFitSpec follower_fit_spec(const FollowerResult& base, const FollowerOptions& o, int degree, double start_weight) {
  CycleFitSpec s;
  s.basis = basis_kind(o.basis);
  s.degree = degree;
  s.x0 = 0.0;
  s.x1 = kCycle;
  for (const FollowerSample& f : base.samples) {
    s.x.push_back(f.cam_deg);
    s.value.push_back(f.value_deg);
    if (start_weight > 0) s.weight.push_back(f.gait_sample == 0 ? start_weight : 1.0);
  }
  s.start_value = 0.0;
  s.end_value = 0.0;
  s.start_slope = o.p0_slope;
  s.continuity = o.continuity;
  return s;
}

namespace {

FollowerFitReport report_fit(const TimingContext& ctx, const TimingMap& map, const FollowerResult& base,
                             const CycleFit& fit, int degree) {
  FollowerFitReport r;
  r.degree = degree;
  r.fit = fit;
  const geometry::FittedFunction& p = fit.function;
  const double xmin = cycle_argmin([&](double x) { return p(x); });
  const double xmax = cycle_argmin([&](double x) { return -p(x); });
  r.min_deg = p(xmin);
  r.min_at_cam_deg = xmin;
  r.max_deg = p(xmax);
  r.amplitude_deg = r.max_deg - r.min_deg;
  for (const FollowerSample& s : base.samples) {
    const double e = p(s.cam_deg) - s.value_deg;
    r.objective_unpinned_deg2 += e * e;
    if (std::abs(e) > r.max_fit_error_deg) {
      r.max_fit_error_deg = std::abs(e);
      r.max_fit_error_sample = s.gait_sample;
      r.max_fit_error_cam_deg = s.cam_deg;
    }
    if (s.gait_sample == 0) {
      r.start_fitted_deg = p(s.cam_deg);
      r.start_crank_lead_deg = s.value_deg - r.start_fitted_deg;
    }
  }
  // Gait time at which the crank passes theta_ref (crank_out = 0 mod 360),
  // searched within half a cycle of the nominal start.
  auto g = [&](double x) { return base.crank_out(p, x); };
  double lo = -kCycle / 4, hi = kCycle / 4;
  r.gait_start_x_deg = std::numeric_limits<double>::quiet_NaN();
  if (g(lo) < 0 && g(hi) > 0) {
    for (int it = 0; it < 200 && hi - lo > 1e-12; ++it) {
      const double mid = 0.5 * (lo + hi);
      (g(mid) < 0 ? lo : hi) = mid;
    }
    r.gait_start_x_deg = wrap_cycle(0.5 * (lo + hi));
  }
  r.joints = joint_fit(ctx, map, [&](double x) { return base.crank_out(p, x); });
  return r;
}

}  // namespace

FollowerResult fit_follower(const TimingContext& ctx, const TimingResult& timing, const FollowerOptions& o) {
  if (o.continuity < 1 || o.continuity > 3) {
    throw InputError("continuity", std::to_string(o.continuity), "must be 1, 2 or 3");
  }
  if (!std::isfinite(o.p0_slope)) throw InputError("p0_slope", std::to_string(o.p0_slope), "must be finite");
  if (!(o.pin_start_weight >= 0) || !std::isfinite(o.pin_start_weight)) {
    throw InputError("pin_start_weight", std::to_string(o.pin_start_weight), "must be a finite number >= 0");
  }
  const TimingMap& map = timing.map;
  const geometry::FittedFunction& y = timing.fit.function;
  FollowerResult r;
  // Continuous compensation psi(x) = x - Y(x): its minimum sets the shift and the rotation.
  auto psi = [&](double x) { return x - y(x); };
  r.rotation_deg = cycle_argmin(psi);
  r.shift_deg = -psi(r.rotation_deg);
  if (r.rotation_deg >= kCycle) r.rotation_deg -= kCycle;
  r.theta_ref2_deg = rad_to_deg(map.crank_at(r.rotation_deg + r.shift_deg));
  // Discrete profile from the raw map (the distinct samples; the last repeats the first).
  for (size_t j = 0; j + 1 < map.x_deg.size(); ++j) {
    FollowerSample s;
    s.gait_sample = static_cast<int>(j);
    s.cam_deg = wrap_cycle(map.x_deg[j] - r.rotation_deg);
    s.value_deg = map.x_deg[j] - map.crank_out_deg[j] + r.shift_deg;
    r.samples.push_back(s);
  }
  std::sort(r.samples.begin(), r.samples.end(),
            [](const FollowerSample& a, const FollowerSample& b) { return a.cam_deg < b.cam_deg; });

  std::vector<FollowerFitReport> reports;
  DegreeSweep sweep = sweep_degrees(
      o.range, o.degree, "follower_", [&](int n) { return follower_fit_spec(r, o, n, 0.0); },
      [&](const geometry::FittedFunction& p) { return joint_fit(ctx, map, [&](double x) { return r.crank_out(p, x); }); },
      [&](const geometry::FittedFunction& p) {
        const double x = cycle_argmin([&](double v) { return p(v); });
        return p(x) < -kNegativeTolerance;
      });
  r.table = sweep.table;
  r.selection = sweep.selection;
  const size_t pick = static_cast<size_t>(sweep.pick);
  r.fit = report_fit(ctx, map, r, sweep.fits[pick], r.table[pick].degree);
  if (o.continuity > 1) {
    FollowerOptions c1 = o;
    c1.continuity = 1;
    const CycleFit f = fit_cycle(follower_fit_spec(r, c1, r.fit.degree, 0.0));
    if (f.ok) r.c1_objective_deg2 = f.objective;
  }
  if (o.pin_start_weight > 0) {
    const CycleFit pinned = fit_cycle(follower_fit_spec(r, o, r.fit.degree, o.pin_start_weight));
    if (!pinned.ok) throw InfeasibleError("pinned-start follower fit failed: " + pinned.message);
    r.pinned = report_fit(ctx, map, r, pinned, r.fit.degree);
  }
  return r;
}

}  // namespace synth::problems
