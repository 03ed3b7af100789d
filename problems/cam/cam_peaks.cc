#include "problems/cam/cam_peaks.h"

#include <cmath>
#include <functional>

#include "common/units.h"

namespace synth::problems {
namespace {

// Golden-section steps: the bracket (two sample spacings, 0.02 deg on the
// fine sampling) shrinks to 1e-14 rad, below what the extreme's value can show.
constexpr int kGoldenSteps = 60;

using Measure = std::function<double(const geometry::FollowerState&)>;

// The state at any angle, wrapped into one turn: a bracket may span the seam.
geometry::FollowerState state_at(const CamProfile& follower, double theta) {
  const double t = std::fmod(theta, kTwoPi);
  return follower_state(follower, t < 0 ? t + kTwoPi : t);
}

CamPeak refined(const CamProfile& follower, const Measure& f, double lo, double hi) {
  const double g = (std::sqrt(5.0) - 1) / 2;
  double a = hi - g * (hi - lo), b = lo + g * (hi - lo);
  double fa = f(state_at(follower, a)), fb = f(state_at(follower, b));
  for (int k = 0; k < kGoldenSteps; ++k) {
    if (fa > fb) {
      hi = b;
      b = a;
      fb = fa;
      a = hi - g * (hi - lo);
      fa = f(state_at(follower, a));
    } else {
      lo = a;
      a = b;
      fa = fb;
      b = lo + g * (hi - lo);
      fb = f(state_at(follower, b));
    }
  }
  CamPeak p;
  p.theta = fa > fb ? a : b;
  p.state = state_at(follower, p.theta);
  p.value = f(p.state);
  return p;
}

std::vector<CamPeak> peaks(const CamProfile& follower, const CamSamples& s, const Measure& f) {
  const size_t n = s.state.size();
  std::vector<double> v(n);
  for (size_t i = 0; i < n; ++i) v[i] = f(s.state[i]);
  const double step = kTwoPi / static_cast<double>(n);
  std::vector<CamPeak> out;
  for (size_t i = 0; i < n; ++i) {
    const double before = v[(i + n - 1) % n], after = v[(i + 1) % n];
    if (std::isinf(v[i])) {  // the pitch curve stops here: the extreme itself, nothing to refine
      out.push_back({s.theta[i], s.state[i], v[i]});
      continue;
    }
    if (!(v[i] >= before && v[i] > after) || std::isnan(v[i])) continue;
    CamPeak p = refined(follower, f, s.theta[i] - step, s.theta[i] + step);
    if (!(p.value >= v[i])) p = {s.theta[i], s.state[i], v[i]};  // never report less than the sample
    out.push_back(p);
  }
  return out;
}

}  // namespace

std::vector<CamPeak> pressure_peaks(const geometry::CamSetup& cam, const CamProfile& follower, const CamSamples& samples) {
  return peaks(follower, samples, [&](const geometry::FollowerState& st) { return std::abs(geometry::pressure_angle(cam, st)); });
}

std::vector<CamPeak> curvature_peaks(const geometry::CamSetup& cam, const CamProfile& follower, const CamSamples& samples) {
  return peaks(follower, samples, [&](const geometry::FollowerState& st) {
    const double k = geometry::pitch_curvature(cam, st);
    return k > 0 ? k : 0.0;
  });
}

}  // namespace synth::problems
