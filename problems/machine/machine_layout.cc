#include "problems/machine/machine_layout.h"

#include <cmath>
#include <optional>
#include <vector>

#include "common/input_error.h"
#include "common/number_text.h"
#include "geometry/rotate.h"

namespace synth::problems {

using geometry::rotate;

GearOption cam_gear_option(const CamSpec& spec) {
  for (const GearOption& g : gear_options(spec.crank_direction)) {
    if (g.cam_relative == spec.cam_direction) return g;
  }
  throw InfeasibleError("machine: no gear train turns the cam in its direction");
}

CamDesign cam_on_gears(const CamSpec& spec, const CamDesign& free, double module, double max_pivot_distance,
                       CamSpec* geared) {
  *geared = spec;
  const double d = free.pivot_distance;
  if (train_pivot_distance(cam_gear_option(spec), d, module) == d) return free;
  const double below = module * std::floor(d / module), above = below + module;
  const bool below_first = d - below <= above - d;
  std::optional<CamDesign> nearer;  // the nearer distance's failure
  for (double at : below_first ? std::vector<double>{below, above} : std::vector<double>{above, below}) {
    if (at > max_pivot_distance || at < module * kMinGearTeeth) continue;
    CamSpec s = spec;
    s.pivot_distance = at;
    s.cross_check = false;  // Ipopt's free centre is not this problem's
    CamDesign out = design_cam(s);
    if (out.feasible()) {
      *geared = s;
      return out;
    }
    if (!nearer) nearer = std::move(out);
  }
  CamDesign none = free;
  none.outcome = Outcome::infeasible("no cam at a pivot distance of whole teeth (module " + number_text(1e3 * module) +
                                     " mm, sun and planet in direct mesh: " + number_text(below) + " or " +
                                     number_text(above) + " m, within the bound " + number_text(max_pivot_distance) +
                                     " m; the free cam's is " + number_text(d) + " m)" +
                                     (nearer ? ": " + nearer->outcome.reason : ""));
  return none;
}

MachineLayout machine_layout(const TimingDocument& timing, const CamSpec& spec, const CamDesign& design,
                             double shaft_radius, double module, const std::string& module_field) {
  MachineLayout m;
  m.linkage = timing.context.linkage;
  m.motion = carrier_motion(timing, spec);
  m.cam_centre = design.center;
  m.follower_length = spec.follower_length;
  m.roller_radius = design.roller_radius;
  m.shaft_radius = shaft_radius;
  m.cam_profile = design.profile;
  m.cam_max_radius = design.max_profile_radius;
  m.gears = gear_train(cam_gear_option(spec), design.pivot_distance, module, module_field);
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
  for (const TrainGear& g : m.gears.gears) {
    const geometry::Point2 q = rotate(p.carrier, gear_centre(g, m.cam_centre));
    p.gears.push_back({{p.pivot.x + q.x, p.pivot.y + q.y}, g.pitch_radius});
  }
  return p;
}

geometry::Point2 cam_point(const MachinePose& p, geometry::Point2 q) {
  const geometry::Point2 r = rotate(p.cam_angle, q);
  return {p.cam_centre.x + r.x, p.cam_centre.y + r.y};
}

}  // namespace synth::problems
