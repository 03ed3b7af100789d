#include "geometry/fourbar_dimensions.h"

#include <ceres/jet.h>
#include <gtest/gtest.h>

#include <cmath>

#include "common/units.h"
#include "tests/support/sample_linkage.h"

namespace synth::geometry {
namespace {

bool point_of_dims(const double* q, int branch, double theta, double* x, double* y) {
  double p[kNumFourBarParams];
  fourbar_params_of_dims(q, p);
  FourBarPose<double> pose;
  if (!fourbar_pose(p, branch, theta, &pose)) return false;
  *x = pose.px;
  *y = pose.py;
  return true;
}

TEST(FourBarDimensions, RoundTripThroughTheDrawing) {
  const FourBar fb = sample_linkage();
  double q[kNumDrawingDims], p[kNumFourBarParams];
  dims_of_fourbar_params(fb.p.data(), q);
  fourbar_params_of_dims(q, p);
  for (int k = 0; k < kNumFourBarParams; ++k) EXPECT_NEAR(p[k], fb.p[static_cast<size_t>(k)], 1e-14) << k;
  EXPECT_NEAR(q[kDimPivotDx], fb.rocker_pivot_x(), 1e-15);
  EXPECT_NEAR(std::hypot(q[kDimPointAlong], q[kDimPointAcross]), fb.p[kPointDistance], 1e-15);
}

// The closed form against central differences of the pose and against
// Ceres' forward-mode derivatives through the drawing's parametrization.
TEST(FourBarDimensions, ClosedFormSensitivityEqualsCentralDifferencesAndJets) {
  const FourBar fb = sample_linkage();
  double q0[kNumDrawingDims];
  dims_of_fourbar_params(fb.p.data(), q0);
  using J = ceres::Jet<double, kNumDrawingDims>;
  for (int t = 0; t < 24; ++t) {
    const double theta = kTwoPi * t / 24;
    double x = 0, y = 0;
    std::array<double, kNumDrawingDims> dx, dy;
    ASSERT_TRUE(coupler_point_sensitivity(fb.p.data(), fb.branch, theta, &x, &y, &dx, &dy));
    double x0 = 0, y0 = 0;
    ASSERT_TRUE(point_of_dims(q0, fb.branch, theta, &x0, &y0));
    EXPECT_NEAR(x, x0, 1e-14);
    EXPECT_NEAR(y, y0, 1e-14);
    J qj[kNumDrawingDims], pj[kNumFourBarParams];
    for (int k = 0; k < kNumDrawingDims; ++k) qj[k] = J(q0[k], k);
    fourbar_params_of_dims(qj, pj);
    FourBarPose<J> pose;
    ASSERT_TRUE(fourbar_pose(pj, fb.branch, J(theta), &pose));
    for (int k = 0; k < kNumDrawingDims; ++k) {
      constexpr double h = 1e-6;
      double qp[kNumDrawingDims], qm[kNumDrawingDims];
      std::copy(q0, q0 + kNumDrawingDims, qp);
      std::copy(q0, q0 + kNumDrawingDims, qm);
      qp[k] += h;
      qm[k] -= h;
      double xp = 0, yp = 0, xm = 0, ym = 0;
      ASSERT_TRUE(point_of_dims(qp, fb.branch, theta, &xp, &yp));
      ASSERT_TRUE(point_of_dims(qm, fb.branch, theta, &xm, &ym));
      EXPECT_NEAR(dx[static_cast<size_t>(k)], (xp - xm) / (2 * h), 1e-7) << drawing_dim_name(k) << " at " << t;
      EXPECT_NEAR(dy[static_cast<size_t>(k)], (yp - ym) / (2 * h), 1e-7) << drawing_dim_name(k) << " at " << t;
      EXPECT_NEAR(dx[static_cast<size_t>(k)], pose.px.v[k], 1e-11) << drawing_dim_name(k);
      EXPECT_NEAR(dy[static_cast<size_t>(k)], pose.py.v[k], 1e-11) << drawing_dim_name(k);
    }
  }
}

// The chain rule through the drawing against Jets over the parameters:
// for f(p) = sum_k w_k q_k(p) the gradient is J^T w.
TEST(FourBarDimensions, DimsGradientMapsToTheParametersGradient) {
  const FourBar fb = sample_linkage();
  using J = ceres::Jet<double, kNumFourBarParams>;
  J pj[kNumFourBarParams], qj[kNumDrawingDims];
  for (int k = 0; k < kNumFourBarParams; ++k) pj[k] = J(fb.p[static_cast<size_t>(k)], k);
  dims_of_fourbar_params(pj, qj);
  const double w[kNumDrawingDims] = {0.3, -1.2, 0.7, 2.0, -0.4, 1.1, 0.9, -2.5, 0.6};
  J f(0.0);
  for (int k = 0; k < kNumDrawingDims; ++k) f += w[k] * qj[k];
  double g[kNumFourBarParams];
  params_gradient_of_dims_gradient(fb.p.data(), w, g);
  for (int k = 0; k < kNumFourBarParams; ++k) EXPECT_NEAR(g[k], f.v[k], 1e-14) << k;
}

TEST(FourBarDimensions, TranslatingBothPivotsTranslatesTheCouplerPoint) {
  const FourBar fb = sample_linkage();
  double x = 0, y = 0;
  std::array<double, kNumDrawingDims> dx, dy;
  ASSERT_TRUE(coupler_point_sensitivity(fb.p.data(), fb.branch, 1.0, &x, &y, &dx, &dy));
  EXPECT_NEAR(dx[kDimPivotAx] + dx[kDimPivotDx], 1.0, 1e-12);
  EXPECT_NEAR(dy[kDimPivotAx] + dy[kDimPivotDx], 0.0, 1e-12);
  EXPECT_NEAR(dx[kDimPivotAy] + dx[kDimPivotDy], 0.0, 1e-12);
  EXPECT_NEAR(dy[kDimPivotAy] + dy[kDimPivotDy], 1.0, 1e-12);
}

}  // namespace
}  // namespace synth::geometry
