#include "problems/machine/machine_layout.h"

#include <cmath>

#include "common/input_error.h"
#include "geometry/rotate.h"

namespace synth::problems {

using geometry::rotate;

MachineLayout machine_layout(const TimingDocument& timing, const CamSpec& spec, const CamDesign& design,
                             double shaft_radius) {
  MachineLayout m;
  m.linkage = timing.context.linkage;
  m.motion = carrier_motion(timing, spec);
  m.cam_centre = design.center;
  m.follower_length = spec.follower_length;
  m.roller_radius = design.roller_radius;
  m.shaft_radius = shaft_radius;
  m.cam_profile = design.profile;
  m.cam_max_radius = design.max_profile_radius;
  for (const GearOption& g : gear_options(spec.crank_direction)) {
    if (g.cam_relative == spec.cam_direction) m.gears = gear_layout(g, design.pivot_distance);
  }
  if (m.gears.empty()) throw InfeasibleError("machine: no gear train turns the cam in its direction");
  return m;
}

MachinePose machine_pose(const MachineLayout& m, double x_deg, double crank) {
  MachinePose p;
  p.pivot = {m.linkage.pivot_x(), m.linkage.pivot_y()};
  p.carrier = m.motion.carrier(x_deg);
  const geometry::Point2 c = rotate(p.carrier, m.cam_centre);
  p.cam_centre = {p.pivot.x + c.x, p.pivot.y + c.y};
  p.cam_angle = p.carrier + m.motion.cam_turn(x_deg);
  p.roller = {p.pivot.x + m.follower_length * std::cos(crank), p.pivot.y + m.follower_length * std::sin(crank)};
  const double d = std::hypot(m.cam_centre.x, m.cam_centre.y);
  for (const GearPitch& g : m.gears) {
    const double t = d > 0 ? g.from_pivot / d : 0.0;
    p.gears.push_back({{p.pivot.x + t * c.x, p.pivot.y + t * c.y}, g.pitch_radius});
  }
  return p;
}

geometry::Point2 cam_point(const MachinePose& p, geometry::Point2 q) {
  const geometry::Point2 r = rotate(p.cam_angle, q);
  return {p.cam_centre.x + r.x, p.cam_centre.y + r.y};
}

}  // namespace synth::problems
