#include "solvers/constrained_lsq.h"

#include <ceres/cost_function.h>

#include <algorithm>
#include <cmath>
#include <sstream>
#include <stdexcept>

namespace synth::solvers {

int ConstrainedLeastSquares::add_block(double* data, int size) {
  for (const ParameterBlock& b : blocks_) {
    if (b.data == data) throw std::logic_error("parameter block registered twice");
  }
  ParameterBlock b;
  b.data = data;
  b.size = size;
  b.lower.assign(static_cast<size_t>(size), -kUnbounded);
  b.upper.assign(static_cast<size_t>(size), kUnbounded);
  b.offset = num_variables_;
  num_variables_ += size;
  blocks_.push_back(std::move(b));
  return static_cast<int>(blocks_.size()) - 1;
}

void ConstrainedLeastSquares::set_bounds(int block, int index, double lower, double upper) {
  ParameterBlock& b = blocks_.at(static_cast<size_t>(block));
  b.lower.at(static_cast<size_t>(index)) = lower;
  b.upper.at(static_cast<size_t>(index)) = upper;
}

void ConstrainedLeastSquares::add_residual(ceres::CostFunction* f, std::vector<int> blocks) {
  Term t;
  t.function.reset(f);
  t.blocks = std::move(blocks);
  residuals_.push_back(std::move(t));
}

void ConstrainedLeastSquares::add_constraint(ceres::CostFunction* g, std::vector<int> blocks,
                                             std::vector<double> lower, std::vector<double> upper, bool linear) {
  Term t;
  t.function.reset(g);
  if (static_cast<int>(lower.size()) != g->num_residuals() || lower.size() != upper.size()) {
    throw std::logic_error("constraint bounds do not match its outputs");
  }
  t.blocks = std::move(blocks);
  t.lower = std::move(lower);
  t.upper = std::move(upper);
  t.linear = linear;
  num_constraint_rows_ += g->num_residuals();
  constraints_.push_back(std::move(t));
}

namespace {
bool evaluate(const ConstrainedLeastSquares& p, const Term& t, std::vector<double>* out) {
  std::vector<const double*> params;
  for (int b : t.blocks) params.push_back(p.blocks()[static_cast<size_t>(b)].data);
  out->assign(static_cast<size_t>(t.function->num_residuals()), 0.0);
  if (!t.function->Evaluate(params.data(), out->data(), nullptr)) return false;
  return std::all_of(out->begin(), out->end(), [](double v) { return std::isfinite(v); });
}
}  // namespace

bool ConstrainedLeastSquares::objective(double* value) const {
  double sum = 0.0;
  std::vector<double> r;
  for (const Term& t : residuals_) {
    if (!evaluate(*this, t, &r)) return false;
    for (double v : r) sum += 0.5 * v * v;
  }
  *value = sum;
  return true;
}

bool ConstrainedLeastSquares::max_violation(double* value) const {
  double worst = 0.0;
  std::vector<double> g;
  for (const Term& t : constraints_) {
    if (!evaluate(*this, t, &g)) return false;
    for (size_t k = 0; k < g.size(); ++k) {
      worst = std::max({worst, t.lower[k] - g[k], g[k] - t.upper[k]});
    }
  }
  for (const ParameterBlock& b : blocks_) {
    for (size_t k = 0; k < static_cast<size_t>(b.size); ++k) {
      worst = std::max({worst, b.lower[k] - b.data[k], b.data[k] - b.upper[k]});
    }
  }
  *value = worst;
  return true;
}

bool feasible_within(double max_violation, double tolerance) { return max_violation <= tolerance; }

Outcome solve_outcome(bool evaluated, bool answered, double max_violation, double tolerance, const std::string& status) {
  if (!evaluated) return Outcome::solver_failure("the final point does not evaluate (" + status + ")");
  if (feasible_within(max_violation, tolerance)) return Outcome::success();
  std::ostringstream m;
  m << "a constraint is violated by " << max_violation << " (tolerance " << tolerance << ") at the final point (" << status << ")";
  if (!answered) return Outcome::solver_failure(m.str());
  return Outcome::missed("max_violation", max_violation, tolerance, m.str());
}

const char* to_string(Backend b) { return b == Backend::kIpopt ? "ipopt" : "ceres"; }

SolveResult solve_with(Backend backend, ConstrainedLeastSquares& problem, int max_iterations) {
  if (backend == Backend::kIpopt) {
    IpoptOptions o;
    o.max_iterations = max_iterations * 5;
    return solve_with_ipopt(problem, o);
  }
  CeresOptions o;
  o.max_iterations = max_iterations;
  return solve_with_ceres(problem, o);
}

}  // namespace synth::solvers
