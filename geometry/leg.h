#pragma once
// Two-link sagittal leg (dissertation §2.4-2.6): thigh L1 from the hip to
// the knee, shank L2 from the knee to the ankle. Hip flexion h and knee
// flexion k in radians, flexion positive; the hip is the origin, x forward,
// y up. Ankle: x = L1 sin h + L2 sin(h - k), y = -L1 cos h - L2 cos(h - k).
#include <cmath>

namespace synth::geometry {

struct LegLengths {
  double thigh = 0.0;
  double shank = 0.0;
};

// The ankle of hip and knee flexion, Eq. 2.5.
template <typename T>
void leg_forward(const LegLengths& leg, const T& hip, const T& knee, T* x, T* y) {
  using std::cos;
  using std::sin;
  *x = leg.thigh * sin(hip) + leg.shank * sin(hip - knee);
  *y = -leg.thigh * cos(hip) - leg.shank * cos(hip - knee);
}

// Cosine of the knee flexion for the ankle at (x, y), Eq. 2.7 (the law of
// cosines on the hip-ankle distance); outside [-1, 1] the point is out of
// reach. acos of it is Eq. 2.8 and Eq. 2.9 with sin k >= 0.
template <typename T>
T knee_cosine(const LegLengths& leg, const T& x, const T& y) {
  const double l1 = leg.thigh, l2 = leg.shank;
  return (x * x + y * y - l1 * l1 - l2 * l2) / (2.0 * l1 * l2);
}

// Hip flexion for the ankle at (x, y) with the knee flexed by `knee`,
// Eq. 2.13 (Eq. 2.10, Eq. 2.11 and Eq. 2.12 solved by atan2):
// x = R sin(h - beta), -y = R cos(h - beta), beta = atan2(L2 sin k, L1 + L2 cos k).
template <typename T>
T hip_flexion(const LegLengths& leg, const T& x, const T& y, const T& knee) {
  using std::atan2;
  using std::cos;
  using std::sin;
  return atan2(x, -y) + atan2(leg.shank * sin(knee), leg.thigh + leg.shank * cos(knee));
}

// Inverse kinematics (Eq. 2.7 to Eq. 2.13), knee flexion taken in [0, pi).
// Returns false for an unreachable point (|cos k| > 1: never clamped); hip
// and knee are then untouched.
template <typename T>
bool leg_inverse(const LegLengths& leg, const T& x, const T& y, T* hip, T* knee) {
  using std::acos;
  const T ck = knee_cosine(leg, x, y);
  if (ck > T(1.0) || ck < T(-1.0)) return false;
  const T k = acos(ck);
  *hip = hip_flexion(leg, x, y, k);
  *knee = k;
  return true;
}

// The same with cos k clamped to [-cos_knee_floor, cos_knee_floor] where
// the point is out of reach: smooth inside the reachable band, bounded
// outside it (for an optimizer whose reach constraint handles that side).
template <typename T>
void leg_inverse_clamped(const LegLengths& leg, double cos_knee_floor, const T& x, const T& y, T* hip, T* knee) {
  using std::acos;
  T ck = knee_cosine(leg, x, y);
  if (ck > T(cos_knee_floor)) ck = T(cos_knee_floor);
  if (ck < T(-cos_knee_floor)) ck = T(-cos_knee_floor);
  *knee = acos(ck);
  *hip = hip_flexion(leg, x, y, *knee);
}

// Squared hip-ankle distance at which the knee is flexed by k.
inline double reach2_at_knee(const LegLengths& leg, double knee) {
  return leg.thigh * leg.thigh + leg.shank * leg.shank + 2.0 * leg.thigh * leg.shank * std::cos(knee);
}

}  // namespace synth::geometry
