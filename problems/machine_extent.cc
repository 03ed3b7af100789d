#include "problems/machine_extent.h"

#include <algorithm>
#include <cmath>

#include "common/units.h"

namespace synth::problems {

bool machine_extent(const geometry::FourBar& fb, double cam_pivot_distance, double cam_max_radius, int samples,
                    MachineExtent* out) {
  MachineExtent e;
  e.x_min = e.x_max = fb.pivot_x();
  e.y_min = e.y_max = fb.pivot_y();
  auto include = [&](double x, double y) {
    e.x_min = std::min(e.x_min, x);
    e.x_max = std::max(e.x_max, x);
    e.y_min = std::min(e.y_min, y);
    e.y_max = std::max(e.y_max, y);
  };
  include(fb.rocker_pivot_x(), fb.rocker_pivot_y());
  for (int k = 0; k < samples; ++k) {
    geometry::FourBarPose<double> p;
    if (!geometry::fourbar_pose(fb.p.data(), fb.branch, kTwoPi * k / samples, &p)) return false;
    include(p.bx, p.by);
    include(p.cx, p.cy);
    include(p.px, p.py);
  }
  e.cam_max_radius = cam_max_radius;
  e.cam_swept_radius = cam_pivot_distance + cam_max_radius;
  include(fb.pivot_x() - e.cam_swept_radius, fb.pivot_y() - e.cam_swept_radius);
  include(fb.pivot_x() + e.cam_swept_radius, fb.pivot_y() + e.cam_swept_radius);
  *out = e;
  return true;
}

}  // namespace synth::problems
