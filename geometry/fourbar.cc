#include "geometry/fourbar.h"

#include <algorithm>
#include <limits>

#include "common/units.h"

namespace synth::geometry {

const char* to_string(GrashofClass g) {
  switch (g) {
    case GrashofClass::kCrankRocker: return "crank-rocker";
    case GrashofClass::kDoubleCrank: return "double-crank";
    case GrashofClass::kRockerCrank: return "rocker-crank";
    case GrashofClass::kDoubleRockerGrashof: return "grashof-double-rocker";
    case GrashofClass::kChangePoint: return "change-point";
    case GrashofClass::kNonGrashof: return "non-grashof-triple-rocker";
  }
  return "unknown";
}

GrashofClass grashof_class(double crank, double coupler, double rocker, double frame,
                           double rel_tol) {
  std::array<double, 4> l{crank, coupler, rocker, frame};
  std::array<double, 4> sorted = l;
  std::sort(sorted.begin(), sorted.end());
  const double lhs = sorted[0] + sorted[3];
  const double rhs = sorted[1] + sorted[2];
  const double tol = rel_tol * rhs;
  if (lhs > rhs + tol) return GrashofClass::kNonGrashof;
  if (lhs > rhs - tol) return GrashofClass::kChangePoint;
  const double s = sorted[0];
  if (crank == s) return GrashofClass::kCrankRocker;
  if (frame == s) return GrashofClass::kDoubleCrank;
  if (rocker == s) return GrashofClass::kRockerCrank;
  return GrashofClass::kDoubleRockerGrashof;
}

namespace {
double mu_at_distance(const FourBar& fb, double f) {
  const double b = fb.coupler(), c = fb.rocker();
  const double cm = (b * b + c * c - f * f) / (2.0 * b * c);
  if (cm < -1.0 || cm > 1.0) return std::numeric_limits<double>::quiet_NaN();
  return std::acos(cm);
}
}  // namespace

double transmission_angle(const FourBar& fb, double theta) {
  const double bx = fb.pivot_x() + fb.crank() * std::cos(theta);
  const double by = fb.pivot_y() + fb.crank() * std::sin(theta);
  return mu_at_distance(fb, std::hypot(fb.rocker_pivot_x() - bx, fb.rocker_pivot_y() - by));
}

bool transmission_range(const FourBar& fb, double* mu_min, double* mu_max) {
  // |B - D| runs monotonically between |d - a| and d + a; mu grows with it.
  const double lo = mu_at_distance(fb, std::abs(fb.frame() - fb.crank()));
  const double hi = mu_at_distance(fb, fb.frame() + fb.crank());
  if (std::isnan(lo) || std::isnan(hi)) return false;
  *mu_min = lo;
  *mu_max = hi;
  return true;
}

std::vector<CurveSample> sample_coupler_curve(const FourBar& fb, int n, double theta0) {
  std::vector<CurveSample> out(static_cast<size_t>(n));
  for (int k = 0; k < n; ++k) {
    const double theta = theta0 + kTwoPi * k / n;
    FourBarPose<double> pose;
    CurveSample& s = out[static_cast<size_t>(k)];
    s.theta = theta;
    s.valid = fourbar_pose(fb.p.data(), fb.branch, theta, &pose);
    s.x = s.valid ? pose.px : std::numeric_limits<double>::quiet_NaN();
    s.y = s.valid ? pose.py : std::numeric_limits<double>::quiet_NaN();
  }
  return out;
}

namespace {
// Minimal forward-mode dual number for d/dtheta without pulling Ceres into geometry.
struct Dual {
  double v, d;
  Dual(double value = 0.0, double deriv = 0.0) : v(value), d(deriv) {}
};
Dual operator+(Dual a, Dual b) { return {a.v + b.v, a.d + b.d}; }
Dual operator-(Dual a, Dual b) { return {a.v - b.v, a.d - b.d}; }
Dual operator*(Dual a, Dual b) { return {a.v * b.v, a.d * b.v + a.v * b.d}; }
Dual operator/(Dual a, Dual b) { return {a.v / b.v, (a.d * b.v - a.v * b.d) / (b.v * b.v)}; }
bool operator>(Dual a, Dual b) { return a.v > b.v; }
Dual cos(Dual a) { return {std::cos(a.v), -std::sin(a.v) * a.d}; }
Dual sin(Dual a) { return {std::sin(a.v), std::cos(a.v) * a.d}; }
Dual sqrt(Dual a) {
  const double s = std::sqrt(a.v);
  return {s, a.d / (2.0 * s)};
}
}  // namespace

// Eq. 2.18 and Eq. 2.19 by the chain rule through fourbar_pose.
bool coupler_point(const FourBar& fb, double theta, double* x, double* y, double* dx_dtheta,
                   double* dy_dtheta) {
  std::array<Dual, kNumFourBarParams> q;
  for (int i = 0; i < kNumFourBarParams; ++i) q[static_cast<size_t>(i)] = Dual(fb.p[static_cast<size_t>(i)]);
  FourBarPose<Dual> pose;
  if (!fourbar_pose(q.data(), fb.branch, Dual(theta, 1.0), &pose)) return false;
  *x = pose.px.v;
  *y = pose.py.v;
  if (dx_dtheta) *dx_dtheta = pose.px.d;
  if (dy_dtheta) *dy_dtheta = pose.py.d;
  return true;
}

FourBar transformed(const FourBar& fb, std::complex<double> z, std::complex<double> t) {
  FourBar out = fb;
  const std::complex<double> a = z * std::complex<double>(fb.pivot_x(), fb.pivot_y()) + t;
  out.p[kPivotX] = a.real();
  out.p[kPivotY] = a.imag();
  for (int k : {kCrank, kCoupler, kRocker, kFrame, kPointDistance}) out.p[static_cast<size_t>(k)] *= std::abs(z);
  out.p[kFrameAngle] += std::arg(z);
  return out;
}

}  // namespace synth::geometry
