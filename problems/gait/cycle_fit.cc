#include "problems/gait/cycle_fit.h"

#include <algorithm>
#include <cmath>
#include <set>

#include <Eigen/Dense>

#include "common/input_error.h"
#include "solvers/equality_lsq.h"

namespace synth::problems {
namespace {

bool periodic(const CycleFitSpec& s) { return s.basis == geometry::BasisKind::kFourier; }

// Slope of the linear part carried outside a periodic basis.
double cycle_slope(const CycleFitSpec& s) { return (s.end_value - s.start_value) / (s.x1 - s.x0); }

int distinct_samples(const CycleFitSpec& s) {
  std::set<double> seen;
  const double span = s.x1 - s.x0;
  for (double x : s.x) {
    // For a periodic basis x0 and x1 are the same point of the cycle.
    double v = x;
    if (periodic(s)) v = std::fmod(std::fmod(x - s.x0, span) + span, span);
    seen.insert(v);
  }
  return static_cast<int>(seen.size());
}

}  // namespace

int seam_condition_count(const CycleFitSpec& s) {
  if (periodic(s)) return 1 + (s.start_slope ? 1 : 0);
  return 2 + (s.start_slope ? 1 : 0) + s.continuity;
}

int min_cycle_degree(const CycleFitSpec& s) {
  const int m = seam_condition_count(s);
  // size() = n + 1 (polynomial) or 2 n + 1 (Fourier) must exceed m.
  return periodic(s) ? std::max(1, m / 2) : m;
}

int max_cycle_degree(const CycleFitSpec& s) {
  const int k = distinct_samples(s);
  // The free coefficients (size - m) must not exceed the samples left after
  // the ones the conditions pin; size <= distinct samples is the bound.
  return periodic(s) ? (k - 1) / 2 : k - 1;
}

void require_supported_degree(const CycleFitSpec& s, const std::string& field, int degree) {
  const int lo = min_cycle_degree(s), hi = max_cycle_degree(s);
  if (degree < lo || degree > hi) {
    throw InputError(field, std::to_string(degree),
                     "must be in " + std::to_string(lo) + ".." + std::to_string(hi) + " for the " +
                         geometry::to_string(s.basis) + " basis with " + std::to_string(seam_condition_count(s)) +
                         " seam conditions and " + std::to_string(s.x.size()) + " samples");
  }
}

CycleFit fit_cycle(const CycleFitSpec& s) {
  CycleFit out;
  const geometry::FunctionBasis basis(s.basis, s.degree, s.x0, s.x1);
  const int p = basis.size();
  const size_t rows = s.x.size();
  const double slope = periodic(s) ? cycle_slope(s) : 0.0;
  Eigen::MatrixXd A(rows, p);
  Eigen::VectorXd b(rows);
  std::vector<double> phi(static_cast<size_t>(p)), phi1(static_cast<size_t>(p));
  for (size_t i = 0; i < rows; ++i) {
    basis.evaluate(s.x[i], 0, phi.data());
    for (int k = 0; k < p; ++k) A(static_cast<Eigen::Index>(i), k) = phi[static_cast<size_t>(k)];
    b(static_cast<Eigen::Index>(i)) = s.value[i] - slope * (s.x[i] - s.x0);
  }
  std::vector<std::vector<double>> crow;
  std::vector<double> cval;
  auto add_row = [&](double x, int order, double rhs) {
    basis.evaluate(x, order, phi.data());
    crow.push_back(phi);
    cval.push_back(rhs - (order == 0 ? slope * (x - s.x0) : order == 1 ? slope : 0.0));
  };
  add_row(s.x0, 0, s.start_value);
  if (s.start_slope) add_row(s.x0, 1, *s.start_slope);
  if (!periodic(s)) {
    add_row(s.x1, 0, s.end_value);
    for (int k = 1; k <= s.continuity; ++k) {
      basis.evaluate(s.x1, k, phi.data());
      basis.evaluate(s.x0, k, phi1.data());
      for (int c = 0; c < p; ++c) phi[static_cast<size_t>(c)] -= phi1[static_cast<size_t>(c)];
      crow.push_back(phi);
      cval.push_back(0.0);
    }
  }
  Eigen::MatrixXd C(static_cast<Eigen::Index>(crow.size()), p);
  Eigen::VectorXd d(static_cast<Eigen::Index>(crow.size()));
  for (size_t r = 0; r < crow.size(); ++r) {
    for (int c = 0; c < p; ++c) C(static_cast<Eigen::Index>(r), c) = crow[r][static_cast<size_t>(c)];
    d(static_cast<Eigen::Index>(r)) = cval[r];
  }
  Eigen::VectorXd w;
  if (!s.weight.empty()) w = Eigen::Map<const Eigen::VectorXd>(s.weight.data(), static_cast<Eigen::Index>(s.weight.size()));
  const solvers::EqualityLsqResult r = solvers::solve_equality_lsq(A, b, C, d, w);
  if (!r.ok) {
    out.message = r.message;
    return out;
  }
  out.function.basis = basis;
  out.function.slope = slope;
  out.function.coefficients.assign(r.x.data(), r.x.data() + r.x.size());
  out.weighted_objective = r.objective;
  out.condition = r.condition;
  for (size_t i = 0; i < rows; ++i) {
    const double e = out.function(s.x[i]) - s.value[i];
    out.objective += e * e;
  }
  const geometry::FittedFunction& f = out.function;
  double seam = std::abs(f(s.x0) - s.start_value);
  seam = std::max(seam, std::abs(f(s.x1) - s.end_value));
  if (s.start_slope) seam = std::max(seam, std::abs(f(s.x0, 1) - *s.start_slope));
  for (int k = 1; k <= s.continuity; ++k) seam = std::max(seam, std::abs(f(s.x1, k) - f(s.x0, k)));
  out.seam_residual = seam;
  out.ok = true;
  return out;
}

}  // namespace synth::problems
