#include "problems/sensing/pedalling_motion.h"

#include <cmath>
#include <string>

#include "common/input_error.h"
#include "common/units.h"

namespace synth::problems {
namespace {

using geometry::Vec2;

Vec2<double> unit(double a) { return {std::cos(a), std::sin(a)}; }
Vec2<double> normal(double a) { return {-std::sin(a), std::cos(a)}; }

// Solves [u v] [x; y] = r.
bool solve2(Vec2<double> u, Vec2<double> v, Vec2<double> r, double* x, double* y) {
  const double det = u.x * v.y - u.y * v.x;
  if (std::abs(det) < 1e-12) return false;
  *x = (r.x * v.y - r.y * v.x) / det;
  *y = (u.x * r.y - u.y * r.x) / det;
  return true;
}

}  // namespace

MotionMode motion_mode(const std::string& name, const std::string& option) {
  if (name == "thesis") return MotionMode::kThesis;
  if (name == "consistent") return MotionMode::kConsistent;
  throw InputError(option, name, "must be thesis or consistent");
}

PedallingSetup thesis_setup(double separation, MotionMode mode) {
  PedallingSetup s;
  s.params.crank = 0.175;
  s.params.pedal = 0.10;
  s.params.calf = s.params.thigh = 0.40;
  s.params.rc1 = s.params.rt1 = {-0.10, -0.05};
  s.params.rc2 = s.params.rt2 = {-0.10 - separation, -0.05};
  s.params.g = 9.81;
  s.mode = mode;
  return s;
}

geometry::LimbState<double> pedalling_state(const PedallingSetup& s, double theta1) {
  const geometry::AccelParams& p = s.params;
  geometry::LimbState<double> st{};
  st.theta1 = theta1;
  st.omega1 = s.crank_speed;
  st.alpha1 = 0.0;
  st.theta2 = s.pedal_angle - theta1;  // the pedal link keeps its absolute angle
  st.omega2 = -s.crank_speed;
  st.alpha2 = 0.0;
  // Foot joint A, knee K on the forward branch, hip H.
  const Vec2<double> a{p.crank * std::cos(theta1) + p.pedal * std::cos(s.pedal_angle),
                       p.crank * std::sin(theta1) + p.pedal * std::sin(s.pedal_angle)};
  const Vec2<double> d{s.hip.x - a.x, s.hip.y - a.y};
  const double dist = std::hypot(d.x, d.y);
  if (dist > p.calf + p.thigh || dist < std::abs(p.calf - p.thigh) || dist == 0.0) {
    throw InfeasibleError("pedalling model: at crank angle " + std::to_string(rad_to_deg(theta1)) +
                          " deg the hip is " + std::to_string(dist) + " m from the foot joint, out of the leg's reach [" +
                          std::to_string(std::abs(p.calf - p.thigh)) + ", " + std::to_string(p.calf + p.thigh) + "] m");
  }
  const double along = (p.calf * p.calf - p.thigh * p.thigh + dist * dist) / (2 * dist);
  const double h = std::sqrt(std::max(0.0, p.calf * p.calf - along * along));
  const Vec2<double> ex{d.x / dist, d.y / dist};
  // Knee in front: to the right of the foot-to-hip direction when the hip is above.
  const Vec2<double> k{a.x + along * ex.x + h * ex.y, a.y + along * ex.y - h * ex.x};
  st.theta03 = std::atan2(k.y - a.y, k.x - a.x);
  st.theta04 = std::atan2(s.hip.y - k.y, s.hip.x - k.x);
  if (s.mode == MotionMode::kThesis) {
    st.omega3 = s.thesis_calf_rate;
    st.omega4 = s.thesis_thigh_rate;
    st.alpha3 = st.alpha4 = 0.0;
    return st;
  }
  // Velocity closure: l3 w3 n3 + l4 w4 n4 = -v_A, v_A = l1 w1 n(theta1) (the pedal link does not turn).
  const Vec2<double> n3 = normal(st.theta03), n4 = normal(st.theta04), e3 = unit(st.theta03), e4 = unit(st.theta04);
  const Vec2<double> c1 = normal(theta1);
  const Vec2<double> va{p.crank * st.omega1 * c1.x, p.crank * st.omega1 * c1.y};
  double w3 = 0, w4 = 0;
  if (!solve2({p.calf * n3.x, p.calf * n3.y}, {p.thigh * n4.x, p.thigh * n4.y}, {-va.x, -va.y}, &w3, &w4)) {
    throw InfeasibleError("pedalling model: the knee is straight at crank angle " + std::to_string(rad_to_deg(theta1)) +
                          " deg (singular five-bar)");
  }
  // Acceleration closure.
  const Vec2<double> aa = geometry::foot_joint_acceleration(p, st.theta1, st.omega1, st.alpha1, st.theta2, st.omega2, st.alpha2);
  const Vec2<double> rhs{-aa.x + p.calf * w3 * w3 * e3.x + p.thigh * w4 * w4 * e4.x,
                         -aa.y + p.calf * w3 * w3 * e3.y + p.thigh * w4 * w4 * e4.y};
  double a3 = 0, a4 = 0;
  solve2({p.calf * n3.x, p.calf * n3.y}, {p.thigh * n4.x, p.thigh * n4.y}, rhs, &a3, &a4);
  st.omega3 = w3;
  st.omega4 = w4;
  st.alpha3 = a3;
  st.alpha4 = a4;
  return st;
}

}  // namespace synth::problems
