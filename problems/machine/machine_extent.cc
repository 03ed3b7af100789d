#include "problems/machine/machine_extent.h"

#include <algorithm>
#include <cmath>

#include "common/units.h"

namespace synth::problems {

bool machine_extent(const MachineLayout& m, int samples, MachineExtent* out) {
  const geometry::FourBar& fb = m.linkage;
  MachineExtent e;
  e.x_min = e.x_max = fb.pivot_x();
  e.y_min = e.y_max = fb.pivot_y();
  auto include = [&](double x, double y, double r = 0) {
    e.x_min = std::min(e.x_min, x - r);
    e.x_max = std::max(e.x_max, x + r);
    e.y_min = std::min(e.y_min, y - r);
    e.y_max = std::max(e.y_max, y + r);
  };
  include(fb.rocker_pivot_x(), fb.rocker_pivot_y());
  include(fb.pivot_x(), fb.pivot_y(), m.shaft_radius);
  for (int k = 0; k < samples; ++k) {
    const double theta = kTwoPi * k / samples;
    geometry::FourBarPose<double> p;
    if (!geometry::fourbar_pose(fb.p.data(), fb.branch, theta, &p)) return false;
    include(p.bx, p.by);
    include(p.cx, p.cy);
    include(p.px, p.py);
    const MachinePose pose = machine_pose(m, 360.0 * k / samples, theta);
    include(pose.roller.x, pose.roller.y, m.roller_radius);
    for (const geometry::Point2& q : m.cam_profile) {
      const geometry::Point2 c = cam_point(pose, q);
      include(c.x, c.y);
    }
  }
  // The carrier turns once a cycle: each gear sweeps a ring about the crank pivot.
  for (const TrainGear& g : m.gears.gears) {
    const geometry::Point2 c = gear_centre(g, m.cam_centre);
    include(fb.pivot_x(), fb.pivot_y(), std::hypot(c.x, c.y) + g.pitch_radius);
  }
  e.cam_max_radius = m.cam_max_radius;
  for (const geometry::Point2& q : m.cam_profile) e.cam_max_radius = std::max(e.cam_max_radius, std::hypot(q.x, q.y));
  e.cam_swept_radius = std::hypot(m.cam_centre.x, m.cam_centre.y) + e.cam_max_radius;
  *out = e;
  return true;
}

}  // namespace synth::problems
