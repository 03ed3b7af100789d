#include "problems/timing/timing_function.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <tuple>

#include "common/input_error.h"
#include "common/units.h"

namespace synth::problems {

const char* to_string(TimingBasis b) { return b == TimingBasis::kFourier ? "fourier" : "polynomial"; }

geometry::BasisKind basis_kind(TimingBasis b) {
  return b == TimingBasis::kFourier ? geometry::BasisKind::kFourier : geometry::BasisKind::kChebyshev;
}

JointFit joint_fit(const TimingContext& ctx, const TimingMap& map, const std::function<double(double)>& crank_out) {
  JointFit j;
  const size_t n = ctx.hip_mean.size();
  for (size_t i = 0; i < map.x_deg.size(); ++i) {
    double hip = 0, knee = 0;
    const double out = crank_out(map.x_deg[i]);
    if (!std::isfinite(out) || !joints_at_crank(ctx.linkage, ctx.leg, map.crank_at(out), &hip, &knee)) {
      ++j.ik_failures;
      j.hip_deg.push_back(NAN);
      j.knee_deg.push_back(NAN);
      continue;
    }
    const double dh = rad_to_deg(hip - ctx.hip_mean[i % n]);
    const double dk = rad_to_deg(knee - ctx.knee_mean[i % n]);
    j.hip_F_deg2 += dh * dh;
    j.knee_F_deg2 += dk * dk;
    j.hip_deg.push_back(rad_to_deg(hip));
    j.knee_deg.push_back(rad_to_deg(knee));
  }
  return j;
}

int select_by_joints(const std::vector<DegreeRow>& rows) {
  int best = -1;
  auto key = [](const DegreeRow& r) { return std::make_tuple(r.joints.ik_failures, r.rejected, r.joints.total()); };
  for (size_t i = 0; i < rows.size(); ++i) {
    if (!rows[i].ok) continue;
    if (best < 0 || key(rows[i]) < key(rows[static_cast<size_t>(best)])) best = static_cast<int>(i);
  }
  return best;
}

CycleFitSpec timing_fit_spec(const TimingMap& map, const TimingOptions& o, int degree) {
  CycleFitSpec s;
  s.basis = basis_kind(o.basis);
  s.degree = degree;
  s.x0 = 0.0;
  s.x1 = 360.0;
  s.x = map.x_deg;
  s.value = map.crank_out_deg;
  s.start_value = 0.0;
  s.end_value = 360.0;
  s.continuity = o.continuity;
  return s;
}

DegreeSweep sweep_degrees(const DegreeRange& asked, std::optional<int> degree, const std::string& field_prefix,
                          const std::function<CycleFitSpec(int)>& spec,
                          const std::function<JointFit(const geometry::FittedFunction&)>& judge,
                          const std::function<bool(const geometry::FittedFunction&)>& reject) {
  const std::string range_option = field_prefix + "degree_range";
  const std::string degree_option = field_prefix + "degree";
  DegreeRange range = asked;
  if (!range.given) range.lo = std::max(range.lo, min_cycle_degree(spec(range.lo)));
  if (range.lo > range.hi) {
    throw InputError(range_option, std::to_string(range.lo) + ":" + std::to_string(range.hi), "needs A <= B");
  }
  require_supported_degree(spec(range.lo), range_option, range.lo);
  require_supported_degree(spec(range.hi), range_option, range.hi);
  if (degree) require_supported_degree(spec(*degree), degree_option, *degree);
  DegreeSweep s;
  std::vector<int> degrees;
  for (int n = range.lo; n <= range.hi; ++n) degrees.push_back(n);
  if (degree && (*degree < range.lo || *degree > range.hi)) degrees.push_back(*degree);
  for (int n : degrees) {
    CycleFit f = fit_cycle(spec(n));
    DegreeRow row;
    row.degree = n;
    row.ok = f.ok;
    row.message = f.message;
    if (f.ok) {
      row.objective_deg2 = f.objective;
      row.seam_residual = f.seam_residual;
      row.condition = f.condition;
      row.joints = judge(f.function);
      row.rejected = reject && reject(f.function);
    }
    s.table.push_back(row);
    s.fits.push_back(std::move(f));
  }
  if (degree) {
    for (size_t i = 0; i < degrees.size(); ++i) {
      if (degrees[i] == *degree) s.pick = static_cast<int>(i);
    }
    s.selection = degree_option + " " + std::to_string(*degree);
  } else {
    s.pick = select_by_joints(s.table);
    s.selection = "smallest hip + knee F (Eq. 3.24) over degrees " + std::to_string(range.lo) + ".." +
                  std::to_string(range.hi) + ", fewest leg IK failures first" +
                  (reject ? ", then profiles that never dip below zero" : "");
  }
  if (s.pick < 0 || !s.table[static_cast<size_t>(s.pick)].ok) {
    throw InfeasibleError(std::string("no ") + (field_prefix.empty() ? "" : "follower ") + "fit succeeded over the degree range" +
                          (s.pick >= 0 ? ": " + s.table[static_cast<size_t>(s.pick)].message : std::string()));
  }
  return s;
}

TimingResult fit_timing(const TimingContext& ctx, const TimingMap& map, const TimingOptions& o) {
  if (o.continuity < 1 || o.continuity > 3) {
    throw InputError("continuity", std::to_string(o.continuity), "must be 1, 2 or 3");
  }
  DegreeSweep sweep = sweep_degrees(
      o.range, o.degree, "", [&](int n) { return timing_fit_spec(map, o, n); },
      [&](const geometry::FittedFunction& f) { return joint_fit(ctx, map, [&](double x) { return f(x); }); });
  TimingResult r;
  r.map = map;
  r.table = sweep.table;
  r.selection = sweep.selection;
  const size_t pick = static_cast<size_t>(sweep.pick);
  r.degree = r.table[pick].degree;
  r.fit = sweep.fits[pick];
  r.joints = r.table[pick].joints;
  if (o.continuity > 1) {
    TimingOptions c1 = o;
    c1.continuity = 1;
    const CycleFit f = fit_cycle(timing_fit_spec(map, c1, r.degree));
    if (f.ok) r.c1_objective_deg2 = f.objective;
  }
  constexpr int kSlopeSamples = 3600;
  r.min_slope = r.fit.function(0.0, 1);
  for (int k = 1; k <= kSlopeSamples; ++k) {
    const double x = 360.0 * k / kSlopeSamples, v = r.fit.function(x, 1);
    if (v < r.min_slope) {
      r.min_slope = v;
      r.min_slope_at_deg = x;
    }
  }
  // The discrete map itself: crank exactly at the matched angle of each sample.
  r.discrete_joints = joint_fit(ctx, map, [&](double x) {
    for (size_t i = 0; i < map.x_deg.size(); ++i) {
      if (map.x_deg[i] == x) return map.crank_out_deg[i];
    }
    return std::numeric_limits<double>::quiet_NaN();
  });
  return r;
}

}  // namespace synth::problems
