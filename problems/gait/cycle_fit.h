#pragma once
// Least-squares fit of one cycle of a profile on [x0, x1] with seam
// conditions (dissertation §3.4 and §3.5.3, App. B and C, done with an
// orthogonal null-space solver instead of normal equations):
//   f(x0) = start_value, f(x1) = end_value,
//   f'(x0) = start_slope (when given), and f^(k)(x0) = f^(k)(x1) for
//   k = 1..continuity.
// With a periodic basis f = slope (x - x0) + g, g periodic, so only the
// start value and the start slope are constraints; the rest hold by
// construction.
#include <optional>
#include <string>
#include <vector>

#include "geometry/function_basis.h"

namespace synth::problems {

struct CycleFitSpec {
  geometry::BasisKind basis = geometry::BasisKind::kChebyshev;
  int degree = 5;
  double x0 = 0.0, x1 = 360.0;
  std::vector<double> x, value;   // samples
  std::vector<double> weight;     // empty: all ones
  double start_value = 0.0, end_value = 0.0;
  std::optional<double> start_slope;
  int continuity = 1;             // 1..3: derivatives equal across the seam
};

struct CycleFit {
  bool ok = false;
  std::string message;
  geometry::FittedFunction function;
  double objective = 0.0;            // unweighted sum of squared residuals
  double weighted_objective = 0.0;
  double seam_residual = 0.0;        // largest violation of a seam condition, re-evaluated on the function
  double condition = 0.0;            // estimate for the reduced least-squares matrix
};

// Seam conditions imposed by the spec (the number of equality constraints).
int seam_condition_count(const CycleFitSpec& spec);
// Lowest and highest degree the spec's basis and samples support: at least
// one free coefficient, no more unknowns than distinct samples.
int min_cycle_degree(const CycleFitSpec& spec);
int max_cycle_degree(const CycleFitSpec& spec);

// Throws synth::InputError naming `field` if the degree is outside them.
void require_supported_degree(const CycleFitSpec& spec, const std::string& field, int degree);

CycleFit fit_cycle(const CycleFitSpec& spec);

}  // namespace synth::problems
