#include "problems/cam/cam_design.h"

#include <algorithm>
#include <cmath>
#include <optional>

#include "common/input_error.h"
#include "common/number_text.h"
#include "common/option_range.h"
#include "common/units.h"
#include "problems/cam/cam_center.h"
#include "problems/cam/cam_figures.h"
#include "problems/cam/cam_on_circle.h"
#include "problems/cam/cam_peaks.h"

namespace synth::problems {

void require_alpha_max(const std::string& field, double alpha_max_deg) {
  require_in_range(field, alpha_max_deg, kMinAlphaMaxDeg, kMaxAlphaMaxDeg, "deg");
}

namespace {

using geometry::FollowerState;
using geometry::Point2;

constexpr double kAlphaTolerance = 1e-7;  // rad, fine re-check
constexpr int kMaxRounds = 6;
constexpr int kBisections = 24;

void check_spec(const CamSpec& spec) {
  // In radians first: a limit given as 85 deg is deg_to_rad(85) exactly.
  if (!(spec.alpha_max >= deg_to_rad(kMinAlphaMaxDeg) && spec.alpha_max <= deg_to_rad(kMaxAlphaMaxDeg))) {
    require_alpha_max("alpha_max_deg", rad_to_deg(spec.alpha_max));
  }
  if (!(spec.follower_length > 0.0) || !std::isfinite(spec.follower_length)) {
    throw InputError("follower_length_m", number_text(spec.follower_length), "must be a positive length in m");
  }
  if (!(spec.roller_ratio >= 0.0 && spec.roller_ratio < 1.0)) {
    throw InputError("roller_ratio", number_text(spec.roller_ratio), "must be in [0, 1): the roller radius over L");
  }
  if (spec.cam_direction != 1 && spec.cam_direction != -1) {
    throw InputError("direction", number_text(spec.cam_direction), "must be cw or ccw");
  }
  if (!(spec.pivot_distance >= 0) || !std::isfinite(spec.pivot_distance)) {
    throw InputError("pivot_distance_m", number_text(spec.pivot_distance), "must be 0 (free) or a length in m");
  }
  if (spec.samples < 36 || spec.check_factor < 1) throw InputError("samples", number_text(spec.samples), "too few");
}

// The geometry is solved with L = 1 and scaled at the end.
UnitCamProblem unit_problem(const CamSpec& spec) {
  UnitCamProblem p;
  p.sigma = -spec.crank_direction * spec.cam_direction;
  p.alpha_max = spec.alpha_max;
  p.roller_ratio = spec.roller_ratio;
  p.kappa_max = geometry::max_convex_pitch_curvature(spec.roller_ratio, spec.undercut_margin_ratio, 1.0);
  p.box = spec.box_half_width_ratio;
  p.target = spec.objective == CamObjective::kPrimeRadius ? p.b0 : Point2{0.0, 0.0};
  return p;
}

CamSamples sample_follower(const CamProfile& follower, int n) {
  CamSamples out;
  out.state = follower_states(follower, n);
  for (int i = 0; i < n; ++i) out.theta.push_back(kTwoPi * i / n);
  return out;
}

double half_amplitude(const CamSamples& samples) {
  double lo = INFINITY, hi = -INFINITY;
  for (const FollowerState& s : samples.state) {
    lo = std::min(lo, s.psi);
    hi = std::max(hi, s.psi);
  }
  return (hi - lo) / 2;
}

// The smallest alpha_max with a non-empty region, from the computation
// itself (bisection on the exact region); none up to kMaxAlphaMaxDeg: nullopt.
std::optional<double> smallest_feasible_alpha(const UnitCamProblem& p, const CamSamples& samples) {
  const auto feasible = [&](double alpha) {
    return geometry::permissible_region(1.0, p.sigma, alpha, samples.state, p.box, p.target).feasible;
  };
  double a_lo = p.alpha_max, a_hi = deg_to_rad(kMaxAlphaMaxDeg);
  if (!feasible(a_hi)) return std::nullopt;
  for (int it = 0; it < kBisections; ++it) {
    const double mid = 0.5 * (a_lo + a_hi);
    (feasible(mid) ? a_hi : a_lo) = mid;
  }
  return a_hi;
}

void explain_empty_region(const UnitCamProblem& p, const CamSamples& samples, CamDesign* d) {
  const std::optional<double> alpha = smallest_feasible_alpha(p, samples);
  if (!alpha) {
    d->outcome = Outcome::infeasible("no cam exists for any alpha_max up to " + number_text(kMaxAlphaMaxDeg) + " deg");
    return;
  }
  d->outcome = Outcome::missed("alpha_max_deg", rad_to_deg(p.alpha_max), rad_to_deg(*alpha),
                               "the permissible region is empty for alpha_max " + number_text(rad_to_deg(p.alpha_max)) +
                                   " deg; the smallest feasible is " + number_text(rad_to_deg(*alpha)) +
                                   " deg (half the follower amplitude: " + number_text(rad_to_deg(d->half_amplitude)) + " deg)");
}

bool undercuts(const UnitCamProblem& p, Point2 c, const CamProfile& follower, const CamSamples& samples) {
  const geometry::CamSetup cam = p.cam(c);
  const std::vector<CamPeak> peaks = curvature_peaks(cam, follower, samples);
  return std::any_of(peaks.begin(), peaks.end(), [&](const CamPeak& k) { return k.value > p.kappa_max; });
}

// The curvature rows that come near the bound at c.
void seed_curvature(const UnitCamProblem& p, Point2 c, const CamSamples& samples, CamSamples* curvature) {
  const geometry::CamSetup cam = p.cam(c);
  for (size_t i = 0; i < samples.state.size(); ++i) {
    if (geometry::pitch_curvature(cam, samples.state[i]) > 0.3 * p.kappa_max) curvature->add(samples.theta[i], samples.state[i]);
  }
}

// The pressure lines that bound the exact region: the same feasible set.
CamSamples region_edges(const geometry::PermissibleRegion& region, const CamSamples& pressure) {
  CamSamples edges;
  for (const geometry::RegionLine& t : region.edges) {
    if (t.sample >= 0) edges.add(pressure.theta[static_cast<size_t>(t.sample)], pressure.state[static_cast<size_t>(t.sample)]);
  }
  return edges;
}

Point2 centroid(const std::vector<Point2>& polygon) {
  Point2 c{0, 0};
  for (const Point2& v : polygon) {
    c.x += v.x / static_cast<double>(polygon.size());
    c.y += v.y / static_cast<double>(polygon.size());
  }
  return c;
}

// The undercut-free centre nearest the target, by Ipopt from the region
// optimum *c on the region's edges and the curvature rows (an active-set
// start; the fine re-check adds what is missed). Ipopt's status and centre
// go to d; false, with the reason, when no start converges.
bool solve_undercut_free(const UnitCamProblem& p, const CamSamples& pressure, const CamSamples& curvature, Point2* c,
                         CamDesign* d) {
  const CamSamples edges = region_edges(d->region, pressure);
  Point2 ci = *c;
  solvers::SolveResult r = solve_cam_center(p, edges, &curvature, &ci);
  // From the region optimum Ipopt may find no way to the curvature bound;
  // points deeper in the (convex) region, towards its centroid and at a few
  // multiples of the cam's size, are larger cams with flatter pitch curves.
  const Point2 inner = centroid(d->region.polygon);
  const double inward = std::hypot(inner.x - c->x, inner.y - c->y);
  const double size = std::hypot(c->x - p.target.x, c->y - p.target.y);
  for (double s : {0.25, 1.0, 4.0}) {
    if (r.converged || !(inward > 0) || s * size > inward) break;
    const double t = s * size / inward;
    ci = {c->x + t * (inner.x - c->x), c->y + t * (inner.y - c->y)};
    r = solve_cam_center(p, edges, &curvature, &ci);
  }
  d->ipopt_status = r.status;
  d->ipopt_center = ci;
  if (!r.converged) {
    d->outcome = Outcome::solver_failure("the undercut-free cam could not be found (Ipopt: " + r.status + ")");
    return false;
  }
  *c = ci;
  return true;
}

// Adds the fine samples that c violates (pressure, and curvature when it is
// imposed) to the constraint sets; false when there are none.
bool add_fine_violations(const UnitCamProblem& p, Point2 c, const CamProfile& follower, const CamSamples& fine,
                         bool curvature_imposed, CamSamples* pressure, CamSamples* curvature) {
  const geometry::CamSetup cam = p.cam(c);
  bool added = false;
  for (size_t i = 0; i < fine.state.size(); ++i) {
    if (std::abs(geometry::pressure_angle(cam, fine.state[i])) > p.alpha_max + kAlphaTolerance) {
      pressure->add(fine.theta[i], fine.state[i]);
      added = true;
    }
    if (curvature_imposed && geometry::pitch_curvature(cam, fine.state[i]) > p.kappa_max * (1 + 1e-9)) {
      curvature->add(fine.theta[i], fine.state[i]);
      added = true;
    }
  }
  // And the extremes between the samples.
  for (const CamPeak& k : pressure_peaks(cam, follower, fine)) {
    if (k.value > p.alpha_max + kAlphaTolerance) {
      pressure->add(k.theta, k.state);
      added = true;
    }
  }
  if (curvature_imposed) {
    for (const CamPeak& k : curvature_peaks(cam, follower, fine)) {
      if (k.value > p.kappa_max * (1 + 1e-9)) {
        curvature->add(k.theta, k.state);
        added = true;
      }
    }
  }
  return added;
}

constexpr int kArcSteps = 128;

// The centre on the circle |C| = r (L = 1) in the region, nearest the
// direction of the roller at zero displacement; when it undercuts (and
// undercutting is not allowed), moved along its arc away from there to the
// first point that does not, by steps and then bisection. nullopt, with
// the reason in d, when the circle misses the region or no point of its
// arcs is free of undercut.
std::optional<Point2> centre_on_circle(const UnitCamProblem& p, bool allow_undercut, const CamProfile& follower,
                                       const CamSamples& fine, double r, CamDesign* d) {
  std::vector<CircleArc> arcs = arcs_in_region(d->region, r);
  const double toward = std::atan2(p.b0.y, p.b0.x);
  const auto sharp = [&](Point2 c) { return !allow_undercut && undercuts(p, c, follower, fine); };
  while (!arcs.empty()) {
    const ArcPoint start = *nearest_on_arcs(arcs, toward);
    if (!sharp(start.arc.at(start.angle))) return start.arc.at(start.angle);
    // Away from `toward` on both sides of the start, nearest first.
    for (int k = 1; k <= kArcSteps; ++k) {
      for (double end : {start.arc.to, start.arc.from}) {
        const double step = (end - start.angle) / kArcSteps;
        if (!(std::abs(step) > 0) || !(!sharp(start.arc.at(start.angle + k * step)))) continue;
        double bad = start.angle + (k - 1) * step, good = start.angle + k * step;
        for (int it = 0; it < 2 * kBisections; ++it) {
          const double mid = 0.5 * (bad + good);
          (sharp(start.arc.at(mid)) ? bad : good) = mid;
        }
        return start.arc.at(good);
      }
    }
    arcs.erase(std::find_if(arcs.begin(), arcs.end(), [&](const CircleArc& a) { return a.from == start.arc.from; }));
  }
  d->outcome = Outcome::infeasible("no cam centre at the fixed pivot distance (" + number_text(r) +
                                   " follower lengths) meets the pressure-angle limit" +
                                   (allow_undercut ? "" : " and the pitch radius bound"));
  return std::nullopt;
}

// The cam centre on the growing constraint sets: the exact region's
// optimum, moved by Ipopt onto the undercut bound when it undercuts,
// re-checked on the fine sampling until nothing is violated (at most
// kMaxRounds). Region, rounds and which problem was solved go to d;
// nullopt, with the reason, when there is no cam.
std::optional<Point2> refined_center(const UnitCamProblem& p, bool allow_undercut, double fixed_radius,
                                     const CamProfile& follower, const CamSamples& base, const CamSamples& fine,
                                     CamSamples* pressure, CamSamples* curvature, CamDesign* d) {
  bool curvature_seeded = false;
  Point2 c;
  for (d->refinement_rounds = 0;; ++d->refinement_rounds) {
    d->region = geometry::permissible_region(1.0, p.sigma, p.alpha_max, pressure->state, p.box, p.target);
    if (!d->region.feasible) {
      explain_empty_region(p, base, d);
      return std::nullopt;
    }
    d->region_optimum = d->region.closest.point;
    c = d->region_optimum;
    d->same_problem = true;
    if (fixed_radius > 0) {
      const std::optional<Point2> on = centre_on_circle(p, allow_undercut, follower, fine, fixed_radius, d);
      if (!on) return std::nullopt;
      c = *on;
      d->same_problem = false;
      if (!add_fine_violations(p, c, follower, fine, !allow_undercut, pressure, curvature) ||
          d->refinement_rounds + 1 >= kMaxRounds) {
        return c;
      }
      continue;
    }
    const bool curvature_imposed = !allow_undercut && undercuts(p, c, follower, fine);
    if (curvature_imposed) {
      d->same_problem = false;
      if (!curvature_seeded) seed_curvature(p, c, base, curvature);
      curvature_seeded = true;
      if (!solve_undercut_free(p, *pressure, *curvature, &c, d)) return std::nullopt;
    }
    if (!add_fine_violations(p, c, follower, fine, curvature_imposed, pressure, curvature) ||
        d->refinement_rounds + 1 >= kMaxRounds) {
      return c;
    }
  }
}

// Independent check of the exact optimum c, once, on the final sample set:
// Ipopt over every sampled constraint, started twice as far from the target
// as CGAL's answer and off its line, so it has to find its own way back.
void cross_check(const UnitCamProblem& p, const CamSamples& pressure, Point2 c, CamDesign* d) {
  const Point2& t = p.target;
  Point2 ci{t.x + 2.0 * (c.x - t.x) + 0.3 * (c.y - t.y), t.y + 2.0 * (c.y - t.y) - 0.3 * (c.x - t.x)};
  const solvers::SolveResult r = solve_cam_center(p, pressure, nullptr, &ci);
  d->ipopt_status = r.status;
  d->ipopt_center = ci;
  d->cgal_ipopt_difference = std::hypot(ci.x - c.x, ci.y - c.y);
}

}  // namespace

const char* to_string(CamObjective o) { return o == CamObjective::kPivotDistance ? "pivot-distance" : "prime-radius"; }

geometry::FollowerState follower_state(const CamProfile& p, double theta) {
  const double x = rad_to_deg(theta);
  FollowerState s;
  s.psi = deg_to_rad(p(x));
  s.dpsi = p(x, 1);                   // deg/deg = rad/rad
  s.ddpsi = rad_to_deg(p(x, 2));      // deg/deg^2 -> 1/rad
  return s;
}

std::vector<FollowerState> follower_states(const CamProfile& p, int n) {
  std::vector<FollowerState> out;
  for (int i = 0; i < n; ++i) out.push_back(follower_state(p, kTwoPi * i / n));
  return out;
}

Point2 to_physical(Point2 d, int crank_direction) { return crank_direction > 0 ? Point2{d.x, -d.y} : d; }

CamDesign design_cam(const CamSpec& spec) {
  check_spec(spec);
  const UnitCamProblem p = unit_problem(spec);
  const double L = spec.follower_length;
  CamDesign d;
  d.sigma_design = p.sigma;
  d.roller_radius = p.roller_ratio * L;
  const CamSamples base = sample_follower(spec.follower, spec.samples);
  const CamSamples fine = sample_follower(spec.follower, spec.samples * spec.check_factor);
  d.half_amplitude = half_amplitude(fine);
  CamSamples pressure = base, curvature;
  const std::optional<Point2> c = refined_center(p, spec.allow_undercut, spec.pivot_distance / L, spec.follower, base, fine, &pressure,
                                                  &curvature, &d);
  if (!c) return d;
  if (d.same_problem && spec.cross_check) cross_check(p, pressure, *c, &d);
  measure_cam(p, spec.follower, fine, *c, L, spec.crank_direction, &d);
  d.active = binding_constraints(p, d.region, d.same_problem, pressure, curvature, *c);
  // At a fixed pivot distance the circle holds the centre too, wherever it sits on it.
  if (spec.pivot_distance > 0) d.active.push_back({"pivot_distance", rad_to_deg(std::atan2(d.center.y, d.center.x))});
  draw_cam(p, base, *c, L, spec.crank_direction, &d);
  d.outcome = Outcome::success();
  return d;
}

}  // namespace synth::problems
