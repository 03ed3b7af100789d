#include "geometry/function_basis.h"

#include <cmath>
#include <stdexcept>

namespace synth::geometry {
namespace {

constexpr int kMaxOrder = 3;
constexpr double kTwoPi = 6.283185307179586476925;

// T_k^{(r)}(t) for k = 0..n and r = 0..order from the differentiated
// recurrence T_{k+1}^{(r)} = 2 t T_k^{(r)} + 2 r T_k^{(r-1)} - T_{k-1}^{(r)}.
void chebyshev(int n, double t, int order, double scale, double* out) {
  double d[kMaxOrder + 1][3] = {};  // rolling window: [r][k-1, k, k+1]
  for (int r = 0; r <= kMaxOrder; ++r) d[r][0] = d[r][1] = 0.0;
  d[0][0] = 1.0;  // T_0
  d[0][1] = t;    // T_1
  d[1][1] = 1.0;  // T_1'
  const double factor = std::pow(scale, order);
  out[0] = factor * d[order][0];
  if (n >= 1) out[1] = factor * d[order][1];
  for (int k = 1; k < n; ++k) {
    for (int r = 0; r <= order; ++r) {
      d[r][2] = 2.0 * t * d[r][1] - d[r][0] + (r > 0 ? 2.0 * r * d[r - 1][1] : 0.0);
    }
    for (int r = 0; r <= order; ++r) {
      d[r][0] = d[r][1];
      d[r][1] = d[r][2];
    }
    out[k + 1] = factor * d[order][1];
  }
}

void monomial(int n, double s, int order, double scale, double* out) {
  const double factor = std::pow(scale, order);
  for (int k = 0; k <= n; ++k) {
    if (k < order) {
      out[k] = 0.0;
      continue;
    }
    double falling = 1.0;  // k (k-1) ... (k-order+1)
    for (int r = 0; r < order; ++r) falling *= static_cast<double>(k - r);
    out[k] = factor * falling * std::pow(s, k - order);
  }
}

void fourier(int n, double xr, int order, double w, double* out) {
  out[0] = order == 0 ? 1.0 : 0.0;
  for (int k = 1; k <= n; ++k) {
    const double kw = k * w;
    const double a = kw * xr;
    const double c = std::cos(a), s = std::sin(a), f = std::pow(kw, order);
    // d^r cos = cos(a + r pi/2), d^r sin = sin(a + r pi/2), times (k w)^r.
    switch (order) {
      case 0: out[2 * k - 1] = c; out[2 * k] = s; break;
      case 1: out[2 * k - 1] = -f * s; out[2 * k] = f * c; break;
      case 2: out[2 * k - 1] = -f * c; out[2 * k] = -f * s; break;
      default: out[2 * k - 1] = f * s; out[2 * k] = -f * c; break;
    }
  }
}

}  // namespace

const char* to_string(BasisKind k) {
  switch (k) {
    case BasisKind::kChebyshev: return "chebyshev";
    case BasisKind::kMonomial: return "monomial";
    case BasisKind::kFourier: return "fourier";
  }
  return "?";
}

FunctionBasis::FunctionBasis(BasisKind kind, int degree, double x0, double x1)
    : kind_(kind), degree_(degree), x0_(x0), x1_(x1) {
  if (degree < 0) throw std::invalid_argument("FunctionBasis: negative degree");
  if (!(x1 > x0)) throw std::invalid_argument("FunctionBasis: empty interval");
}

int FunctionBasis::size() const { return kind_ == BasisKind::kFourier ? 2 * degree_ + 1 : degree_ + 1; }

void FunctionBasis::evaluate(double x, int order, double* out) const {
  if (order < 0 || order > kMaxOrder) throw std::invalid_argument("FunctionBasis: derivative order above 3");
  const double span = x1_ - x0_;
  switch (kind_) {
    case BasisKind::kChebyshev: chebyshev(degree_, 2.0 * (x - x0_) / span - 1.0, order, 2.0 / span, out); break;
    case BasisKind::kMonomial: monomial(degree_, (x - x0_) / span, order, 1.0 / span, out); break;
    case BasisKind::kFourier: fourier(degree_, x - x0_, order, kTwoPi / span, out); break;
  }
}

double FittedFunction::operator()(double x, int order) const {
  std::vector<double> phi(static_cast<size_t>(basis.size()));
  basis.evaluate(x, order, phi.data());
  double v = order == 0 ? slope * (x - basis.x0()) : (order == 1 ? slope : 0.0);
  for (size_t k = 0; k < phi.size() && k < coefficients.size(); ++k) v += coefficients[k] * phi[k];
  return v;
}

}  // namespace synth::geometry
