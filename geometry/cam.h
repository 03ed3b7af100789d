#pragma once
// Disk cam with an oscillating roller follower, in the cam-design frame:
// follower pivot O at the origin, arm of length L to the roller centre
// B = L e(psi), e(psi) = (cos psi, sin psi), n(psi) = (-sin psi, cos psi);
// psi(theta) is the arm angle (rise = increasing psi) at cam angle theta;
// the cam turns about its centre C by theta in direction sigma (+1 CCW, -1
// CW) relative to the follower's frame; k = sigma dpsi/dtheta. SI units,
// radians; derivatives per radian of cam angle.
#include <cmath>
#include <vector>

#include "geometry/ordered_match.h"

namespace synth::geometry {

struct FollowerState {
  double psi = 0.0;    // rad
  double dpsi = 0.0;   // d psi / d theta
  double ddpsi = 0.0;  // d2 psi / d theta2
};

struct CamSetup {
  double follower_length = 1.0;  // L
  double roller_radius = 0.0;    // R_r
  int sigma = 1;                 // cam rotation relative to the follower frame
  Point2 center;                 // C
};

// Pressure angle (rad): between the common normal at contact, which passes
// through the roller centre and the instant centre I = C / (1 - k), and the
// roller's direction of motion n(psi): tan alpha = (C.e - (1 - k) L) / (-C.n).
// |alpha| > pi/2 where C is not behind the roller (C.n >= 0).
double pressure_angle(const CamSetup& cam, const FollowerState& s);

// Roller centre in the follower frame.
Point2 roller_centre(const CamSetup& cam, const FollowerState& s);
// Pitch curve point, in the cam's own frame: Rot(-sigma theta) (B - C).
Point2 pitch_point(const CamSetup& cam, double theta, const FollowerState& s);
// Its derivative d/dtheta (analytic).
Point2 pitch_tangent(const CamSetup& cam, double theta, const FollowerState& s);
// Signed curvature of the pitch curve, positive where it is convex (the
// pitch curve runs round C in direction -sigma). Analytic.
double pitch_curvature(const CamSetup& cam, const FollowerState& s);
// The pitch radius rho = 1 / kappa (SPEC §8: the undercut check compares it
// with R_r on convex parts), signed like kappa: positive where convex, 0
// where the pitch curve stops (kappa infinite), infinite where it is straight.
double pitch_radius(const CamSetup& cam, const FollowerState& s);
// The undercut condition's bound on the convex pitch curvature (1/m, or 1/L
// with follower_length 1): the roller, R_r = roller_ratio L, with a margin,
// must fit inside the pitch curve, kappa <= 1 / (R_r (1 + margin_ratio)).
// No roller (R_r = 0): a bound so large it never binds.
double max_convex_pitch_curvature(double roller_ratio, double margin_ratio, double follower_length);
// Cam profile point (cam frame): the pitch point moved R_r towards the cam
// along the pitch curve's normal.
Point2 profile_point(const CamSetup& cam, double theta, const FollowerState& s);

// Envelope of the boundary lines of |alpha| <= alpha_max over theta (where
// dpsi != 0), one family per sign: E(theta) = L cos a [(1 - k) e(psi + s a)
// - (k' / psi') n(psi + s a)], k' = sigma psi''.
Point2 pressure_envelope(double follower_length, int sigma, double alpha_max, int sign, const FollowerState& s);

// The half-planes |alpha| <= alpha_max at one sample, for C behind the
// roller: u1.C <= r and u2.C >= r (u1 = e(psi + a), u2 = e(psi - a),
// r = (1 - k) L cos a). With k > 0 the first binds, with k < 0 the second.
struct PressureHalfPlanes {
  Point2 u_upper, u_lower;
  double r = 0.0;
};
PressureHalfPlanes pressure_half_planes(double follower_length, int sigma, double alpha_max, const FollowerState& s);

// The same two conditions as values, templated on the scalar so that the
// follower state and the cam centre can be optimization variables (the
// linkage problem that knows its cam): out[0] = u1.C - r <= 0 and
// out[1] = u2.C - r >= 0 hold exactly when |alpha| <= alpha_max.
template <typename T>
void pressure_conditions(double follower_length, int sigma, double alpha_max, const T& psi, const T& dpsi,
                         const T* center, T* out) {
  using std::cos;
  using std::sin;
  const T k = double(sigma) * dpsi;
  const T r = (1.0 - k) * follower_length * std::cos(alpha_max);
  out[0] = cos(psi + alpha_max) * center[0] + sin(psi + alpha_max) * center[1] - r;
  out[1] = cos(psi - alpha_max) * center[0] + sin(psi - alpha_max) * center[1] - r;
}

// Signed curvature of the pitch curve (positive where convex), the one
// definition behind pitch_curvature and so of the pitch-curve radius of
// curvature rho = 1 / kappa that the undercut check (SPEC §8) compares
// with the roller radius on convex parts: with V = B' - sigma J (B - C) and
// V' = B'' - sigma J B' - sigma J V (the pitch tangent and its derivative
// before the rotation Rot(-sigma theta)), kappa = -sigma (V x V') / |V|^3.
// Returns false where the pitch curve stops (|V| = 0).
template <typename T>
bool pitch_curvature_of(double follower_length, int sigma, const T& psi, const T& dpsi, const T& ddpsi,
                        const T* center, T* kappa) {
  using std::cos;
  using std::sin;
  using std::sqrt;
  const double L = follower_length, sg = sigma;
  const T ex = cos(psi), ey = sin(psi), nx = -ey, ny = ex;
  const T b1x = L * dpsi * nx, b1y = L * dpsi * ny;
  const T b2x = L * (ddpsi * nx - dpsi * dpsi * ex), b2y = L * (ddpsi * ny - dpsi * dpsi * ey);
  const T wx = L * ex - center[0], wy = L * ey - center[1];  // B - C
  const T vx = b1x + sg * wy, vy = b1y - sg * wx;              // B' - sigma J (B - C)
  const T dvx = b2x + sg * b1y + sg * vy, dvy = b2y - sg * b1x - sg * vx;
  const T speed2 = vx * vx + vy * vy;
  if (!(speed2 > T(1e-18))) return false;
  *kappa = -sg * (vx * dvy - vy * dvx) / (speed2 * sqrt(speed2));
  return true;
}

}  // namespace synth::geometry
