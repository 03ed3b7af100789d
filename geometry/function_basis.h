#pragma once
// Bases for fitting one cycle of a function on [x0, x1], and the fitted
// function they define. Derivatives up to the third order are exact
// (differentiated recurrences), so later stages never difference a fit.
//
//  - kChebyshev: T_0..T_n of t = 2 (x - x0)/(x1 - x0) - 1; well conditioned.
//  - kMonomial:  s^0..s^n of s = (x - x0)/(x1 - x0), the dissertation's
//                Eq. 3.5 form; kept for comparison, ill conditioned for n > 10.
//  - kFourier:   1, cos(k w x'), sin(k w x') for k = 1..n, x' = x - x0,
//                w = 2 pi / (x1 - x0); periodic, so seam conditions hold by
//                construction. "Degree" n is the number of harmonics.
#include <string>
#include <vector>

namespace synth::geometry {

enum class BasisKind { kChebyshev, kMonomial, kFourier };
const char* to_string(BasisKind k);

class FunctionBasis {
 public:
  FunctionBasis(BasisKind kind, int degree, double x0, double x1);
  BasisKind kind() const { return kind_; }
  int degree() const { return degree_; }
  double x0() const { return x0_; }
  double x1() const { return x1_; }
  // Number of basis functions: n + 1, or 2 n + 1 for Fourier.
  int size() const;
  // The value (order 0) or derivative d^order/dx^order (order <= 3) of every
  // basis function at x, written to out[0 .. size()-1].
  void evaluate(double x, int order, double* out) const;

 private:
  BasisKind kind_;
  int degree_;
  double x0_, x1_;
};

// f(x) = slope (x - x0) + sum_k c_k phi_k(x). The linear term lets a
// periodic basis carry a function that advances by slope (x1 - x0) per cycle.
struct FittedFunction {
  FunctionBasis basis{BasisKind::kChebyshev, 0, 0.0, 1.0};
  std::vector<double> coefficients;
  double slope = 0.0;
  // Value or derivative (order <= 3) at x.
  double operator()(double x, int order = 0) const;
};

}  // namespace synth::geometry
