#include "problems/linkage/linkage_tolerance.h"

#include <ceres/jet.h>

#include <algorithm>
#include <cmath>
#include <limits>

#include "common/splitmix_rng.h"
#include "geometry/coupler_reach.h"
#include "geometry/leg.h"

namespace synth::problems {
namespace {

using J = ceres::Jet<double, kNumDrawingDims>;

// The ankle at crank angle theta as Jets over the drawing dimensions (exact
// derivatives: coupler_point_sensitivity).
bool ankle_jets(const geometry::FourBar& fb, double theta, J* x, J* y) {
  double px = 0, py = 0;
  std::array<double, kNumDrawingDims> dx, dy;
  if (!geometry::coupler_point_sensitivity(fb.p.data(), fb.branch, theta, &px, &py, &dx, &dy)) return false;
  *x = J(px);
  *y = J(py);
  for (int k = 0; k < kNumDrawingDims; ++k) {
    x->v[k] = dx[static_cast<size_t>(k)];
    y->v[k] = dy[static_cast<size_t>(k)];
  }
  return true;
}

// The figure minus what the tolerance box can take from it, to first order.
double worst_low(const J& f, double tol) { return f.a - tol * f.v.cwiseAbs().sum(); }

// Hip and knee inside their bands at gait sample i: the least of the four
// distances to the band's edges (negative outside); false if out of reach.
template <typename T>
bool band_margins(const LegConditions& L, size_t i, const T& x, const T& y, T* hip_margin, T* knee_margin) {
  T hip, knee;
  if (!geometry::leg_inverse(L.leg, x, y, &hip, &knee)) return false;
  const double hs = L.band_sd * L.hip_sd[i], ks = L.band_sd * L.knee_sd[i];
  *hip_margin = std::min(hip - (L.hip_mean[i] - hs), (L.hip_mean[i] + hs) - hip);
  *knee_margin = std::min(knee - (L.knee_mean[i] - ks), (L.knee_mean[i] + ks) - knee);
  return true;
}

// At the gait samples: the largest path error, and the least band margins
// over the samples the leg can reach (an overreaching machine is counted
// by its reach margin).
struct SampleFigures {
  bool closes = true;
  double max_path_error = 0, hip_band_margin = 0, knee_band_margin = 0;
};
SampleFigures sample_figures(const LegConditions& L, const std::vector<geometry::Point2>& targets,
                             const std::vector<double>& theta, const geometry::FourBar& fb) {
  SampleFigures f;
  f.hip_band_margin = f.knee_band_margin = std::numeric_limits<double>::infinity();
  for (size_t i = 0; i < targets.size(); ++i) {
    double x = 0, y = 0, hm = 0, km = 0;
    if (!geometry::coupler_point(fb, theta[i], &x, &y)) {
      f.closes = false;
      return f;
    }
    f.max_path_error = std::max(f.max_path_error, std::hypot(x - targets[i].x, y - targets[i].y));
    if (!band_margins(L, i, x, y, &hm, &km)) continue;
    f.hip_band_margin = std::min(f.hip_band_margin, hm);
    f.knee_band_margin = std::min(f.knee_band_margin, km);
  }
  return f;
}

double quantile(std::vector<double> v, double p) {
  if (v.empty()) return std::nan("");
  std::sort(v.begin(), v.end());
  const size_t k = static_cast<size_t>(std::floor(p * static_cast<double>(v.size() - 1)));
  return v[k];
}

}  // namespace

DrawingDims drawing_dims(const geometry::FourBar& fb) {
  DrawingDims q;
  geometry::dims_of_fourbar_params(fb.p.data(), q.data());
  return q;
}

geometry::FourBar from_drawing_dims(const DrawingDims& q, int branch) {
  geometry::FourBar fb;
  geometry::fourbar_params_of_dims(q.data(), fb.p.data());
  fb.branch = branch;
  return fb;
}

WorstReach worst_reach_margin(const geometry::FourBar& fb, double full, double tol, int grid) {
  WorstReach w;
  w.margin = std::numeric_limits<double>::infinity();
  for (int k = 0; k < grid; ++k) {
    const double theta = 2.0 * M_PI * k / grid;
    J x, y;
    if (!ankle_jets(fb, theta, &x, &y)) return {std::nan(""), theta};
    const double m = worst_low(full - sqrt(x * x + y * y), tol);
    if (m < w.margin) w = {m, theta};
  }
  return w;
}

ToleranceResult linkage_tolerance(const LegConditions& L, const std::vector<geometry::Point2>& targets,
                                  const LinkageState& design, const ToleranceOptions& o) {
  ToleranceResult r;
  r.tolerance = o.length;
  const geometry::FourBar& fb = design.linkage;
  const DrawingDims q0 = drawing_dims(fb);
  const double full = L.leg.thigh + L.leg.shank;
  const double tol = o.length;

  // The reach margin over the turn: nominal, its sensitivity at the
  // farthest angle, and the worst case at every grid angle.
  const geometry::ReachExtremes reach = geometry::coupler_reach(fb, {0.0, 0.0});
  r.reach_margin = full - reach.farthest;
  J fx, fy;
  ankle_jets(fb, reach.farthest_theta, &fx, &fy);
  const J at_farthest = full - sqrt(fx * fx + fy * fy);
  const WorstReach worst = worst_reach_margin(fb, full, tol);
  r.worst_reach_margin = worst.margin;
  r.worst_reach_theta = worst.theta;

  // At the gait samples: the ankle, the path error and the bands.
  std::array<double, kNumDrawingDims> ankle_sens{};
  r.hip_band_margin = r.knee_band_margin = r.worst_hip_band_margin = r.worst_knee_band_margin =
      std::numeric_limits<double>::infinity();
  for (size_t i = 0; i < targets.size(); ++i) {
    J x, y, hm, km;
    if (!ankle_jets(fb, design.theta[i], &x, &y)) continue;
    for (int k = 0; k < kNumDrawingDims; ++k) {
      ankle_sens[static_cast<size_t>(k)] = std::max(ankle_sens[static_cast<size_t>(k)], std::hypot(x.v[k], y.v[k]));
    }
    const J d = sqrt((x - targets[i].x) * (x - targets[i].x) + (y - targets[i].y) * (y - targets[i].y));
    r.max_path_error = std::max(r.max_path_error, d.a);
    r.worst_path_error = std::max(r.worst_path_error, d.a + tol * d.v.cwiseAbs().sum());
    if (!band_margins(L, i, x, y, &hm, &km)) continue;
    r.hip_band_margin = std::min(r.hip_band_margin, hm.a);
    r.knee_band_margin = std::min(r.knee_band_margin, km.a);
    r.worst_hip_band_margin = std::min(r.worst_hip_band_margin, worst_low(hm, tol));
    r.worst_knee_band_margin = std::min(r.worst_knee_band_margin, worst_low(km, tol));
  }
  for (int k = 0; k < kNumDrawingDims; ++k) {
    r.sensitivity.push_back({geometry::drawing_dim_name(k), ankle_sens[static_cast<size_t>(k)], at_farthest.v[k]});
  }

  // Monte Carlo: machines uniform in the box, each judged exactly.
  SplitMixRng rng(o.seed);
  std::vector<double> margins, errors;
  r.mc_min_hip_band_margin = r.mc_min_knee_band_margin = std::numeric_limits<double>::infinity();
  for (int m = 0; m < o.machines; ++m) {
    DrawingDims q = q0;
    for (double& v : q) v += rng.uniform(-tol, tol);
    const geometry::FourBar made = from_drawing_dims(q, fb.branch);
    const geometry::ReachExtremes e = geometry::coupler_reach(made, {0.0, 0.0});
    const SampleFigures f = sample_figures(L, targets, design.theta, made);
    ++r.machines;
    if (!e.closes || full - e.farthest < 0) ++r.overreaching;
    if (e.closes) margins.push_back(full - e.farthest);
    if (!f.closes) continue;  // fails to close: counted above
    errors.push_back(f.max_path_error);
    r.mc_min_hip_band_margin = std::min(r.mc_min_hip_band_margin, f.hip_band_margin);
    r.mc_min_knee_band_margin = std::min(r.mc_min_knee_band_margin, f.knee_band_margin);
  }
  r.mc_min_reach_margin = margins.empty() ? std::nan("") : *std::min_element(margins.begin(), margins.end());
  r.mc_p05_reach_margin = quantile(margins, 0.05);
  r.mc_max_path_error = errors.empty() ? std::nan("") : *std::max_element(errors.begin(), errors.end());
  r.mc_p95_path_error = quantile(errors, 0.95);
  return r;
}

}  // namespace synth::problems
