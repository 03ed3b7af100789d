#include "problems/timing/timing_map.h"

#include <cmath>
#include <string>

#include "common/input_error.h"
#include "common/units.h"
#include "geometry/crank_match.h"
#include "solvers/scalar_minimize.h"

namespace synth::problems {
namespace {

// Crank samples of the discrete search (0.1 deg) and the number of samples
// nearest to the first target tried as its match.
constexpr int kCurveSamples = 3600;
constexpr int kStartCandidates = 120;

double dist2_at(const geometry::FourBar& fb, double theta, const geometry::Point2& q) {
  double x = 0, y = 0;
  if (!geometry::coupler_point(fb, theta, &x, &y)) return INFINITY;
  return (x - q.x) * (x - q.x) + (y - q.y) * (y - q.y);
}

}  // namespace

double TimingMap::crank_at(double out_deg) const { return theta_ref + direction * deg_to_rad(out_deg); }

bool joints_at_crank(const geometry::FourBar& fb, const geometry::LegLengths& leg, double theta, double* hip,
                     double* knee) {
  double x = 0, y = 0;
  if (!geometry::coupler_point(fb, theta, &x, &y)) return false;
  return geometry::leg_inverse(leg, x, y, hip, knee);
}

TimingMap timing_map(const geometry::FourBar& fb, const std::vector<geometry::Point2>& targets) {
  const std::vector<geometry::CurveSample> samples = geometry::sample_coupler_curve(fb, kCurveSamples);
  for (const auto& s : samples) {
    if (!s.valid) {
      throw InfeasibleError("the linkage does not close at crank angle " + std::to_string(rad_to_deg(s.theta)) +
                            " deg: the crank cannot turn fully, so no timing exists");
    }
  }
  const geometry::CrankMatch m = geometry::match_crank_angles(samples, targets, kStartCandidates);
  if (!m.ok) throw InfeasibleError("no ordered match of the gait targets to the coupler curve");
  const size_t n = targets.size();
  const double h = kTwoPi / kCurveSamples;
  // Unrolled sample positions u_i (strictly increasing, u_0 = 0) along the
  // direction of travel; theta = theta_0 + direction * u h.
  std::vector<int> u(n, 0);
  for (size_t i = 0; i < n; ++i) u[i] = m.steps(i, kCurveSamples);
  const double theta0 = m.theta[0];
  std::vector<double> along(n);  // refined rotation from the first sample, rad, in the travel direction
  for (size_t i = 0; i < n; ++i) {
    const double centre = u[i] * h;
    double lo = centre - h, hi = centre + h;
    // Keep the order: never cross halfway to a neighbour's sample.
    if (i > 0) lo = std::max(lo, 0.5 * (u[i - 1] + u[i]) * h);
    if (i + 1 < n) hi = std::min(hi, 0.5 * (u[i] + u[i + 1]) * h);
    if (i + 1 == n) hi = std::min(hi, 0.5 * (u[i] + kCurveSamples) * h);  // stay short of the next turn
    const double a = theta0 + m.direction * lo, b = theta0 + m.direction * hi;
    // The bracket spans about one sample, where the distance is unimodal;
    // its minimum meets the normality condition Eq. 2.17.
    const double best = solvers::golden_section_min([&](double th) { return dist2_at(fb, th, targets[i]); },
                                                    std::min(a, b), std::max(a, b));
    along[i] = m.direction * (best - theta0);
  }
  std::vector<double> theta;
  for (size_t i = 0; i < n; ++i) theta.push_back(theta0 + m.direction * along[i]);
  return timing_map_from_angles(fb, targets, theta, m.direction);
}

TimingMap timing_map_from_angles(const geometry::FourBar& fb, const std::vector<geometry::Point2>& targets,
                                 const std::vector<double>& theta, int direction) {
  const size_t n = targets.size();
  if (theta.size() != n || n < 2) throw InputError("crank angles", std::to_string(theta.size()), "need one per target");
  TimingMap t;
  t.direction = direction;
  t.theta_ref = theta[0];
  const double period = 360.0;
  for (size_t i = 0; i < n; ++i) {
    t.theta.push_back(theta[i]);
    t.distance.push_back(std::sqrt(dist2_at(fb, theta[i], targets[i])));
    t.x_deg.push_back(period * static_cast<double>(i) / static_cast<double>(n));
    t.crank_out_deg.push_back(rad_to_deg(direction * (theta[i] - theta[0])));
  }
  t.x_deg.push_back(period);
  t.crank_out_deg.push_back(period);
  for (size_t i = 1; i < t.crank_out_deg.size(); ++i) {
    if (!(t.crank_out_deg[i] > t.crank_out_deg[i - 1])) {
      throw InputError("crank angle of gait sample " + std::to_string(i + 1), std::to_string(t.crank_out_deg[i]),
                       "the crank angles do not go once round in order");
    }
  }
  return t;
}

}  // namespace synth::problems
