#include "problems/cam_design.h"

#include <ceres/ceres.h>

#include <algorithm>
#include <cmath>
#include <sstream>

#include "common/input_error.h"
#include "common/number_text.h"
#include "common/units.h"
#include "solvers/constrained_lsq.h"

namespace synth::problems {
namespace {

using geometry::FollowerState;
using geometry::Point2;

// The geometry is solved with L = 1 and scaled at the end.
constexpr double kUnit = 1.0;
constexpr double kAlphaTolerance = 1e-7;  // rad, fine re-check
constexpr int kMaxRounds = 6;
constexpr int kBisections = 24;

struct TargetResidual {
  double tx, ty;
  template <typename T>
  bool operator()(const T* c, T* r) const {
    r[0] = c[0] - tx;
    r[1] = c[1] - ty;
    return true;
  }
};

struct PressureRows {
  Point2 u1, u2;
  template <typename T>
  bool operator()(const T* c, T* out) const {
    out[0] = u1.x * c[0] + u1.y * c[1];
    out[1] = u2.x * c[0] + u2.y * c[1];
    return true;
  }
};

// Signed pitch curvature as a function of the cam centre (geometry/cam.h).
struct CurvatureRow {
  FollowerState s;
  int sigma;
  template <typename T>
  bool operator()(const T* c, T* out) const {
    return geometry::pitch_curvature_of(kUnit, sigma, T(s.psi), T(s.dpsi), T(s.ddpsi), c, out);
  }
};

double wrap_deg(double rad) {
  double d = std::fmod(rad_to_deg(rad), 360.0);
  return d < 0 ? d + 360.0 : d;
}

struct SampleSet {
  std::vector<double> theta;
  std::vector<FollowerState> state;
  void add(double t, const FollowerState& s) {
    theta.push_back(t);
    state.push_back(s);
  }
};

// Cam centre minimizing |C - target| under the sampled pressure constraints
// and, with `curvature`, the pitch-curvature bound. Units of L.
solvers::SolveResult solve_with_ipopt(const SampleSet& pressure, const SampleSet* curvature, int sigma, double alpha,
                                      double kappa_max, Point2 target, Point2* c) {
  double x[2] = {c->x, c->y};
  solvers::ConstrainedLeastSquares problem;
  const int b = problem.add_block(x, 2);
  problem.add_residual(new ceres::AutoDiffCostFunction<TargetResidual, 2, 2>(new TargetResidual{target.x, target.y}), {b});
  for (const FollowerState& s : pressure.state) {
    const geometry::PressureHalfPlanes h = geometry::pressure_half_planes(kUnit, sigma, alpha, s);
    problem.add_constraint(new ceres::AutoDiffCostFunction<PressureRows, 2, 2>(new PressureRows{h.u_upper, h.u_lower}),
                           {b}, {-solvers::kUnbounded, h.r}, {h.r, solvers::kUnbounded});
  }
  if (curvature) {
    for (const FollowerState& s : curvature->state) {
      problem.add_constraint(new ceres::AutoDiffCostFunction<CurvatureRow, 1, 2>(new CurvatureRow{s, sigma}), {b},
                             {-solvers::kUnbounded}, {kappa_max});
    }
  }
  solvers::IpoptOptions o;
  o.tolerance = 1e-12;
  o.feasibility_tolerance = 1e-12;
  o.bound_relax_factor = 0.0;
  const solvers::SolveResult r = solvers::solve_with_ipopt(problem, o);
  *c = {x[0], x[1]};
  return r;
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
  if (!(spec.alpha_max > 0.0 && spec.alpha_max < kPi / 2)) {
    throw InputError("alpha_max_deg", number_text(rad_to_deg(spec.alpha_max)), "must be between 0 and 90 deg (exclusive)");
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
  if (spec.samples < 36 || spec.check_factor < 1) throw InputError("samples", number_text(spec.samples), "too few");
  const double L = spec.follower_length;
  const double rr = spec.roller_ratio;  // roller radius in units of L
  const int sigma = -spec.crank_direction * spec.cam_direction;
  const double alpha = spec.alpha_max;
  const double box = spec.box_half_width_ratio;
  const double kappa_max = 1.0 / std::max(1e-12, rr * (1.0 + spec.undercut_margin_ratio));
  const Point2 b0{kUnit, 0.0};
  const Point2 target = spec.objective == CamObjective::kPrimeRadius ? b0 : Point2{0.0, 0.0};

  CamDesign d;
  d.sigma_design = sigma;
  d.roller_radius = rr * L;
  const int n = spec.samples, nf = spec.samples * spec.check_factor;
  SampleSet base, fine;
  for (int i = 0; i < n; ++i) base.add(kTwoPi * i / n, follower_state(spec.follower, kTwoPi * i / n));
  for (int i = 0; i < nf; ++i) fine.add(kTwoPi * i / nf, follower_state(spec.follower, kTwoPi * i / nf));
  double lo = INFINITY, hi = -INFINITY;
  for (const FollowerState& s : fine.state) {
    lo = std::min(lo, s.psi);
    hi = std::max(hi, s.psi);
  }
  d.half_amplitude = (hi - lo) / 2;

  SampleSet pressure = base, curvature;
  bool curvature_seeded = false;
  Point2 c;
  for (d.refinement_rounds = 0;; ++d.refinement_rounds) {
    d.region = geometry::permissible_region(kUnit, sigma, alpha, pressure.state, box, target);
    if (!d.region.feasible) {
      // The smallest alpha_max with a non-empty region, from the computation itself.
      double a_lo = alpha, a_hi = deg_to_rad(89.9);
      if (!geometry::permissible_region(kUnit, sigma, a_hi, base.state, box, target).feasible) {
        d.smallest_feasible_alpha = NAN;
        d.infeasible_reason = "no cam exists for any alpha_max below 89.9 deg";
        return d;
      }
      for (int it = 0; it < kBisections; ++it) {
        const double mid = 0.5 * (a_lo + a_hi);
        (geometry::permissible_region(kUnit, sigma, mid, base.state, box, target).feasible ? a_hi : a_lo) = mid;
      }
      d.smallest_feasible_alpha = a_hi;
      d.infeasible_reason = "the permissible region is empty for alpha_max " + number_text(rad_to_deg(alpha)) +
                            " deg; the smallest feasible is " + number_text(rad_to_deg(a_hi)) +
                            " deg (half the follower amplitude: " + number_text(rad_to_deg(d.half_amplitude)) + " deg)";
      return d;
    }
    d.region_optimum = d.region.closest.point;
    c = d.region_optimum;
    d.same_problem = true;
    bool curvature_imposed = false;
    if (!spec.allow_undercut) {
      bool violates = false;
      for (const FollowerState& s : fine.state) {
        geometry::CamSetup cam{kUnit, rr, sigma, c};
        violates |= geometry::pitch_curvature(cam, s) > kappa_max;
      }
      if (violates) {
        curvature_imposed = true;
        d.same_problem = false;
        // Active-set start: the pressure lines that bound the exact region
        // (the same feasible set), and the curvature rows that come near the
        // bound at the region optimum; the fine re-check adds what is missed.
        SampleSet edges;
        for (const geometry::RegionLine& t : d.region.edges) {
          if (t.sample >= 0) edges.add(pressure.theta[static_cast<size_t>(t.sample)], pressure.state[static_cast<size_t>(t.sample)]);
        }
        if (!curvature_seeded) {
          geometry::CamSetup cam{kUnit, rr, sigma, c};
          for (size_t i = 0; i < base.state.size(); ++i) {
            if (geometry::pitch_curvature(cam, base.state[i]) > 0.3 * kappa_max) curvature.add(base.theta[i], base.state[i]);
          }
          curvature_seeded = true;
        }
        Point2 ci = c;
        solvers::SolveResult r = solve_with_ipopt(edges, &curvature, sigma, alpha, kappa_max, target, &ci);
        // From the region optimum Ipopt may find no way to the curvature
        // bound; points deeper in the (convex) region, towards its centroid
        // and at a few multiples of the cam's size, are larger cams with
        // flatter pitch curves.
        Point2 centroid{0, 0};
        for (const Point2& v : d.region.polygon) {
          centroid.x += v.x / static_cast<double>(d.region.polygon.size());
          centroid.y += v.y / static_cast<double>(d.region.polygon.size());
        }
        const double inward = std::hypot(centroid.x - c.x, centroid.y - c.y);
        const double size = std::hypot(c.x - target.x, c.y - target.y);
        for (double s : {0.25, 1.0, 4.0}) {
          if (r.converged || !(inward > 0) || s * size > inward) break;
          const double t = s * size / inward;
          ci = {c.x + t * (centroid.x - c.x), c.y + t * (centroid.y - c.y)};
          r = solve_with_ipopt(edges, &curvature, sigma, alpha, kappa_max, target, &ci);
        }
        d.ipopt_status = r.status;
        d.ipopt_center = ci;
        if (!r.converged) {
          d.infeasible_reason = "the undercut-free cam could not be found (Ipopt: " + r.status + ")";
          return d;
        }
        c = ci;
      }
    }
    // Re-check on the fine sampling; add what is violated and solve again.
    geometry::CamSetup cam{kUnit, rr, sigma, c};
    bool clean = true;
    for (size_t i = 0; i < fine.state.size(); ++i) {
      const double a = std::abs(geometry::pressure_angle(cam, fine.state[i]));
      if (a > alpha + kAlphaTolerance) {
        pressure.add(fine.theta[i], fine.state[i]);
        clean = false;
      }
      if (curvature_imposed && geometry::pitch_curvature(cam, fine.state[i]) > kappa_max * (1 + 1e-9)) {
        curvature.add(fine.theta[i], fine.state[i]);
        clean = false;
      }
    }
    if (clean || d.refinement_rounds + 1 >= kMaxRounds) break;
  }
  if (d.same_problem && spec.cross_check) {
    // Independent check of the exact optimum, once, on the final sample
    // set: Ipopt over every sampled constraint, started twice as far from
    // the target as CGAL's answer and off its line, so it has to find its
    // own way back.
    Point2 ci{target.x + 2.0 * (c.x - target.x) + 0.3 * (c.y - target.y),
              target.y + 2.0 * (c.y - target.y) - 0.3 * (c.x - target.x)};
    const solvers::SolveResult r = solve_with_ipopt(pressure, nullptr, sigma, alpha, kappa_max, target, &ci);
    d.ipopt_status = r.status;
    d.ipopt_center = ci;
    d.cgal_ipopt_difference = std::hypot(ci.x - c.x, ci.y - c.y);
  }

  // Figures on the fine sampling.
  geometry::CamSetup cam{kUnit, rr, sigma, c};
  d.center_design = {c.x * L, c.y * L};
  d.center = to_physical(d.center_design, spec.crank_direction);
  d.pivot_distance = std::hypot(c.x, c.y) * L;
  d.prime_radius = std::hypot(c.x - b0.x, c.y - b0.y) * L;
  d.base_radius = d.prime_radius - rr * L;
  d.min_pitch_radius = d.min_profile_radius = INFINITY;
  d.max_profile_radius = 0;
  d.min_convex_pitch_rho = INFINITY;
  for (size_t i = 0; i < fine.state.size(); ++i) {
    const FollowerState& s = fine.state[i];
    const double a = std::abs(geometry::pressure_angle(cam, s));
    if (a > d.max_pressure_angle) {
      d.max_pressure_angle = a;
      d.max_pressure_at_deg = wrap_deg(fine.theta[i]);
    }
    const Point2 p = geometry::pitch_point(cam, fine.theta[i], s);
    const Point2 q = geometry::profile_point(cam, fine.theta[i], s);
    d.min_pitch_radius = std::min(d.min_pitch_radius, std::hypot(p.x, p.y) * L);
    d.min_profile_radius = std::min(d.min_profile_radius, std::hypot(q.x, q.y) * L);
    d.max_profile_radius = std::max(d.max_profile_radius, std::hypot(q.x, q.y) * L);
    const double rho = geometry::pitch_radius(cam, s);
    if (rho >= 0 && rho < d.min_convex_pitch_rho) {  // convex, or where the pitch curve stops
      d.min_convex_pitch_rho = rho;
      d.min_convex_pitch_at_deg = wrap_deg(fine.theta[i]);
    }
  }
  d.min_convex_profile_rho = d.min_convex_pitch_rho - rr;
  d.undercut = d.min_convex_pitch_rho <= rr;
  d.positive_base = d.base_radius > 0;
  d.min_convex_pitch_rho *= L;
  d.min_convex_profile_rho *= L;
  d.max_pressure_angle = std::min(d.max_pressure_angle, kPi);
  // Which constraints hold the design.
  auto kind_of = [&](const geometry::RegionLine& t) -> CamActive {
    if (t.sample < 0) return {"clip_box", 0.0};
    const FollowerState& s = pressure.state[static_cast<size_t>(t.sample)];
    return {s.dpsi >= 0 ? "pressure_rise" : "pressure_return", wrap_deg(pressure.theta[static_cast<size_t>(t.sample)])};
  };
  if (d.same_problem) {
    for (const geometry::RegionLine& t : d.region.closest.active) d.active.push_back(kind_of(t));
  } else {
    for (size_t i = 0; i < pressure.state.size(); ++i) {
      if (std::abs(std::abs(geometry::pressure_angle(cam, pressure.state[i])) - alpha) < 1e-7) {
        d.active.push_back({pressure.state[i].dpsi >= 0 ? "pressure_rise" : "pressure_return", wrap_deg(pressure.theta[i])});
      }
    }
    for (size_t i = 0; i < curvature.state.size(); ++i) {
      if (std::abs(geometry::pitch_curvature(cam, curvature.state[i]) - kappa_max) < 1e-6 * kappa_max) {
        d.active.push_back({"undercut", wrap_deg(curvature.theta[i])});
      }
    }
  }
  // One entry per constraint and place (refinement may add near-duplicates).
  std::vector<CamActive> unique;
  for (const CamActive& a : d.active) {
    const bool seen = std::any_of(unique.begin(), unique.end(), [&](const CamActive& u) {
      return u.kind == a.kind && std::abs(std::remainder(u.cam_deg - a.cam_deg, 360.0)) < 0.5;
    });
    if (!seen) unique.push_back(a);
  }
  d.active = unique;
  // Envelopes of the binding line families (design frame, metres).
  for (const FollowerState& s : base.state) {
    if (std::abs(s.dpsi) < 1e-6) continue;
    const int sign = sigma * s.dpsi > 0 ? 1 : -1;
    const Point2 e = geometry::pressure_envelope(kUnit, sigma, alpha, sign, s);
    if (!(std::abs(e.x) < box && std::abs(e.y) < box)) continue;
    (s.dpsi > 0 ? d.rise_envelope : d.return_envelope).push_back({e.x * L, e.y * L});
  }
  for (size_t i = 0; i < base.state.size(); ++i) {
    const Point2 p = geometry::pitch_point(cam, base.theta[i], base.state[i]);
    const Point2 q = geometry::profile_point(cam, base.theta[i], base.state[i]);
    d.pitch_curve.push_back(to_physical({p.x * L, p.y * L}, spec.crank_direction));
    d.profile.push_back(to_physical({q.x * L, q.y * L}, spec.crank_direction));
  }
  d.feasible = true;
  return d;
}

}  // namespace synth::problems
