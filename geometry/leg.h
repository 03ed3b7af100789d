#pragma once
// Two-link sagittal leg (dissertation Eq. 2.5-2.13): thigh L1 from the hip to
// the knee, shank L2 from the knee to the ankle. Hip flexion h and knee
// flexion k in radians, flexion positive; the hip is the origin, x forward,
// y up. Ankle: x = L1 sin h + L2 sin(h - k), y = -L1 cos h - L2 cos(h - k).
#include <cmath>

namespace synth::geometry {

struct LegLengths {
  double thigh = 0.0;
  double shank = 0.0;
};

template <typename T>
void leg_forward(const LegLengths& leg, const T& hip, const T& knee, T* x, T* y) {
  using std::cos;
  using std::sin;
  *x = leg.thigh * sin(hip) + leg.shank * sin(hip - knee);
  *y = -leg.thigh * cos(hip) - leg.shank * cos(hip - knee);
}

// Knee flexion from the hip-ankle distance squared (Eq. 2.7), k in [0, pi].
// Returns false if the point is out of reach (|cos k| > 1): never clamped.
template <typename T>
bool knee_from_reach2(const LegLengths& leg, const T& r2, T* knee) {
  using std::acos;
  const double l1 = leg.thigh, l2 = leg.shank;
  const T ck = (r2 - l1 * l1 - l2 * l2) / (2.0 * l1 * l2);
  if (ck > T(1.0) || ck < T(-1.0)) return false;
  *knee = acos(ck);
  return true;
}

// Inverse kinematics (Eq. 2.7-2.13), knee flexion taken in [0, pi).
// Returns false for an unreachable point; hip and knee are then untouched.
template <typename T>
bool leg_inverse(const LegLengths& leg, const T& x, const T& y, T* hip, T* knee) {
  using std::atan2;
  using std::cos;
  using std::sin;
  T k;
  if (!knee_from_reach2(leg, x * x + y * y, &k)) return false;
  // x = R sin(h - beta), -y = R cos(h - beta), beta = atan2(L2 sin k, L1 + L2 cos k).
  const T beta = atan2(leg.shank * sin(k), leg.thigh + leg.shank * cos(k));
  *hip = atan2(x, -y) + beta;
  *knee = k;
  return true;
}

// Squared hip-ankle distance at which the knee is flexed by k.
inline double reach2_at_knee(const LegLengths& leg, double knee) {
  return leg.thigh * leg.thigh + leg.shank * leg.shank + 2.0 * leg.thigh * leg.shank * std::cos(knee);
}

}  // namespace synth::geometry
