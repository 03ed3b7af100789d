#pragma once
// Pedalling motion model (thesis §3.4.2): a five-bar linkage of static hip,
// thigh, calf, foot/pedal link and crank, the pedal kept horizontal. Given
// the crank angle, the geometry fixes every segment angle; the rates are
// either the thesis's simplified constants (calf 1.5, thigh 1 rad/s, no
// angular accelerations) or consistent ones, derived from the loop closure
// A(theta1) + l3 e(theta03) + l4 e(theta04) = H and its derivatives.
#include <string>

#include "geometry/limb_accel.h"

namespace synth::problems {

enum class MotionMode { kThesis, kConsistent };
// "thesis" | "consistent"; throws InputError naming `option` otherwise.
MotionMode motion_mode(const std::string& name, const std::string& option);

struct PedallingSetup {
  geometry::AccelParams params;          // lengths (m), accelerometer positions, g
  geometry::Vec2<double> hip{-0.15, 0.60};  // m, from the crank centre (x forward, y up)
  double crank_speed = 6.0;              // rad/s, constant
  double pedal_angle = 3.14159265358979323846;  // absolute pedal-link angle: the foot joint behind the spindle
  MotionMode mode = MotionMode::kThesis;
  double thesis_calf_rate = 1.5, thesis_thigh_rate = 1.0;  // rad/s (thesis mode)
};

// The thesis's demonstration: crank 0.175 m, foot joint 0.10 m behind the
// pedal spindle, calf and thigh 0.40 m, rc1 = (-0.10, -0.05) m and the
// second calf accelerometer `separation` further along the calf (r_c21 =
// (-separation, 0)), the same on the thigh, g = 9.81 m/s^2.
PedallingSetup thesis_setup(double separation, MotionMode mode);

// The state at crank angle theta1 (rad). Throws synth::InfeasibleError if
// the hip cannot reach the foot joint there.
geometry::LimbState<double> pedalling_state(const PedallingSetup& s, double theta1);

}  // namespace synth::problems
