#pragma once
// Closing the loop (dissertation §3.5.5): the assembled timing mechanism
// driven at constant carrier speed. The cam turns relative to the carrier
// through the gear train; the roller centre is found where the arm's circle
// meets the cam's pitch curve (a dense polyline of the cam as designed,
// turned to its current angle), nearest the previous contact; the crank
// angle gives the ankle on the coupler curve and hip and knee by IK. The
// left mechanism is the same, assembled half a cycle on (left foot at gait
// point 26 when the right is at point 1).
#include <vector>

#include "problems/cam/cam_design.h"
#include "problems/timing/timing_json.h"

namespace synth::problems {

// How a leg's carrier and cam turn with gait time x (deg): the carrier about
// the crank pivot, at theta_ref + d (x + shift) in the hip frame; the cam
// about its centre on the carrier, by cam_direction (x - rotation) relative
// to it (one turn per cycle, starting on the base circle at x = rotation).
struct CarrierMotion {
  int direction = 1;      // d, the crank's direction
  int cam_direction = -1;  // relative to the carrier, physical
  double theta_ref = 0;   // rad
  double shift_deg = 0, rotation_deg = 0;
  double carrier(double x_deg) const;   // rad, hip frame
  double cam_turn(double x_deg) const;  // rad, relative to the carrier
};
CarrierMotion carrier_motion(const TimingDocument& timing, const CamSpec& spec);

struct LegTrace {
  std::vector<double> hip_deg, knee_deg;  // at each gait sample time (NaN where IK fails)
  std::vector<geometry::Point2> ankle;
  int outside_band = 0;                   // samples with hip or knee outside mean +- 1 SD (IK failures included)
  int ik_failures = 0;
  double max_ankle_error_m = 0;           // ankle vs the gait target of the sample the leg is at
  int max_ankle_error_sample = 0;         // 0-based gait sample
};

struct CamSimulation {
  int steps = 0;
  double max_crank_error_deg = 0;   // against the cam's design function (the follower fit)
  double max_timing_error_deg = 0;  // against the timing function y(x)
  std::vector<double> x_deg, crank_deg;  // right crank (absolute) at each step
  std::vector<double> sample_x_deg;      // the gait sample times (right leg at sample j at time j)
  LegTrace right, left;                  // left at time x_j is at gait sample j + N/2
  int linkage_outside_band = 0;     // the linkage itself, crank at the timing map's angles
  double phase_shift_percent = 0;   // left behind right, from when each ankle passes gait point 1
  double shaft_clearance_m = 0;     // |C| - largest cam radius - shaft radius (< 0: the cam sweeps the shaft)
};

CamSimulation simulate_cam(const TimingDocument& timing, const CamSpec& spec, const CamDesign& design,
                           double shaft_radius, int steps = 3600);

}  // namespace synth::problems
