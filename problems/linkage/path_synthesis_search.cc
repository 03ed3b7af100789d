#include "problems/linkage/path_synthesis_search.h"

#include <algorithm>
#include <cmath>
#include <complex>
#include <sstream>

#include "common/splitmix_rng.h"
#include "common/units.h"
#include "geometry/cognates.h"
#include "geometry/crank_match.h"
#include "geometry/ordered_match.h"
#include "problems/linkage/design_continuation.h"
#include "problems/linkage/motion_bands.h"

namespace synth::problems {
namespace {

using geometry::FourBar;
using geometry::Point2;

using Rng = SplitMixRng;

// A random crank-rocker with unit crank whose transmission angle stays in range.
FourBar random_shape(Rng& rng, double min_transmission) {
  const double cmu = std::cos(min_transmission);
  for (;;) {
    FourBar fb;
    fb.p[geometry::kCrank] = 1.0;
    fb.p[geometry::kCoupler] = rng.log_uniform(1.2, 8.0);
    fb.p[geometry::kRocker] = rng.log_uniform(1.2, 8.0);
    fb.p[geometry::kFrame] = rng.log_uniform(1.2, 8.0);
    fb.p[geometry::kPointDistance] = rng.log_uniform(0.3, 12.0);
    fb.p[geometry::kPointAngle] = rng.uniform(-kPi, kPi);
    fb.branch = rng.uniform(0.0, 1.0) < 0.5 ? 1 : -1;
    double lo = 0, hi = 0;
    if (geometry::transmission_range(fb, &lo, &hi) && std::cos(lo) <= cmu && std::cos(hi) >= -cmu) return fb;
  }
}

struct Sampled {
  std::vector<Point2> pts;
  std::vector<bool> valid;
};

Sampled sample(const FourBar& fb, int m) {
  Sampled s;
  for (const geometry::CurveSample& c : geometry::sample_coupler_curve(fb, m)) {
    s.pts.push_back({c.x, c.y});
    s.valid.push_back(c.valid);
  }
  return s;
}

// Best similarity z, t mapping matched curve points onto the targets.
void similarity_fit(const std::vector<Point2>& from, const std::vector<Point2>& to, std::complex<double>* z,
                    std::complex<double>* t) {
  using Cx = std::complex<double>;
  Cx mf = 0, mt = 0;
  for (size_t i = 0; i < from.size(); ++i) {
    mf += Cx(from[i].x, from[i].y);
    mt += Cx(to[i].x, to[i].y);
  }
  mf /= static_cast<double>(from.size());
  mt /= static_cast<double>(from.size());
  Cx num = 0;
  double den = 0;
  for (size_t i = 0; i < from.size(); ++i) {
    const Cx f = Cx(from[i].x, from[i].y) - mf, g = Cx(to[i].x, to[i].y) - mt;
    num += g * std::conj(f);
    den += std::norm(f);
  }
  *z = den > 0 ? num / den : Cx(1, 0);
  *t = mt - *z * mf;
}

// Places a unit shape on the targets: several initial rotations, each
// refined by ordered matching and similarity fits; returns the best.
bool place_on_targets(const SynthesisSpec& spec, const FourBar& shape, FourBar* placed) {
  using Cx = std::complex<double>;
  constexpr int kRotations = 8, kRefits = 2;
  // Ordered matching gives every target its own sample: at least two per target.
  const int coarse = std::max(120, 2 * static_cast<int>(spec.targets.size()));
  const Sampled curve = sample(shape, coarse);
  Cx cc = 0, tc = 0;
  double cs = 0, ts = 0;
  int nv = 0;
  for (size_t k = 0; k < curve.pts.size(); ++k) {
    if (!curve.valid[k]) continue;
    cc += Cx(curve.pts[k].x, curve.pts[k].y);
    ++nv;
  }
  if (nv < static_cast<int>(spec.targets.size())) return false;
  cc /= static_cast<double>(nv);
  for (const Point2& q : spec.targets) tc += Cx(q.x, q.y);
  tc /= static_cast<double>(spec.targets.size());
  for (size_t k = 0; k < curve.pts.size(); ++k) {
    if (curve.valid[k]) cs += std::norm(Cx(curve.pts[k].x, curve.pts[k].y) - cc);
  }
  for (const Point2& q : spec.targets) ts += std::norm(Cx(q.x, q.y) - tc);
  const double scale = std::sqrt((ts / static_cast<double>(spec.targets.size())) / (cs / nv));
  const size_t shape_violations = check_shape(spec, shape).size();  // the same for every placement
  double best = std::numeric_limits<double>::infinity();
  for (int r = 0; r < kRotations; ++r) {
    Cx z = std::polar(scale, kTwoPi * r / kRotations);
    Cx t = tc - z * cc;
    for (int it = 0; it <= kRefits; ++it) {
      std::vector<Point2> moved(curve.pts.size());
      for (size_t k = 0; k < curve.pts.size(); ++k) {
        const Cx p = z * Cx(curve.pts[k].x, curve.pts[k].y) + t;
        moved[k] = {p.real(), p.imag()};
      }
      const geometry::OrderedMatch m = geometry::match_in_order(moved, curve.valid, spec.targets, 10);
      if (!m.ok) break;
      if (it == kRefits) {
        const FourBar candidate = geometry::transformed(shape, z, t);
        // Prefer placements whose pivots already sit where they must.
        const double cost =
            m.cost * (1.0 + static_cast<double>(shape_violations + check_placement(spec, candidate).size()));
        if (cost < best) {
          best = cost;
          *placed = candidate;
        }
        break;
      }
      std::vector<Point2> from;
      for (int k : m.sample) from.push_back(curve.pts[static_cast<size_t>(k)]);
      similarity_fit(from, spec.targets, &z, &t);
    }
  }
  return std::isfinite(best);
}

// Pulls a start into the variable bounds (Ceres requires a feasible start).
void clamp_to_bounds(const SynthesisSpec& spec, FourBar* fb) {
  for (int k : {geometry::kCrank, geometry::kCoupler, geometry::kRocker, geometry::kFrame, geometry::kPointDistance}) {
    fb->p[static_cast<size_t>(k)] = std::clamp(fb->p[static_cast<size_t>(k)], spec.min_link, spec.max_link);
  }
  for (int axis : {0, 1}) {
    const PivotBounds b = pivot_bounds(spec, axis);
    double& v = fb->p[axis == 0 ? geometry::kPivotX : geometry::kPivotY];
    v = std::clamp(v, b.lo, b.hi);
  }
}

struct Candidate {
  LinkageState state;
  double score = 0;  // stage-1 objective (Eq. 2.16 plus leftover penalty)
};

constexpr double kInf = std::numeric_limits<double>::infinity();

double weighted_sum_distance(const SynthesisSpec& spec, const LinkageEvaluation& ev) {
  double s = 0;
  for (size_t i = 0; i < ev.distance.size(); ++i) s += spec.weights[i] * ev.distance[i];
  return s;
}

constexpr int kExploreIterations = 100;  // a stage-1 fit in all
constexpr int kProbeIterations = 30;     // first part, which every start gets
constexpr double kKeptFraction = 0.3;    // of the probes, continued to the full count

// Stage-1 fit from c->state: Eq. 2.16 with the linkage and order constraints,
// one penalty round (stage 1 only ranks starts; stage 2 enforces every
// constraint). Sets c->score; false if the solve failed.
bool explore_fit(const SynthesisSpec& spec, int iterations, Candidate* c) {
  solvers::ConstrainedLeastSquares problem =
      build_path_problem(spec, Objective::kDistance, ConstraintSet::kLinkageAndOrder, &c->state);
  solvers::CeresOptions o;
  o.max_iterations = iterations;
  o.penalty_rounds = 1;
  const solvers::SolveResult r = solvers::solve_with_ceres(problem, o);
  if (!r.converged) return false;
  c->score = weighted_mean_square_distance(spec, c->state) + r.max_violation * spec.length_scale * spec.length_scale;
  return std::isfinite(c->score);
}

bool distinct(const std::vector<Candidate>& kept, const Candidate& c) {
  for (const Candidate& k : kept) {
    if (std::abs(k.score - c.score) <= 1e-6 * std::max(k.score, 1e-12) &&
        std::abs(k.state.linkage.crank() - c.state.linkage.crank()) < 1e-6) {
      return false;
    }
  }
  return true;
}

}  // namespace

bool match_targets(const SynthesisSpec& spec, int samples, LinkageState* state) {
  const geometry::CrankMatch m =
      geometry::match_crank_angles(geometry::sample_coupler_curve(state->linkage, samples), spec.targets, 24);
  if (!m.ok) return false;
  state->direction = m.direction;
  state->theta = m.theta;
  return true;
}

solvers::SolveResult solve_local(const SynthesisSpec& spec, Objective objective, ConstraintSet constraints,
                                 solvers::Backend backend, LinkageState* state, int max_iterations) {
  solvers::ConstrainedLeastSquares problem = build_path_problem(spec, objective, constraints, state);
  return solvers::solve_with(backend, problem, max_iterations);
}

SynthesisSpec reweighted_for_sum(const SynthesisSpec& spec, const LinkageEvaluation& ev) {
  SynthesisSpec s = spec;
  const double floor = 0.05 * ev.sum_distance / static_cast<double>(ev.distance.size());
  for (size_t i = 0; i < s.weights.size(); ++i) s.weights[i] = spec.weights[i] / std::max(ev.distance[i], floor);
  return s;
}

bool polish_sum_of_distances(const SynthesisSpec& spec, solvers::Backend backend, int rounds, double min_gain, LinkageState* state,
                             std::string* status) {
  LinkageEvaluation ev = evaluate_linkage(spec, *state);
  if (!ev.feasible()) return false;
  double sum = weighted_sum_distance(spec, ev);
  bool lowered = false;
  for (int k = 0; k < rounds; ++k) {
    const SynthesisSpec s = reweighted_for_sum(spec, ev);
    LinkageState next = *state;
    const solvers::SolveResult sr = solve_local(s, Objective::kDistance, ConstraintSet::kAll, backend, &next);
    LinkageEvaluation e = evaluate_linkage(spec, next);
    const double next_sum = e.feasible() ? weighted_sum_distance(spec, e) : kInf;
    if (!(next_sum < sum * (1 - min_gain))) break;
    sum = next_sum;
    ev = std::move(e);
    *state = next;
    if (status) *status = sr.status;
    lowered = true;
  }
  return lowered;
}

namespace {

// Stage 1: random shapes placed on the targets and fitted; the `refine`
// best distinct fits.
std::vector<Candidate> explore(const SynthesisSpec& spec, const SearchOptions& options, const std::string& label,
                               SearchResult* result) {
  Rng rng(options.seed);
  std::vector<Candidate> pool;
  for (int s = 0; s < options.starts; ++s) {
    FourBar placed;
    if (!place_on_targets(spec, random_shape(rng, spec.min_transmission), &placed)) continue;
    // Where the placed linkage breaks a linkage condition (pivot region, size),
    // its crank cognate traces the same curve and may meet it.
    const size_t own = check_linkage(spec, placed).size();
    if (own > 0) {
      const FourBar cognate = geometry::roberts_cognates(placed, 0.0).crank_cognate.linkage;
      if (check_linkage(spec, cognate).size() < own) placed = cognate;
    }
    clamp_to_bounds(spec, &placed);
    Candidate c;
    c.state.linkage = placed;
    if (!match_targets(spec, std::max(240, 4 * static_cast<int>(spec.targets.size())), &c.state)) continue;
    ++result->local_solves;
    if (explore_fit(spec, kProbeIterations, &c)) pool.push_back(std::move(c));
    if ((s + 1) % 50 == 0 && options.progress) {
      std::ostringstream m;
      m << label << "stage 1: " << (s + 1) << "/" << options.starts << " starts";
      options.progress(m.str());
    }
  }
  // Successive halving: only the most promising probes get the rest of
  // their iterations (every stage-1 solve runs to its cap, so this is where
  // stage 1's time goes).
  std::stable_sort(pool.begin(), pool.end(), [](const Candidate& a, const Candidate& b) { return a.score < b.score; });
  const size_t kept = std::min(pool.size(), std::max(static_cast<size_t>(std::ceil(kKeptFraction * pool.size())),
                                                     static_cast<size_t>(3 * options.refine)));
  for (size_t k = 0; k < kept; ++k) {
    if (!explore_fit(spec, kExploreIterations - kProbeIterations, &pool[k])) pool[k].score = kInf;
  }
  std::stable_sort(pool.begin(), pool.end(), [](const Candidate& a, const Candidate& b) { return a.score < b.score; });
  std::vector<Candidate> chosen;
  for (const Candidate& c : pool) {
    if (static_cast<int>(chosen.size()) >= options.refine) break;
    if (distinct(chosen, c)) chosen.push_back(c);
  }
  return chosen;
}

struct Refined {
  LinkageState state;
  std::string status;
  bool cognate = false;
  int start = 0;  // with a cam proxy: which design of the search without it was walked
};

void polish_sum(const SynthesisSpec& spec, solvers::Backend backend, Refined* r) {
  polish_sum_of_distances(spec, backend, kSearchPolishRounds, kSearchPolishGain, &r->state, &r->status);
}

// Keeps the best design seen: feasible before infeasible, then fewer
// violations, then the objective.
class Best {
 public:
  Best(const SynthesisSpec& spec, Objective objective, SearchResult* result)
      : spec_(spec), objective_(objective), result_(result) {}
  void consider(const Refined& r) {
    LinkageEvaluation ev = evaluate_linkage(spec_, r.state);
    const double value = objective_ == Objective::kJoints ? mean_square_joint_z(spec_, r.state)
                         : objective_ == Objective::kSum  ? weighted_sum_distance(spec_, ev)
                                                          : weighted_mean_square_distance(spec_, r.state);
    if (ev.feasible()) ++result_->feasible_designs;
    const bool better = ev.feasible() ? (!result_->found() || value < value_)
                                      : (!result_->found() && (ev.violations.size() < violations_ ||
                                                             (ev.violations.size() == violations_ && value < value_)));
    if (have_ && !better) return;
    have_ = true;
    value_ = value;
    violations_ = ev.violations.size();
    result_->design = r.state;
    result_->evaluation = std::move(ev);
    result_->outcome = linkage_outcome(result_->evaluation);
    result_->solver_status = r.status;
    result_->from_cognate = r.cognate;
  }

 private:
  const SynthesisSpec& spec_;
  Objective objective_;
  SearchResult* result_;
  bool have_ = false;
  double value_ = kInf;
  size_t violations_ = std::numeric_limits<size_t>::max();
};

// Stage 2: every constraint, from each chosen design and, where the design
// breaks a linkage condition its crank cognate may meet, that cognate.
std::vector<Refined> refine(const SynthesisSpec& spec, const SearchOptions& options, const std::vector<Candidate>& chosen,
                            const std::string& label, SearchResult* result, Best* best) {
  std::vector<Refined> out;
  int feasible = 0;
  double best_j = kInf;  // of this stage's own designs
  for (size_t k = 0; k < chosen.size(); ++k) {
    std::vector<Refined> starts{{chosen[k].state, "", false}};
    const geometry::CognatePair cog = geometry::roberts_cognates(chosen[k].state.linkage, chosen[k].state.theta[0]);
    LinkageState alt = chosen[k].state;
    alt.linkage = cog.crank_cognate.linkage;
    for (double& t : alt.theta) t += cog.crank_cognate.phase;
    const size_t own = check_linkage(spec, chosen[k].state.linkage).size();
    if (own > 0 && check_linkage(spec, alt.linkage).size() <= own) {
      clamp_to_bounds(spec, &alt.linkage);
      starts.push_back({alt, "", true});
    }
    for (Refined& r : starts) {
      r.status = solve_local(spec, Objective::kDistance, ConstraintSet::kAll, options.backend, &r.state).status;
      ++result->local_solves;
      if (options.objective == Objective::kSum) polish_sum(spec, options.backend, &r);
      if (options.objective == Objective::kJoints && evaluate_linkage(spec, r.state).feasible()) {
        LinkageState j = r.state;
        const solvers::SolveResult rj = solve_local(spec, Objective::kJoints, ConstraintSet::kAll, options.backend, &j);
        ++result->local_solves;
        if (evaluate_linkage(spec, j).feasible()) {
          r.state = j;
          r.status = rj.status;
        }
      }
      if (best) best->consider(r);
      if (options.progress) {
        const LinkageEvaluation ev = evaluate_linkage(spec, r.state);
        if (ev.feasible()) {
          ++feasible;
          best_j = std::min(best_j, ev.sum_distance);
        }
      }
      out.push_back(r);
    }
    if (options.progress) {
      std::ostringstream m;
      m << label << "stage 2: " << (k + 1) << "/" << chosen.size() << " refined, " << feasible
        << " feasible, best J = " << (feasible > 0 ? best_j : std::nan(""));
      options.progress(m.str());
    }
  }
  return out;
}

// The continuation from a relaxed problem to the requested one: a design
// of the relaxed problem (pivot region widened, no lag limit) is walked to
// the requested limits, each step solved (Ipopt) from the last. The lag
// limit is tightened from the design's own lag range in steps of at most
// kLagStep, the region's bounds moved in kRegionSteps. The direct search
// under tight limits misses basins this reaches, and the reverse.
constexpr double kLagStep = deg_to_rad(3.0);
constexpr int kRegionSteps = 5;
constexpr double kRegionRelaxation = 0.65;  // of the path's diagonal, outward on every finite side

PivotRegion relaxed_region(const SynthesisSpec& spec) {
  PivotRegion r = spec.region;
  const double d = kRegionRelaxation * spec.length_scale;
  r.x_min -= d;
  r.x_max += d;
  r.y_min -= d;
  r.y_max += d;
  return r;
}

bool restricted(const PivotRegion& r) {
  return std::isfinite(r.x_min) || std::isfinite(r.x_max) || std::isfinite(r.y_min) || std::isfinite(r.y_max);
}

// A design for the drawing's tolerance is walked to it from none, in steps
// of at most this.
constexpr double kToleranceStep = 0.05e-3;  // m
int tolerance_steps(const SynthesisSpec& spec) {
  return static_cast<int>(std::ceil(spec.reach_tolerance / kToleranceStep));
}

bool walk_to_spec(const SynthesisSpec& spec, const PivotRegion& from, Refined* r) {
  const double lag0 = evaluate_linkage(spec, r->state).lag_range;
  const bool lag_walk = spec.max_lag_range && lag0 > *spec.max_lag_range;
  ContinuationOptions o;
  o.steps = std::max(restricted(spec.region) ? kRegionSteps : 1, tolerance_steps(spec));
  if (lag_walk) o.steps = std::max(o.steps, static_cast<int>(std::ceil((lag0 - *spec.max_lag_range) / kLagStep)));
  auto lerp = [](double a, double b, double t) { return std::isfinite(a) ? a + (b - a) * t : b; };
  const auto spec_at = [&](double t) {
    SynthesisSpec s = spec;
    s.region.x_min = lerp(from.x_min, spec.region.x_min, t);
    s.region.x_max = lerp(from.x_max, spec.region.x_max, t);
    s.region.y_min = lerp(from.y_min, spec.region.y_min, t);
    s.region.y_max = lerp(from.y_max, spec.region.y_max, t);
    if (lag_walk) s.max_lag_range = lag0 + (*spec.max_lag_range - lag0) * t;
    s.reach_tolerance = spec.reach_tolerance * t;
    return s;
  };
  return continue_design(spec_at, o, &r->state, &r->status);
}

// The continuation from a linkage designed without its cam to one that
// has it: the proxy starts at the smallest alpha_max whose permissible
// region exists for this linkage's timing (plus a margin), with size and
// curvature bounds the start meets, and every step (Ipopt, all
// constraints) moves alpha_max and the bounds towards the requested ones,
// halving the step when one fails.
constexpr double kCamStartMargin = deg_to_rad(1.0);
constexpr double kCamAlphaStep = deg_to_rad(2.0);
constexpr double kCamStartSlack = 1.3;  // start bounds above what the start needs
constexpr double kCamStartClearance = 0.05;  // m, the start's shaft clearance bound below what it has
constexpr int kCamHalvings = 3;
constexpr int kCamRescreens = 4;
// Two steps at least (the bounds shrink by a large factor): over designs at
// 1.37-2.13 m and alpha_max 35-60 deg, two steps reach the same J as six to
// 1e-6 in fewer iterations in all, and six make the compact follower state
// stop (and the walk run again with the full one) at 1.37 and 2.13 m.
constexpr int kCamMinSteps = 2;
// A step's solve stops at 400 Ipopt iterations (solve_local's unit is a
// fifth of Ipopt's): the steps that arrive take at most 260 over those
// designs, and a step that cannot be met would run to 1000 before halving.
constexpr int kCamStepIterations = 80;

constexpr double kCamStartBandMargin = deg_to_rad(0.05);

// The least hip or knee band margin at any instant of a design of the
// problem without the cam, on the timing the cam-aware problem will give it.
double start_band_margin(const SynthesisSpec& spec, const LinkageState& s) {
  if (!spec.leg || !spec.closed || !spec.cam->band_interpolation) return 0.0;
  return motion_bands(spec, s).least();
}

bool walk_cam(const SynthesisSpec& spec, int cam_direction, Refined* r, SearchResult::CamReach* reach) {
  const CamProxy& target = *spec.cam;
  double alpha0 = 0;
  if (!start_cam_proxy(target, r->state.theta, r->state.direction, cam_direction, kCamStartMargin, &r->state.cam, &alpha0)) {
    return false;
  }
  CamProxy start = target;
  start.alpha_max = alpha0;
  const CamProxyFigures f = cam_proxy_figures(start, r->state.theta, r->state.direction, r->state.cam);
  auto relaxed = [](double bound, double need) { return std::isfinite(bound) ? std::max(bound, kCamStartSlack * need) : bound; };
  start.max_pivot_distance = relaxed(target.max_pivot_distance, f.pivot_distance);
  start.max_prime_radius = relaxed(target.max_prime_radius, f.prime_radius);
  const double kappa0 = std::max(max_pitch_curvature(target), kCamStartSlack * f.max_curvature);
  start.undercut_margin_ratio = 1.0 / (target.roller_ratio * target.follower_length * kappa0) - 1.0;
  if (std::isfinite(target.min_shaft_clearance)) {
    start.min_shaft_clearance = std::min(target.min_shaft_clearance, f.shaft_clearance - kCamStartClearance);
  }
  auto between = [](double a, double b, double t) {
    return std::isfinite(a) && a > 0 && b > 0 ? a * std::pow(b / a, t) : b;
  };
  // A start whose hip or knee leaves its band between the samples (the
  // problem without the cam does not know the timing there) walks to the bands too.
  const double band0 = std::max(0.0, -start_band_margin(spec, r->state)) + (spec.leg ? kCamStartBandMargin : 0.0);
  const auto spec_at = [&](double t) {
    SynthesisSpec s = spec;
    CamProxy& c = *s.cam;
    c.alpha_max = alpha0 + (target.alpha_max - alpha0) * t;
    c.max_pivot_distance = between(start.max_pivot_distance, target.max_pivot_distance, t);
    c.max_prime_radius = between(start.max_prime_radius, target.max_prime_radius, t);
    c.undercut_margin_ratio = between(1.0 + start.undercut_margin_ratio, 1.0 + target.undercut_margin_ratio, t) - 1.0;
    if (std::isfinite(target.min_shaft_clearance)) {
      c.min_shaft_clearance = start.min_shaft_clearance + (target.min_shaft_clearance - start.min_shaft_clearance) * t;
    }
    c.band_relaxation = target.band_relaxation + band0 * (1.0 - t);
    return s;
  };
  ContinuationOptions o;
  o.steps = std::max(kCamMinSteps, static_cast<int>(std::ceil((alpha0 - target.alpha_max) / kCamAlphaStep)));
  o.max_halvings = kCamHalvings;
  o.rescreens = kCamRescreens;
  o.max_iterations = kCamStepIterations;
  o.on_step = [reach](double, const SynthesisSpec& s, const LinkageState& state) {
    const CamProxy& c = *s.cam;
    const bool nearer = !reach->any || c.alpha_max < reach->alpha_max ||
                        (c.alpha_max == reach->alpha_max && c.max_pivot_distance < reach->max_pivot_distance);
    if (nearer) *reach = {true, c.alpha_max, c.max_pivot_distance, c.max_prime_radius, state};
  };
  return continue_design(spec_at, o, &r->state, &r->status) && evaluate_linkage(spec, r->state).feasible();
}

// Distinct feasible designs of a search, best J first.
std::vector<Refined> distinct_feasible(const SynthesisSpec& spec, const std::vector<Refined>& found) {
  std::vector<std::pair<double, Refined>> kept;
  for (const Refined& r : found) {
    const LinkageEvaluation ev = evaluate_linkage(spec, r.state);
    if (!ev.feasible()) continue;
    const bool seen = std::any_of(kept.begin(), kept.end(), [&](const auto& k) {
      return std::abs(k.first - ev.sum_distance) <= 1e-6 * ev.sum_distance;
    });
    if (!seen) kept.emplace_back(ev.sum_distance, r);
  }
  std::stable_sort(kept.begin(), kept.end(), [](const auto& a, const auto& b) { return a.first < b.first; });
  std::vector<Refined> out;
  for (auto& k : kept) out.push_back(std::move(k.second));
  return out;
}

// Walks start from half the refined designs (at least one), the best
// distinct ones, each in both cam directions unless one is given; the
// best walk is polished for the sum objective.
constexpr size_t kCamPolished = 1;

// With a cam proxy: the search without it, then its best designs walked
// to the cam-aware problem; every design that arrives is ranked.
void synthesize_with_cam(const SynthesisSpec& spec, const SearchOptions& options, SearchResult* result, Best* best) {
  SynthesisSpec plain = spec;
  plain.cam.reset();
  plain.max_lag_range.reset();
  SearchOptions o = options;
  o.objective = Objective::kDistance;
  SearchResult side;
  const std::vector<Refined> found =
      refine(plain, o, explore(plain, o, "without the cam: ", &side), "without the cam: ", &side, nullptr);
  std::vector<Refined> starts = distinct_feasible(plain, found);
  if (starts.empty() && spec.reach_tolerance > 0) {
    // None made for the tolerance directly: the designs made for none,
    // walked to it before the cam.
    SynthesisSpec untoleranced = plain;
    untoleranced.reach_tolerance = 0;
    for (Refined r : distinct_feasible(untoleranced, refine(untoleranced, o, explore(untoleranced, o, "without the cam or the tolerance: ", &side),
                                                              "without the cam or the tolerance: ", &side, nullptr))) {
      if (walk_to_spec(plain, plain.region, &r)) starts.push_back(std::move(r));
    }
    if (options.progress) options.progress("walked " + std::to_string(starts.size()) + " designs to the tolerance");
  }
  result->local_solves += side.local_solves;
  const size_t walk_starts = static_cast<size_t>(std::max(1, options.refine / 2));
  if (starts.size() > walk_starts) starts.resize(walk_starts);
  std::vector<int> directions{spec.cam->cam_direction};
  if (spec.cam->cam_direction == 0) directions = {-1, 1};
  std::vector<std::pair<double, Refined>> arrived;
  // A walk that does not arrive with the compact follower state is walked
  // again with the full one (slower, and it arrives where the compact one
  // stops at some heights).
  SynthesisSpec full = spec;
  full.cam->full_follower_state = true;
  int walked = 0;
  for (size_t k = 0; k < starts.size(); ++k) {
    const Refined& design = starts[k];
    for (int dir : directions) {
      Refined r = design;
      r.start = static_cast<int>(k);
      ++walked;
      if (!walk_cam(spec, dir, &r, &result->cam_reach)) {
        r = design;
        r.start = static_cast<int>(k);
        if (!walk_cam(full, dir, &r, &result->cam_reach)) continue;
      }
      arrived.emplace_back(evaluate_linkage(spec, r.state).sum_distance, std::move(r));
      if (options.progress) {
        std::ostringstream m;
        m << "walk " << walked << ": J = " << arrived.back().first << " m with the cam "
          << (dir > 0 ? "ccw" : "cw");
        options.progress(m.str());
      }
    }
  }
  // Nothing arrived: the closest design (for the report) is the search's own.
  if (arrived.empty()) {
    for (const Refined& r : found) best->consider(r);
  }
  std::stable_sort(arrived.begin(), arrived.end(), [](const auto& a, const auto& b) { return a.first < b.first; });
  for (size_t k = 0; k < arrived.size(); ++k) {
    Refined& r = arrived[k].second;
    if (options.objective == Objective::kSum && k < kCamPolished) polish_sum(spec, solvers::Backend::kIpopt, &r);
    best->consider(r);
    arrived[k].first = options.objective == Objective::kSum ? evaluate_linkage(spec, r.state).sum_distance
                                                            : weighted_mean_square_distance(spec, r.state);
  }
  std::stable_sort(arrived.begin(), arrived.end(), [](const auto& a, const auto& b) { return a.first < b.first; });
  for (const auto& a : arrived) {
    result->ranked.push_back(a.second.state);
    result->ranked_start.push_back(a.second.start);
  }
  if (options.progress) {
    std::ostringstream m;
    m << "cam-aware: " << arrived.size() << " of " << walked << " walks reached alpha_max "
      << rad_to_deg(spec.cam->alpha_max) << " deg within the cam bounds; best J = "
      << (result->found() ? result->evaluation.sum_distance : std::nan("")) << " m";
    options.progress(m.str());
  }
}

}  // namespace

SearchResult synthesize_path(const SynthesisSpec& spec, const SearchOptions& options) {
  SearchResult result;
  Best best(spec, options.objective, &result);
  if (spec.cam && spec.closed) {
    synthesize_with_cam(spec, options, &result, &best);
    result.starts = options.starts;
    return result;
  }
  refine(spec, options, explore(spec, options, "", &result), "", &result, &best);
  // Tight limits (a pivot region, a lag limit, a drawing tolerance): also search the relaxed
  // problem and walk its designs to the requested one.
  const bool lag_limited = spec.max_lag_range && spec.closed;
  if ((lag_limited || restricted(spec.region) || spec.reach_tolerance > 0) && options.objective != Objective::kJoints) {
    SynthesisSpec relaxed = spec;
    relaxed.max_lag_range.reset();
    relaxed.reach_tolerance = 0;
    if (restricted(spec.region)) relaxed.region = relaxed_region(spec);
    SearchResult side;
    SearchOptions plain = options;  // the sum is polished after the walk, not before
    plain.objective = Objective::kDistance;
    const std::vector<Refined> found =
        refine(relaxed, plain, explore(relaxed, plain, "relaxed ", &side), "relaxed ", &side, nullptr);
    int walked = 0;
    for (Refined r : found) {
      if (!evaluate_linkage(relaxed, r.state).feasible()) continue;
      ++walked;
      if (!walk_to_spec(spec, relaxed.region, &r)) continue;
      if (options.objective == Objective::kSum) polish_sum(spec, options.backend, &r);
      best.consider(r);
    }
    result.local_solves += side.local_solves;
    if (options.progress) {
      std::ostringstream m;
      m << "walked " << walked << " designs of the relaxed problem to the requested limits: best J = "
        << (result.found() ? result.evaluation.sum_distance : std::nan(""));
      options.progress(m.str());
    }
  }
  result.starts = options.starts;
  return result;
}

}  // namespace synth::problems
