#include "geometry/coupler_reach.h"

#include <boost/math/tools/minima.hpp>

#include <cmath>
#include <limits>
#include <vector>

namespace synth::geometry {
namespace {

constexpr double kTwoPi = 6.283185307179586476925286766559;
constexpr int kBrentBits = 40;  // of the crank angle: far finer than any tolerance of the reach

double reach_at(const FourBar& fb, Point2 hip, double theta) {
  FourBarPose<double> pose;
  if (!fourbar_pose(fb.p.data(), fb.branch, theta, &pose)) return std::numeric_limits<double>::quiet_NaN();
  return std::hypot(pose.px - hip.x, pose.py - hip.y);
}

// The extremum of sign s (+1: largest) of the reach on [lo, hi]: (theta, value).
std::pair<double, double> refine(const FourBar& fb, Point2 hip, double lo, double hi, double s) {
  const auto f = [&](double th) {
    const double r = reach_at(fb, hip, th);
    return std::isnan(r) ? std::numeric_limits<double>::infinity() : -s * r;
  };
  const std::pair<double, double> m = boost::math::tools::brent_find_minima(f, lo, hi, kBrentBits);
  return {m.first, -s * m.second};
}

}  // namespace

ReachExtremes coupler_reach(const FourBar& fb, Point2 hip, int grid) {
  ReachExtremes out;
  const double h = kTwoPi / grid;
  std::vector<double> r(static_cast<size_t>(grid));
  for (int k = 0; k < grid; ++k) {
    r[static_cast<size_t>(k)] = reach_at(fb, hip, h * k);
    if (std::isnan(r[static_cast<size_t>(k)])) return out;
  }
  out.closes = true;
  const auto at = [&](int k) { return r[static_cast<size_t>(((k % grid) + grid) % grid)]; };
  out.farthest = -std::numeric_limits<double>::infinity();
  out.nearest = std::numeric_limits<double>::infinity();
  double second = 0;
  for (int k = 0; k < grid; ++k) {
    const double prev = at(k - 1), here = at(k), next = at(k + 1);
    second = std::max(second, std::abs(next - 2 * here + prev));
    for (const double s : {1.0, -1.0}) {
      if (!(s * here >= s * prev && s * here >= s * next)) continue;
      auto [theta, value] = refine(fb, hip, h * (k - 1), h * (k + 1), s);
      if (!(s * value >= s * here)) theta = h * k, value = here;  // the grid point itself
      theta = std::fmod(std::fmod(theta, kTwoPi) + kTwoPi, kTwoPi);
      if (s > 0 && value > out.farthest) out.farthest = value, out.farthest_theta = theta;
      if (s < 0 && value < out.nearest) out.nearest = value, out.nearest_theta = theta;
    }
  }
  // |f''| <= second / h^2 on the grid; between two points f exceeds the
  // larger of them by at most |f''| h^2 / 8 (doubled for the estimate).
  out.grid_bound = 2.0 * second / 8.0;
  return out;
}

}  // namespace synth::geometry
