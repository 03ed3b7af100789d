#include "geometry/cognates.h"

#include <complex>

#include "common/units.h"

namespace synth::geometry {
namespace {

using C = std::complex<double>;

struct Joints {
  C a, b, c, d, p;
};

bool joints_at(const FourBar& fb, double theta, Joints* j) {
  FourBarPose<double> pose;
  if (!fourbar_pose(fb.p.data(), fb.branch, theta, &pose)) return false;
  j->a = {fb.pivot_x(), fb.pivot_y()};
  j->d = {fb.rocker_pivot_x(), fb.rocker_pivot_y()};
  j->b = {pose.bx, pose.by};
  j->c = {pose.cx, pose.cy};
  j->p = {pose.px, pose.py};
  return true;
}

// A four-bar from pivot `in`, input joint `bj`, output joint `cj`, output
// pivot `out` and coupler point `pj`, all at one configuration; its branch
// is the one that reproduces that configuration.
FourBar from_configuration(C in, C bj, C cj, C out, C pj) {
  FourBar fb;
  fb.p[kPivotX] = in.real();
  fb.p[kPivotY] = in.imag();
  fb.p[kCrank] = std::abs(bj - in);
  fb.p[kCoupler] = std::abs(cj - bj);
  fb.p[kRocker] = std::abs(cj - out);
  fb.p[kFrame] = std::abs(out - in);
  fb.p[kFrameAngle] = std::arg(out - in);
  fb.p[kPointDistance] = std::abs(pj - bj);
  fb.p[kPointAngle] = std::arg((pj - bj) / (cj - bj));
  // C left of B->D (cross product > 0) is branch +1 in fourbar_pose.
  const C bd = out - bj, bc = cj - bj;
  fb.branch = (bd.real() * bc.imag() - bd.imag() * bc.real()) >= 0.0 ? 1 : -1;
  return fb;
}

double wrap(double a) { return std::remainder(a, kTwoPi); }

}  // namespace

CognatePair roberts_cognates(const FourBar& fb, double theta_ref) {
  Joints j;
  CognatePair out;
  if (!joints_at(fb, theta_ref, &j)) return out;
  const C z = (j.p - j.b) / (j.c - j.b);
  const C o = j.a + z * (j.d - j.a);
  // Crank cognate: F = D + (P - C) (parallelogram DCPF), H = F + (1 - z)(C - D);
  // OH = (1 - z)(B - A) turns with the crank.
  const C f = j.d + (j.p - j.c);
  const C h = f + (1.0 - z) * (j.c - j.d);
  out.crank_cognate.linkage = from_configuration(o, h, f, j.d, j.p);
  out.crank_cognate.follows_crank = true;
  out.crank_cognate.phase = wrap(std::arg(h - o) - std::arg(j.b - j.a));
  // Coupler cognate: E = A + (P - B) (parallelogram ABPE), G = E + z (B - A);
  // AE turns with the coupler, OG = z (C - D) with the rocker.
  const C e = j.a + (j.p - j.b);
  const C g = e + z * (j.b - j.a);
  out.coupler_cognate.linkage = from_configuration(j.a, e, g, o, j.p);
  out.coupler_cognate.follows_crank = false;
  out.coupler_cognate.phase = wrap(std::arg(e - j.a) - std::arg(j.c - j.b));
  return out;
}

bool cognate_input_angle(const FourBar& original, const Cognate& cognate, double theta,
                         double* input) {
  if (cognate.follows_crank) {
    *input = theta + cognate.phase;
    return true;
  }
  Joints j;
  if (!joints_at(original, theta, &j)) return false;
  *input = std::arg(j.c - j.b) + cognate.phase;
  return true;
}

}  // namespace synth::geometry
