#pragma once
// The four-bar as a workshop draws it: nine dimensions, all lengths (m),
// each made to its own tolerance. Crank pivot A (x, y), rocker pivot D
// (x, y), crank a, coupler b, rocker c, and the coupler point P in the
// coupler's frame: along B->C and across it (to its left). Templated (for
// Ceres Jets) both ways, and the coupler point's exact derivatives with
// respect to them at a fixed crank angle, in closed form from the loop's
// closure |B + b k(phi) - D| = c:
//   dphi/dq = -F_q / F_phi,  F = |C - D|^2 - c^2,  F_phi = 2 b w.n,
//   dP/dq = (dP/dq)_phi + (u n - v k) dphi/dq,
// with k the coupler's direction, n = k turned by +90 deg, w = C - D,
// (u, v) the coupler point along and across.
#include <array>
#include <cmath>

#include "geometry/fourbar.h"

namespace synth::geometry {

enum DrawingDim : int {
  kDimPivotAx = 0, kDimPivotAy, kDimPivotDx, kDimPivotDy, kDimCrank, kDimCoupler, kDimRocker,
  kDimPointAlong, kDimPointAcross, kNumDrawingDims
};
inline const char* drawing_dim_name(int k) {
  static const char* const kNames[kNumDrawingDims] = {
      "crank_pivot_x_m", "crank_pivot_y_m", "rocker_pivot_x_m",      "rocker_pivot_y_m",      "crank_m",
      "coupler_m",       "rocker_m",        "coupler_point_along_m", "coupler_point_across_m"};
  return kNames[k];
}

// The four-bar's parameters (FourBarParam order) of drawing dimensions.
template <typename T>
void fourbar_params_of_dims(const T* q, T* p) {
  using std::atan2;
  using std::sqrt;
  const T dx = q[kDimPivotDx] - q[kDimPivotAx], dy = q[kDimPivotDy] - q[kDimPivotAy];
  p[kPivotX] = q[kDimPivotAx];
  p[kPivotY] = q[kDimPivotAy];
  p[kCrank] = q[kDimCrank];
  p[kCoupler] = q[kDimCoupler];
  p[kRocker] = q[kDimRocker];
  p[kFrame] = sqrt(dx * dx + dy * dy);
  p[kFrameAngle] = atan2(dy, dx);
  p[kPointDistance] = sqrt(q[kDimPointAlong] * q[kDimPointAlong] + q[kDimPointAcross] * q[kDimPointAcross]);
  p[kPointAngle] = atan2(q[kDimPointAcross], q[kDimPointAlong]);
}

// The drawing dimensions of the four-bar's parameters.
template <typename T>
void dims_of_fourbar_params(const T* p, T* q) {
  using std::cos;
  using std::sin;
  q[kDimPivotAx] = p[kPivotX];
  q[kDimPivotAy] = p[kPivotY];
  q[kDimPivotDx] = p[kPivotX] + p[kFrame] * cos(p[kFrameAngle]);
  q[kDimPivotDy] = p[kPivotY] + p[kFrame] * sin(p[kFrameAngle]);
  q[kDimCrank] = p[kCrank];
  q[kDimCoupler] = p[kCoupler];
  q[kDimRocker] = p[kRocker];
  q[kDimPointAlong] = p[kPointDistance] * cos(p[kPointAngle]);
  q[kDimPointAcross] = p[kPointDistance] * sin(p[kPointAngle]);
}

// A gradient over the drawing dimensions as one over the four-bar's
// parameters (the chain rule through dims_of_fourbar_params).
template <typename T>
void params_gradient_of_dims_gradient(const T* p, const T* g_q, T* g_p) {
  using std::cos;
  using std::sin;
  const T cf = cos(p[kFrameAngle]), sf = sin(p[kFrameAngle]);
  const T cg = cos(p[kPointAngle]), sg = sin(p[kPointAngle]);
  const T& d = p[kFrame];
  const T& e = p[kPointDistance];
  g_p[kPivotX] = g_q[kDimPivotAx] + g_q[kDimPivotDx];
  g_p[kPivotY] = g_q[kDimPivotAy] + g_q[kDimPivotDy];
  g_p[kCrank] = g_q[kDimCrank];
  g_p[kCoupler] = g_q[kDimCoupler];
  g_p[kRocker] = g_q[kDimRocker];
  g_p[kFrame] = g_q[kDimPivotDx] * cf + g_q[kDimPivotDy] * sf;
  g_p[kFrameAngle] = d * (g_q[kDimPivotDy] * cf - g_q[kDimPivotDx] * sf);
  g_p[kPointDistance] = g_q[kDimPointAlong] * cg + g_q[kDimPointAcross] * sg;
  g_p[kPointAngle] = e * (g_q[kDimPointAcross] * cg - g_q[kDimPointAlong] * sg);
}

// The coupler point at crank angle theta and its derivatives with respect
// to each drawing dimension (dx[k], dy[k]); false where the loop fails to close.
template <typename T>
bool coupler_point_sensitivity(const T* p, int branch, const T& theta, T* px, T* py,
                               std::array<T, kNumDrawingDims>* dx, std::array<T, kNumDrawingDims>* dy) {
  using std::cos;
  using std::sin;
  FourBarPose<T> pose;
  if (!fourbar_pose(p, branch, theta, &pose)) return false;
  T q[kNumDrawingDims];
  dims_of_fourbar_params(p, q);
  const T& b = p[kCoupler];
  const T kx = (pose.cx - pose.bx) / b, ky = (pose.cy - pose.by) / b;
  const T nx = -ky, ny = kx;
  const T wx = pose.cx - q[kDimPivotDx], wy = pose.cy - q[kDimPivotDy];
  const T ux = cos(theta), uy = sin(theta);
  const T f_phi = T(2.0) * b * (wx * nx + wy * ny);
  // dF/dq (F = |w|^2 - c^2) and P's explicit derivatives, phi held.
  const T two(2.0);
  const std::array<T, kNumDrawingDims> f_q = {two * wx, two * wy, -two * wx, -two * wy, two * (wx * ux + wy * uy),
                                              two * (wx * kx + wy * ky), -two * p[kRocker], T(0.0), T(0.0)};
  const T zero(0.0), one(1.0);
  const std::array<T, kNumDrawingDims> ex = {one, zero, zero, zero, ux, zero, zero, kx, nx};
  const std::array<T, kNumDrawingDims> ey = {zero, one, zero, zero, uy, zero, zero, ky, ny};
  const T& u = q[kDimPointAlong];
  const T& v = q[kDimPointAcross];
  const T p_phi_x = u * nx - v * kx, p_phi_y = u * ny - v * ky;
  for (int k = 0; k < kNumDrawingDims; ++k) {
    const T dphi = -f_q[static_cast<size_t>(k)] / f_phi;
    (*dx)[static_cast<size_t>(k)] = ex[static_cast<size_t>(k)] + p_phi_x * dphi;
    (*dy)[static_cast<size_t>(k)] = ey[static_cast<size_t>(k)] + p_phi_y * dphi;
  }
  *px = pose.px;
  *py = pose.py;
  return true;
}

}  // namespace synth::geometry
