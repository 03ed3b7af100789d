#pragma once
// One leg's whole machine in the hip frame: the four-bar, the carrier that
// turns about the crank pivot (the input shaft's axis), the cam on the
// carrier, the follower arm on the crank with its roller, and the gear
// train's pitch circles. Everything is placed from the same frames as the
// simulation: a point of the carrier frame p is at A + Rot(carrier) p, a
// point of the cam body q (about its centre, at zero turn) is at
// A + Rot(carrier) (C + Rot(cam_turn) q). The roller is on the crank line,
// at the follower length from the crank pivot (crank = carrier + arm).
#include <string>
#include <vector>

#include "geometry/fourbar.h"
#include "problems/cam/cam_simulation.h"
#include "problems/timing/gear_train.h"

namespace synth::problems {

struct MachineLayout {
  geometry::FourBar linkage;  // hip frame
  CarrierMotion motion;
  geometry::Point2 cam_centre;  // carrier frame (physical)
  double follower_length = 0, roller_radius = 0, shaft_radius = 0;  // m
  std::vector<geometry::Point2> cam_profile;  // cam body about its centre, zero turn
  double cam_max_radius = 0;                  // m: the profile's largest radius, on the design's fine sampling
  GearTrain gears;  // sun at the crank pivot, planet at the cam centre
};

// The layout of a designed cam: the whole-tooth train (`module`, m; named
// by `module_field` when it is not ISO 54's) of the gear option of its
// direction relative to the carrier, at the cam's pivot distance.
MachineLayout machine_layout(const TimingDocument& timing, const CamSpec& spec, const CamDesign& design,
                             double shaft_radius, double module, const std::string& module_field);
// The gear option that turns the cam of `spec` in its direction.
GearOption cam_gear_option(const CamSpec& spec);

// The cam of `spec` at a pivot distance its gears (`module`, m) can have:
// `free` itself with an idler (which holds any distance); in direct mesh,
// designed again at the whole-tooth distances m z on either side of
// free's, the nearer first, those above `max_pivot_distance` skipped. The
// spec of the design returned goes to *geared. Infeasible, naming both
// distances, when neither has a cam.
CamDesign cam_on_gears(const CamSpec& spec, const CamDesign& free, double module, double max_pivot_distance,
                       CamSpec* geared);

struct Circle {
  geometry::Point2 centre;
  double radius = 0;
};

struct MachinePose {
  geometry::Point2 pivot;       // crank pivot A: the carrier's axis and the input shaft
  double carrier = 0;           // rad, hip frame
  geometry::Point2 cam_centre;  // hip frame
  double cam_angle = 0;         // rad: the cam body's turn in the hip frame (carrier + cam turn)
  geometry::Point2 roller;      // roller centre
  std::vector<Circle> gears;    // pitch circles, in the order of the layout's gears
};

// The machine at gait time x (deg) with the crank at `crank` (rad, absolute).
MachinePose machine_pose(const MachineLayout& m, double x_deg, double crank);
// A point of the cam body (about its centre, zero turn) in the hip frame.
geometry::Point2 cam_point(const MachinePose& p, geometry::Point2 q);

}  // namespace synth::problems
