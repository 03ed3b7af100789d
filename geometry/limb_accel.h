#pragma once
// Accelerometer kinematics of the lower limb on a cycle ergometer (thesis
// §3.3 and §4.4; TEST.M is the forward model, KINET.M the inverse). Planar:
// crank (length l1) at theta1 in the inertial frame, pedal/foot link (l2)
// at theta1 + theta2 to the foot joint; calf frame 3 at theta03 with the
// foot joint at r32 = (-l3, 0) from the knee; thigh frame 4 at theta04 with
// the knee at r43 = (-l4, 0) from the hip. Two 2-axis accelerometers per
// segment at rc1, rc2 (frame 3) and rt1, rt2 (frame 4). Readings include
// gravity as in Eq. 4.6 and Eq. 4.7: reading = true acceleration - (g sin t, g cos t)
// in the segment frame. Templated on the scalar so Ceres Jets give exact
// derivatives for the error analysis. Any consistent units (cm/s^2 with
// g = 980 as in the thesis's appendix, or SI).
#include <cmath>

namespace synth::geometry {

template <typename T>
struct Vec2 {
  T x, y;
};

struct AccelParams {
  double crank = 0.35, pedal = 0.15;  // l1, l2
  double calf = 0.40, thigh = 0.40;   // l3, l4
  Vec2<double> rc1{-0.10, -0.05}, rc2{-0.30, -0.05};  // frame 3
  Vec2<double> rt1{-0.10, -0.05}, rt2{-0.30, -0.05};  // frame 4
  double g = 9.81;
};

// SPEC.md's parameters that reproduce the thesis's Appendix A.2 (cm, s,
// g = 980; the listing's 15 and 10 for crank and pedal do not).
inline AccelParams appendix_accel_params() {
  AccelParams p;
  p.crank = 35;
  p.pedal = 15;
  p.calf = p.thigh = 40;
  p.rc1 = p.rt1 = {-10, -5};
  p.rc2 = p.rt2 = {-30, -5};
  p.g = 980;
  return p;
}

// Encoder-side state (crank and pedal) and the segment motion.
template <typename T>
struct LimbState {
  T theta1, omega1, alpha1;     // crank, inertial
  T theta2, omega2, alpha2;     // pedal relative to the crank
  T omega3, alpha3, theta03;    // calf
  T omega4, alpha4, theta04;    // thigh
};

template <typename T>
struct Readings {
  Vec2<T> c1, c2, t1, t2;
};

// arr(r) [alpha; omega^2] = alpha x r + omega x (omega x r) in the plane (Eq. 3.5).
template <typename T, typename R>
Vec2<T> arr(const Vec2<R>& r, const T& alpha, const T& omega2) {
  return {-r.y * alpha - r.x * omega2, r.x * alpha - r.y * omega2};
}

// Components in a frame rotated by t of an inertial vector v, and back.
template <typename T>
Vec2<T> to_frame(const T& t, const Vec2<T>& v) {
  using std::cos;
  using std::sin;
  return {cos(t) * v.x + sin(t) * v.y, -sin(t) * v.x + cos(t) * v.y};
}
template <typename T>
Vec2<T> from_frame(const T& t, const Vec2<T>& v) {
  using std::cos;
  using std::sin;
  return {cos(t) * v.x - sin(t) * v.y, sin(t) * v.x + cos(t) * v.y};
}

// Acceleration of the foot joint in the inertial frame from the encoders (Eq. 3.1).
template <typename T>
Vec2<T> foot_joint_acceleration(const AccelParams& p, const T& th1, const T& w1, const T& a1, const T& th2,
                                const T& w2, const T& a2) {
  using std::cos;
  using std::sin;
  const T s1 = sin(th1), c1 = cos(th1), s12 = sin(th1 + th2), c12 = cos(th1 + th2);
  const T w12 = w1 + w2, a12 = a1 + a2;
  return {-p.crank * s1 * a1 - p.pedal * s12 * a12 - p.crank * c1 * w1 * w1 - p.pedal * c12 * w12 * w12,
          p.crank * c1 * a1 + p.pedal * c12 * a12 - p.crank * s1 * w1 * w1 - p.pedal * s12 * w12 * w12};
}

// Forward model (TEST.M): the eight readings of a state.
template <typename T>
Readings<T> accelerometer_readings(const AccelParams& p, const LimbState<T>& s) {
  using std::cos;
  using std::sin;
  const Vec2<T> a02 = foot_joint_acceleration(p, s.theta1, s.omega1, s.alpha1, s.theta2, s.omega2, s.alpha2);
  const T w3 = s.omega3 * s.omega3, w4 = s.omega4 * s.omega4;
  // Calf: the foot joint in frame 3 (Eq. 4.1), the knee (Eq. 4.2 and
  // Eq. 4.3), each accelerometer (Eq. 4.4 and Eq. 4.5) less gravity
  // commm(g, theta03) (Eq. 4.6 and Eq. 4.7; Eq. 3.9, Eq. 3.10 and Eq. 3.11).
  const Vec2<T> a02_3 = to_frame(s.theta03, a02);
  const Vec2<double> r32{-p.calf, 0.0};
  const Vec2<T> k32 = arr(r32, s.alpha3, w3);
  const Vec2<T> a03_3{a02_3.x - k32.x, a02_3.y - k32.y};
  const Vec2<T> g3{p.g * sin(s.theta03), p.g * cos(s.theta03)};
  Readings<T> r;
  const Vec2<T> c1 = arr(p.rc1, s.alpha3, w3), c2 = arr(p.rc2, s.alpha3, w3);
  r.c1 = {a03_3.x + c1.x - g3.x, a03_3.y + c1.y - g3.y};
  r.c2 = {a03_3.x + c2.x - g3.x, a03_3.y + c2.y - g3.y};
  // Thigh, from the knee acceleration in the inertial frame (Eq. 4.8).
  const Vec2<T> a03 = from_frame(s.theta03, a03_3);
  const Vec2<T> a03_4 = to_frame(s.theta04, a03);
  const Vec2<double> r43{-p.thigh, 0.0};
  const Vec2<T> k43 = arr(r43, s.alpha4, w4);
  const Vec2<T> a04_4{a03_4.x - k43.x, a03_4.y - k43.y};
  const Vec2<T> g4{p.g * sin(s.theta04), p.g * cos(s.theta04)};
  const Vec2<T> t1 = arr(p.rt1, s.alpha4, w4), t2 = arr(p.rt2, s.alpha4, w4);
  r.t1 = {a04_4.x + t1.x - g4.x, a04_4.y + t1.y - g4.y};
  r.t2 = {a04_4.x + t2.x - g4.x, a04_4.y + t2.y - g4.y};
  return r;
}

// One segment of the inverse model (KINET.M): from the two readings of a
// segment and the inertial acceleration of its distal joint (a_dist, the
// foot joint for the calf, the knee for the thigh), its angular acceleration,
// omega^2, orientation and the inertial acceleration of its proximal joint.
template <typename T>
struct SegmentSolution {
  T alpha, omega2, theta;
  Vec2<T> proximal;     // inertial acceleration of the proximal joint (knee / hip)
  T sin_form, cos_form;  // the thesis's Eq. 3.73 and Eq. 3.35 (before any clamping)
  T magnitude_mismatch;  // |a_2g| - |a_dist - g|: zero for consistent readings
};

// Returns false if the accelerometers coincide (the 2x2 system of Eq. 3.19 is singular).
template <typename T>
bool solve_segment(const Vec2<double>& r1, const Vec2<double>& r2, double length, double g, const Vec2<T>& reading1,
                   const Vec2<T>& reading2, const Vec2<T>& a_dist, SegmentSolution<T>* out) {
  using std::atan2;
  using std::cos;
  using std::sin;
  using std::sqrt;
  const Vec2<double> d{r2.x - r1.x, r2.y - r1.y};
  const double det = d.x * d.x + d.y * d.y;
  if (!(det > 0.0)) return false;
  const Vec2<T> da{reading2.x - reading1.x, reading2.y - reading1.y};
  // The 2x2 system of Eq. 3.19 solved by arr(d)^-1 = [[-d_y, d_x],
  // [-d_x, -d_y]] / |d|^2 (Eq. 3.20).
  out->alpha = (-d.y * da.x + d.x * da.y) / det;
  out->omega2 = (-d.x * da.x - d.y * da.y) / det;
  // Proximal joint and distal joint with gravity (Eq. 3.21 to Eq. 3.28).
  const Vec2<T> k1 = arr(r1, out->alpha, out->omega2);
  const Vec2<T> prox_g{reading1.x - k1.x, reading1.y - k1.y};
  const Vec2<double> rd{-length, 0.0};
  const Vec2<T> kd = arr(rd, out->alpha, out->omega2);
  const Vec2<T> dist_g{prox_g.x + kd.x, prox_g.y + kd.y};
  // Rotation taking dist_g to (a_dist.x, a_dist.y - g) (Eq. 3.33 and Eq. 3.34):
  // cos and sin from the dot and cross products, the angle from both.
  const T wx = a_dist.x, wy = a_dist.y - g;
  const T n2 = dist_g.x * dist_g.x + dist_g.y * dist_g.y;
  const T c = dist_g.x * wx + dist_g.y * wy, s = dist_g.x * wy - dist_g.y * wx;
  out->cos_form = c / n2;  // Eq. 3.35
  out->sin_form = s / n2;  // Eq. 3.73
  out->theta = atan2(s, c);
  out->magnitude_mismatch = sqrt(n2) - sqrt(wx * wx + wy * wy);
  // True proximal acceleration: gravity added back (Eq. 3.36 and Eq. 3.37),
  // then to the inertial frame (Eq. 3.38).
  const Vec2<T> prox{prox_g.x + g * sin(out->theta), prox_g.y + g * cos(out->theta)};
  out->proximal = from_frame(out->theta, prox);
  return true;
}

// Inverse model (KINET.M) for a whole limb: calf from the foot joint's
// acceleration (encoders), thigh from the knee's. Angular velocities come
// back squared; their sign is not in the readings (see limb_inverse callers).
template <typename T>
struct LimbSolution {
  SegmentSolution<T> calf, thigh;  // calf.proximal is the knee, thigh.proximal the hip
};

template <typename T>
bool limb_inverse(const AccelParams& p, const T& th1, const T& w1, const T& a1, const T& th2, const T& w2, const T& a2,
                  const Readings<T>& r, LimbSolution<T>* out) {
  const Vec2<T> a02 = foot_joint_acceleration(p, th1, w1, a1, th2, w2, a2);
  if (!solve_segment(p.rc1, p.rc2, p.calf, p.g, r.c1, r.c2, a02, &out->calf)) return false;
  return solve_segment(p.rt1, p.rt2, p.thigh, p.g, r.t1, r.t2, out->calf.proximal, &out->thigh);
}

// omega from omega^2 along a time series sampled densely enough: the sign
// that continues the linear extrapolation of the previous two values, so
// omega passes through zero instead of bouncing off it. The first value is
// taken positive unless `first_sign` says otherwise.
class OmegaContinuity {
 public:
  explicit OmegaContinuity(int first_sign = 1) : first_sign_(first_sign >= 0 ? 1.0 : -1.0) {}
  double next(double omega2) {
    const double predicted = count_ >= 2 ? 2 * last_ - before_ : last_;
    return choose(omega2, predicted);
  }
  // With the measured angular acceleration and the time step, the
  // prediction integrates alpha (trapezoid) instead of extrapolating.
  double next(double omega2, double alpha, double dt) {
    const double predicted = last_ + 0.5 * (alpha + last_alpha_) * dt;
    last_alpha_ = alpha;
    return choose(omega2, predicted);
  }

 private:
  double choose(double omega2, double predicted) {
    const double mag = std::sqrt(omega2 > 0 ? omega2 : 0.0);
    double w = first_sign_ * mag;
    if (count_ >= 1) w = std::abs(mag - predicted) <= std::abs(-mag - predicted) ? mag : -mag;
    before_ = last_;
    last_ = w;
    ++count_;
    return w;
  }
  double first_sign_;
  double last_ = 0, before_ = 0, last_alpha_ = 0;
  int count_ = 0;
};

}  // namespace synth::geometry
