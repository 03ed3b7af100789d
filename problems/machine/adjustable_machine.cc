#include "problems/machine/adjustable_machine.h"

#include <ceres/autodiff_cost_function.h>

#include <algorithm>
#include <limits>
#include <sstream>

#include "common/input_error.h"

namespace synth::problems {

namespace {

using geometry::kNumFourBarParams;

struct Named {
  const char* name;
  Adjustment bit;
};
constexpr Named kAdjustments[] = {{"hip", kAdjustHip}, {"crank", kAdjustCrank}, {"coupler-point", kAdjustCouplerPoint}};

// a[k] - b[k]: parameter k of two heights' linkages, tied (affine).
struct Tie {
  int k;
  template <typename T>
  bool operator()(const T* a, const T* b, T* g) const {
    g[0] = a[k] - b[k];
    return true;
  }
};


// Eq. 2.16 of every height over the fixed theta_i, with per-target weights
// `w[h]` and per-height weights `hw[h]`; every height's conditions.
solvers::ConstrainedLeastSquares build(const AdjustableProblem& p, const std::vector<std::vector<double>>& w,
                                       const std::vector<double>& hw, bool shape_frozen, AdjustableMachine* m) {
  solvers::ConstrainedLeastSquares problem;
  std::vector<double>& theta = m->front().theta;
  std::vector<int> tb(theta.size());
  for (size_t i = 0; i < theta.size(); ++i) {
    tb[i] = problem.add_block(&theta[i], 1);
    problem.set_bounds(tb[i], 0, theta[i], theta[i]);
  }
  const std::vector<int> own = adjusted_parameters(p.adjust);
  std::vector<int> lb(p.specs.size());
  for (size_t h = 0; h < p.specs.size(); ++h) {
    SynthesisSpec spec = p.specs[h];
    spec.weights = w[h];
    LinkageState& s = (*m)[h];
    lb[h] = add_linkage_block(spec, &s.linkage, &problem);
    add_linkage_terms(spec, Objective::kDistance, lb[h], tb, s.linkage.branch, hw[h], &problem);
    add_leg_constraints(spec, lb[h], tb, s.linkage.branch, &problem);
    for (int k = 0; k < kNumFourBarParams; ++k) {
      if (std::find(own.begin(), own.end(), k) != own.end()) continue;
      if (shape_frozen) {
        problem.set_bounds(lb[h], k, s.linkage.p[k], s.linkage.p[k]);
      } else if (h > 0) {
        problem.add_constraint(new ceres::AutoDiffCostFunction<Tie, 1, kNumFourBarParams, kNumFourBarParams>(new Tie{k}),
                               {lb[h], lb[0]}, {0.0}, {0.0}, true);
      }
    }
  }
  return problem;
}

// Fewer violated checks first, then the lower objective.
bool better(const AdjustableSolve& a, const AdjustableSolve& b) {
  if (a.violations != b.violations) return a.violations < b.violations;
  return a.objective < b.objective * (1 - 1e-5);
}

}  // namespace

geometry::Point2 centroid(const std::vector<geometry::Point2>& q) {
  geometry::Point2 c{0.0, 0.0};
  for (const geometry::Point2& p : q) {
    c.x += p.x / static_cast<double>(q.size());
    c.y += p.y / static_cast<double>(q.size());
  }
  return c;
}

unsigned parse_adjustments(const std::string& text, const std::string& option) {
  if (text == "none") return kAdjustNone;
  unsigned adjust = kAdjustNone;
  std::stringstream in(text);
  std::string item;
  int items = 0;
  while (std::getline(in, item, ',')) {
    ++items;
    const auto a = std::find_if(std::begin(kAdjustments), std::end(kAdjustments),
                                [&](const Named& n) { return item == n.name; });
    if (a == std::end(kAdjustments)) {
      throw InputError(option, text, "unknown adjustment '" + item + "' (none, or a comma list of hip, crank, coupler-point)");
    }
    if (adjust & a->bit) throw InputError(option, text, "names '" + item + "' twice");
    adjust |= a->bit;
  }
  if (items == 0 || text.back() == ',') throw InputError(option, text, "none, or a comma list of hip, crank, coupler-point");
  return adjust;
}

std::string adjustments_text(unsigned adjust) {
  std::string s;
  for (const Named& n : kAdjustments) {
    if (adjust & n.bit) s += (s.empty() ? "" : ",") + std::string(n.name);
  }
  return s.empty() ? "none" : s;
}

std::vector<int> adjusted_parameters(unsigned adjust) {
  std::vector<int> k;
  if (adjust & kAdjustHip) k.insert(k.end(), {geometry::kPivotX, geometry::kPivotY});
  if (adjust & kAdjustCrank) k.push_back(geometry::kCrank);
  if (adjust & kAdjustCouplerPoint) k.insert(k.end(), {geometry::kPointDistance, geometry::kPointAngle});
  return k;
}

void share_parameters(unsigned adjust, AdjustableMachine* m) {
  const std::vector<int> own = adjusted_parameters(adjust);
  const double n = static_cast<double>(m->size());
  for (int k = 0; k < kNumFourBarParams; ++k) {
    if (std::find(own.begin(), own.end(), k) != own.end()) continue;
    const double x0 = m->front().linkage.p[k];
    double shift = 0.0;  // the mean as x0 plus the mean difference: x0 itself when all are equal
    for (const LinkageState& s : *m) shift += (s.linkage.p[k] - x0) / n;
    for (LinkageState& s : *m) s.linkage.p[k] = x0 + shift;
  }
}

namespace {
LinkageState placed(const SynthesisSpec& from_spec, const LinkageState& from, const SynthesisSpec& to_spec, unsigned adjust) {
  LinkageState s = from;
  if (adjust & kAdjustHip) {
    const geometry::Point2 c0 = centroid(from_spec.targets), c = centroid(to_spec.targets);
    s.linkage.p[geometry::kPivotX] += c.x - c0.x;
    s.linkage.p[geometry::kPivotY] += c.y - c0.y;
  }
  return s;
}
}  // namespace

AdjustableSolve solve_adjustable_from(const AdjustableProblem& p, size_t lo, size_t hi, bool shape_frozen,
                                      AdjustableMachine* m, const AdjustableSolveOptions& o) {
  const size_t n = p.specs.size();
  if (lo == 0 && hi + 1 == n) return solve_adjustable(p, shape_frozen, m, o);
  AdjustableSolve last;  // of the last window, the whole range
  for (size_t radius = 1; lo > 0 || hi + 1 < n; radius *= 2) {
    const size_t a = lo >= radius ? lo - radius : 0, b = std::min(n - 1, hi + radius);
    for (size_t i = lo; i-- > a;) (*m)[i] = placed(p.specs[i + 1], (*m)[i + 1], p.specs[i], p.adjust);
    for (size_t i = hi + 1; i <= b; ++i) (*m)[i] = placed(p.specs[i - 1], (*m)[i - 1], p.specs[i], p.adjust);
    AdjustableProblem window;
    window.adjust = p.adjust;
    window.heights.assign(p.heights.begin() + a, p.heights.begin() + b + 1);
    window.specs.assign(p.specs.begin() + a, p.specs.begin() + b + 1);
    AdjustableMachine part(m->begin() + a, m->begin() + b + 1);
    // Only the whole range is polished for J; a window is made feasible.
    AdjustableSolveOptions wo = o;
    if (a > 0 || b + 1 < n) wo.sum_rounds = 0;
    last = solve_adjustable(window, shape_frozen, &part, wo);
    std::copy(part.begin(), part.end(), m->begin() + a);
    lo = a;
    hi = b;
  }
  return last;
}

AdjustableSolve evaluate_adjustable(const AdjustableProblem& p, const AdjustableMachine& m) {
  AdjustableSolve r;
  for (size_t h = 0; h < p.specs.size(); ++h) {
    r.evaluations.push_back(evaluate_linkage(p.specs[h], m[h]));
    const LinkageEvaluation& ev = r.evaluations.back();
    r.violations += static_cast<int>(ev.violations.size());
    r.objective += std::isfinite(ev.sum_distance) ? ev.sum_distance / p.specs[h].length_scale
                                                  : std::numeric_limits<double>::infinity();
  }
  return r;
}

AdjustableSolve solve_adjustable(const AdjustableProblem& p, bool shape_frozen, AdjustableMachine* machine,
                                 const AdjustableSolveOptions& o) {
  const size_t nh = p.specs.size();
  AdjustableSolve best = evaluate_adjustable(p, *machine);
  // A start that misses a check is first solved for Eq. 2.16 (unit weights).
  const bool plain_first = !best.feasible();
  for (int round = plain_first ? -1 : 0; round < o.sum_rounds; ++round) {
    std::vector<std::vector<double>> w(nh);
    std::vector<double> hw(nh, 1.0);
    double wl = 0.0;
    for (size_t h = 0; h < nh; ++h) {
      const LinkageEvaluation& ev = best.evaluations[h];
      w[h].assign(p.specs[h].targets.size(), 1.0);
      if (round < 0) continue;
      // As synth design polishes J: w_i / d_i, floored at a twentieth of the mean distance.
      const double floor = 0.05 * ev.sum_distance / static_cast<double>(ev.distance.size());
      double wsum = 0.0;
      for (size_t i = 0; i < w[h].size(); ++i) {
        w[h][i] = p.specs[h].weights[i] / std::max(ev.distance[i], floor);
        wsum += w[h][i];
      }
      // Height weight W_h L_h (normalized): the round's stationary point is
      // that of sum_h J_h / L_h.
      hw[h] = wsum * p.specs[h].length_scale;
      wl += hw[h];
    }
    if (round >= 0) {
      for (double& x : hw) x /= wl / static_cast<double>(nh);
    }
    AdjustableMachine next = *machine;
    solvers::ConstrainedLeastSquares problem = build(p, w, hw, shape_frozen, &next);
    solvers::IpoptOptions ipopt;
    ipopt.max_iterations = o.max_iterations;
    const solvers::SolveResult sr = solvers::solve_with_ipopt(problem, ipopt);
    for (LinkageState& s : next) s.theta = next.front().theta;
    share_parameters(p.adjust, &next);
    AdjustableSolve e = evaluate_adjustable(p, next);
    if (!better(e, best)) {
      if (round < 0) continue;
      break;
    }
    e.rounds = best.rounds + 1;
    e.status = sr.status;
    best = std::move(e);
    *machine = std::move(next);
  }
  return best;
}

}  // namespace synth::problems
