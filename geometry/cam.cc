#include "geometry/cam.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "geometry/rotate.h"

namespace synth::geometry {
namespace {

Point2 add(Point2 a, Point2 b) { return {a.x + b.x, a.y + b.y}; }
Point2 sub(Point2 a, Point2 b) { return {a.x - b.x, a.y - b.y}; }
Point2 scale(double s, Point2 a) { return {s * a.x, s * a.y}; }
Point2 perp(Point2 a) { return {-a.y, a.x}; }  // J a: rotation by +90 deg
double dot(Point2 a, Point2 b) { return a.x * b.x + a.y * b.y; }
Point2 unit(double psi) { return {std::cos(psi), std::sin(psi)}; }

// V = B' - sigma J (B - C) and V' = B'' - sigma J B' - sigma J V: the pitch
// tangent and its derivative before the rotation Rot(-sigma theta).
void pitch_derivatives(const CamSetup& cam, const FollowerState& s, Point2* v, Point2* dv) {
  const double L = cam.follower_length, sg = cam.sigma;
  const Point2 e = unit(s.psi), n = perp(e);
  const Point2 b = scale(L, e);
  const Point2 b1 = scale(L * s.dpsi, n);
  const Point2 b2 = add(scale(L * s.ddpsi, n), scale(-L * s.dpsi * s.dpsi, e));
  *v = sub(b1, scale(sg, perp(sub(b, cam.center))));
  *dv = sub(sub(b2, scale(sg, perp(b1))), scale(sg, perp(*v)));
}

}  // namespace

double pressure_angle(const CamSetup& cam, const FollowerState& s) {
  const double k = cam.sigma * s.dpsi;
  const Point2 e = unit(s.psi), n = perp(e);
  return std::atan2(dot(cam.center, e) - (1.0 - k) * cam.follower_length, -dot(cam.center, n));
}

Point2 roller_centre(const CamSetup& cam, const FollowerState& s) { return scale(cam.follower_length, unit(s.psi)); }

Point2 pitch_point(const CamSetup& cam, double theta, const FollowerState& s) {
  return rotate(-cam.sigma * theta, sub(roller_centre(cam, s), cam.center));
}

Point2 pitch_tangent(const CamSetup& cam, double theta, const FollowerState& s) {
  Point2 v, dv;
  pitch_derivatives(cam, s, &v, &dv);
  return rotate(-cam.sigma * theta, v);
}

double pitch_curvature(const CamSetup& cam, const FollowerState& s) {
  const double c[2] = {cam.center.x, cam.center.y};
  double kappa = std::numeric_limits<double>::infinity();
  pitch_curvature_of(cam.follower_length, cam.sigma, s.psi, s.dpsi, s.ddpsi, c, &kappa);
  return kappa;
}

double pitch_radius(const CamSetup& cam, const FollowerState& s) { return 1.0 / pitch_curvature(cam, s); }

double max_convex_pitch_curvature(double roller_ratio, double margin_ratio, double follower_length) {
  return 1.0 / std::max(1e-12, roller_ratio * (1.0 + margin_ratio) * follower_length);
}

Point2 profile_point(const CamSetup& cam, double theta, const FollowerState& s) {
  const Point2 t = pitch_tangent(cam, theta, s);
  const double len = std::hypot(t.x, t.y);
  // Orientation -sigma: for a CCW curve (sigma = -1) the inward normal is J t.
  const Point2 inward = scale(-cam.sigma / len, perp(t));
  return add(pitch_point(cam, theta, s), scale(cam.roller_radius, inward));
}

Point2 pressure_envelope(double L, int sigma, double a, int sign, const FollowerState& s) {
  const double k = sigma * s.dpsi, dk = sigma * s.ddpsi;
  const double phi = s.psi + sign * a;
  return scale(L * std::cos(a), sub(scale(1.0 - k, unit(phi)), scale(dk / s.dpsi, perp(unit(phi)))));
}

PressureHalfPlanes pressure_half_planes(double L, int sigma, double a, const FollowerState& s) {
  const double k = sigma * s.dpsi;
  return {unit(s.psi + a), unit(s.psi - a), (1.0 - k) * L * std::cos(a)};
}

}  // namespace synth::geometry
