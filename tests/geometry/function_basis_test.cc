#include "geometry/function_basis.h"

#include <cmath>
#include <vector>

#include <gtest/gtest.h>

namespace synth::geometry {
namespace {

// Central difference of order-(r-1) values, to check the order-r derivative.
double central(const FunctionBasis& b, int k, double x, int order, double h) {
  std::vector<double> lo(static_cast<size_t>(b.size())), hi(lo.size());
  b.evaluate(x - h, order - 1, lo.data());
  b.evaluate(x + h, order - 1, hi.data());
  return (hi[static_cast<size_t>(k)] - lo[static_cast<size_t>(k)]) / (2 * h);
}

class BasisDerivatives : public ::testing::TestWithParam<BasisKind> {};

TEST_P(BasisDerivatives, MatchFiniteDifferencesUpToThirdOrder) {
  const FunctionBasis b(GetParam(), 9, 0.0, 360.0);
  std::vector<double> d(static_cast<size_t>(b.size()));
  for (double x : {0.0, 17.0, 123.4, 250.0, 360.0}) {
    for (int order = 1; order <= 3; ++order) {
      b.evaluate(x, order, d.data());
      for (int k = 0; k < b.size(); ++k) {
        const double fd = central(b, k, x, order, 1e-3);
        const double scale = std::max(1e-6, std::abs(fd));
        EXPECT_NEAR(d[static_cast<size_t>(k)], fd, 1e-5 * scale + 1e-12) << to_string(GetParam()) << " k=" << k
                                                                          << " order=" << order << " x=" << x;
      }
    }
  }
}

INSTANTIATE_TEST_SUITE_P(All, BasisDerivatives,
                         ::testing::Values(BasisKind::kChebyshev, BasisKind::kMonomial, BasisKind::kFourier));

TEST(FunctionBasis, ChebyshevIsCosineOfArccos) {
  const FunctionBasis b(BasisKind::kChebyshev, 12, -1.0, 1.0);
  std::vector<double> v(13);
  for (double t : {-1.0, -0.3, 0.0, 0.77, 1.0}) {
    b.evaluate(t, 0, v.data());
    for (int k = 0; k <= 12; ++k) EXPECT_NEAR(v[static_cast<size_t>(k)], std::cos(k * std::acos(t)), 1e-12);
  }
}

TEST(FunctionBasis, FourierIsPeriodicInEveryDerivative) {
  const FunctionBasis b(BasisKind::kFourier, 6, 10.0, 370.0);
  std::vector<double> s(13), e(13);
  for (int order = 0; order <= 3; ++order) {
    b.evaluate(10.0, order, s.data());
    b.evaluate(370.0, order, e.data());
    for (int k = 0; k < 13; ++k) EXPECT_NEAR(s[static_cast<size_t>(k)], e[static_cast<size_t>(k)], 1e-9);
  }
}

TEST(FittedFunction, LinearTermAndCoefficients) {
  FittedFunction f;
  f.basis = FunctionBasis(BasisKind::kMonomial, 2, 0.0, 2.0);
  f.coefficients = {1.0, 0.0, 4.0};  // 1 + 4 s^2, s = x/2
  f.slope = 3.0;
  EXPECT_DOUBLE_EQ(f(1.0), 3.0 + 1.0 + 1.0);
  EXPECT_DOUBLE_EQ(f(1.0, 1), 3.0 + 2.0);  // d/dx (x^2) = 2x
  EXPECT_DOUBLE_EQ(f(1.0, 2), 2.0);
  EXPECT_DOUBLE_EQ(f(1.0, 3), 0.0);
}

}  // namespace
}  // namespace synth::geometry
