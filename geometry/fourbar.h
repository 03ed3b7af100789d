#pragma once
// Planar four-bar linkage: crank pivot A, crank AB (a), coupler BC (b),
// rocker DC (c), frame AD (d) at frame angle psi, and a coupler point P at
// distance e from B and angle gamma from the coupler line B->C.
// Angles are absolute (from +x, counter-clockwise), in radians; lengths in
// metres. The hip is the origin, x forward, y up.
#include <array>
#include <cmath>
#include <complex>
#include <vector>

namespace synth::geometry {

// Index of each design variable in the 9-vector used by the optimizers.
enum FourBarParam : int {
  kPivotX = 0, kPivotY, kCrank, kCoupler, kRocker, kFrame, kFrameAngle,
  kPointDistance, kPointAngle, kNumFourBarParams
};

struct FourBar {
  std::array<double, kNumFourBarParams> p{};  // see FourBarParam
  int branch = 1;  // +1: C to the left of B->D, -1: to the right

  double crank() const { return p[kCrank]; }
  double coupler() const { return p[kCoupler]; }
  double rocker() const { return p[kRocker]; }
  double frame() const { return p[kFrame]; }
  double pivot_x() const { return p[kPivotX]; }
  double pivot_y() const { return p[kPivotY]; }
  // Rocker pivot D = A + d (cos psi, sin psi).
  double rocker_pivot_x() const { return p[kPivotX] + p[kFrame] * std::cos(p[kFrameAngle]); }
  double rocker_pivot_y() const { return p[kPivotY] + p[kFrame] * std::sin(p[kFrameAngle]); }
};

template <typename T>
struct FourBarPose {
  T bx, by;  // crank joint B
  T cx, cy;  // rocker joint C
  T px, py;  // coupler point P
};

// Position of every joint at crank angle theta on the given assembly branch:
// the coupler point of Eq. 2.14, with C where the loop closes (Eq. 2.15).
// Returns false where the loop cannot close (|B - D| outside [|b - c|, b + c]).
// Templated so that Ceres can differentiate it (T = double or ceres::Jet).
template <typename T>
bool fourbar_pose(const T* q, int branch, const T& theta, FourBarPose<T>* pose) {
  using std::cos;
  using std::sin;
  using std::sqrt;
  const T& ax = q[kPivotX];
  const T& ay = q[kPivotY];
  const T& a = q[kCrank];
  const T& b = q[kCoupler];
  const T& c = q[kRocker];
  const T& d = q[kFrame];
  const T dx = ax + d * cos(q[kFrameAngle]);
  const T dy = ay + d * sin(q[kFrameAngle]);
  pose->bx = ax + a * cos(theta);
  pose->by = ay + a * sin(theta);
  const T ux = dx - pose->bx;
  const T uy = dy - pose->by;
  const T f2 = ux * ux + uy * uy;
  if (!(f2 > T(0))) return false;
  const T f = sqrt(f2);
  const T along = (b * b - c * c + f2) / (T(2) * f);
  const T h2 = b * b - along * along;
  if (!(h2 > T(0))) return false;
  const T h = T(double(branch)) * sqrt(h2);
  const T ex = ux / f;
  const T ey = uy / f;
  pose->cx = pose->bx + along * ex - h * ey;
  pose->cy = pose->by + along * ey + h * ex;
  // Coupler direction and the coupler point at (e, gamma) from it.
  const T kx = (pose->cx - pose->bx) / b;
  const T ky = (pose->cy - pose->by) / b;
  const T cg = cos(q[kPointAngle]);
  const T sg = sin(q[kPointAngle]);
  const T& e = q[kPointDistance];
  pose->px = pose->bx + e * (kx * cg - ky * sg);
  pose->py = pose->by + e * (kx * sg + ky * cg);
  return true;
}

enum class GrashofClass {
  kCrankRocker,      // shortest link is the crank: it turns fully, rocker oscillates
  kDoubleCrank,      // shortest link is the frame (drag link)
  kRockerCrank,      // shortest link is the rocker
  kDoubleRockerGrashof,  // shortest link is the coupler
  kChangePoint,      // s + l = p + q: can fold, branch is not guaranteed
  kNonGrashof,       // s + l > p + q: no link turns fully (triple rocker)
};
const char* to_string(GrashofClass g);
GrashofClass grashof_class(double crank, double coupler, double rocker, double frame,
                           double rel_tol = 1e-12);

// Transmission angle mu (between coupler and rocker, radians in [0, pi]) at
// crank angle theta; NaN where the loop cannot close.
double transmission_angle(const FourBar& fb, double theta);
// Extremes of the transmission angle over a full crank turn, in closed form
// (they occur where B is nearest to and farthest from D). Returns false if
// the loop fails to close somewhere on the turn.
bool transmission_range(const FourBar& fb, double* mu_min, double* mu_max);

struct CurveSample {
  double theta;
  double x, y;
  bool valid;
};
// n samples at theta = theta0 + 2 pi k / n, k = 0..n-1.
std::vector<CurveSample> sample_coupler_curve(const FourBar& fb, int n, double theta0 = 0.0);

// Coupler point and its derivative with respect to the crank angle (Eq. 2.18
// with phi' of Eq. 2.19, by forward-mode differentiation of fourbar_pose).
bool coupler_point(const FourBar& fb, double theta, double* x, double* y,
                   double* dx_dtheta = nullptr, double* dy_dtheta = nullptr);

// The linkage moved by x -> z x + t (complex z: rotation by arg z, scale by
// |z|): its coupler curve is the curve so moved, at the same crank angles.
FourBar transformed(const FourBar& fb, std::complex<double> z, std::complex<double> t);

}  // namespace synth::geometry
