#include "geometry/crank_match.h"

#include <cmath>

#include "common/units.h"

namespace synth::geometry {

int CrankMatch::steps(size_t i, int samples) const {
  return ((direction * (sample[i] - sample[0])) % samples + samples) % samples;
}

CrankMatch match_crank_angles(const std::vector<CurveSample>& curve, const std::vector<Point2>& targets,
                              int start_candidates) {
  std::vector<Point2> pts;
  std::vector<bool> valid;
  for (const CurveSample& c : curve) {
    pts.push_back({c.x, c.y});
    valid.push_back(c.valid);
  }
  const OrderedMatch m = match_in_order(pts, valid, targets, start_candidates);
  CrankMatch out;
  if (!m.ok) return out;
  out.ok = true;
  out.direction = m.direction;
  out.sample = m.sample;
  out.theta.assign(targets.size(), 0.0);
  out.theta[0] = curve[static_cast<size_t>(m.sample[0])].theta;
  for (size_t i = 1; i < targets.size(); ++i) {
    double step = curve[static_cast<size_t>(m.sample[i])].theta - curve[static_cast<size_t>(m.sample[i - 1])].theta;
    step = m.direction > 0 ? std::fmod(step + 2 * kTwoPi, kTwoPi) : -std::fmod(-step + 2 * kTwoPi, kTwoPi);
    out.theta[i] = out.theta[i - 1] + step;
  }
  return out;
}

}  // namespace synth::geometry
