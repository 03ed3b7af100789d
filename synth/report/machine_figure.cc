#include "synth/report/machine_figure.h"

#include <algorithm>
#include <cmath>

#include "common/units.h"

namespace synth {
namespace {

using geometry::Point2;
using nlohmann::json;

constexpr int kCirclePoints = 36;
constexpr double kOutlineTolerance = 1e-4;  // m: the drawn cam outline against the profile
constexpr double kViewMargin = 0.05;        // m

// 10 micrometres are far below what a page shows and keep the data small.
double rounded(double v) { return std::round(v * 1e5) / 1e5; }
json xy(Point2 p) { return {{"x", rounded(p.x)}, {"y", rounded(p.y)}}; }
json polyline(const std::vector<Point2>& pts) {
  json out = json::array();
  for (const Point2& p : pts) out.push_back(xy(p));
  return out;
}

}  // namespace

size_t animation_step(int frame, int side, size_t steps, int frames) {
  return (static_cast<size_t>(frame) * steps / static_cast<size_t>(frames) + (side ? steps / 2 : 0)) % steps;
}

std::vector<Point2> circle_points(const problems::Circle& c) {
  std::vector<Point2> out;
  for (int k = 0; k <= kCirclePoints; ++k) {
    const double a = kTwoPi * k / kCirclePoints;
    out.push_back({c.centre.x + c.radius * std::cos(a), c.centre.y + c.radius * std::sin(a)});
  }
  return out;
}

std::vector<Point2> cam_outline(const std::vector<Point2>& profile) {
  // Greedy: each chord as long as the profile points it skips stay within the tolerance of it.
  const size_t n = profile.size();
  auto off_chord = [&](size_t i, size_t j) {
    const Point2 a = profile[i % n], b = profile[j % n];
    const double dx = b.x - a.x, dy = b.y - a.y, len = std::hypot(dx, dy);
    for (size_t k = i + 1; k < j; ++k) {
      const Point2 q = profile[k % n];
      const double t = len > 0 ? ((q.x - a.x) * dx + (q.y - a.y) * dy) / (len * len) : 0.0;
      const double d = (t <= 0 || t >= 1 || !(len > 0)) ? std::min(std::hypot(q.x - a.x, q.y - a.y), std::hypot(q.x - b.x, q.y - b.y))
                                                        : std::abs((q.x - a.x) * dy - (q.y - a.y) * dx) / len;
      if (d > kOutlineTolerance) return true;
    }
    return false;
  };
  std::vector<Point2> out;
  if (n == 0) return out;
  for (size_t i = 0; i < n;) {
    out.push_back(profile[i]);
    size_t j = i + 1;
    while (j + 1 <= n && !off_chord(i, j + 1)) ++j;
    i = j;
  }
  out.push_back(profile[0]);
  return out;
}

json machine_figure(const problems::MachineLayout& m, const problems::CamSimulation& sim,
                    const problems::MachineExtent& e, const std::vector<Point2>& also_shown, int count) {
  const size_t steps = sim.crank_deg.size() - 1;
  const std::vector<Point2> outline = cam_outline(m.cam_profile);
  json frames = json::array();
  for (int fr = 0; fr < count; ++fr) {
    json frame;
    for (int side = 0; side < 2; ++side) {
      // The left mechanism at the right's time x is the right one at x + 180 deg.
      const size_t k = animation_step(fr, side, steps, count);
      const problems::MachinePose p = problems::machine_pose(m, sim.x_deg[k], deg_to_rad(sim.crank_deg[k]));
      json gears = json::array();
      for (const problems::Circle& g : p.gears) {
        for (const Point2& q : circle_points(g)) gears.push_back(xy(q));
        gears.push_back({{"x", nullptr}, {"y", nullptr}});  // a gap between circles
      }
      std::vector<Point2> cam;
      for (const Point2& q : outline) cam.push_back(problems::cam_point(p, q));
      frame[side ? "left" : "right"] = {{"cam", polyline(cam)},
                                        {"cam_centre", xy(p.cam_centre)},
                                        {"cam_mark", polyline({p.cam_centre, cam[0]})},
                                        {"carrier", polyline({p.pivot, p.cam_centre})},
                                        {"arm", polyline({p.pivot, p.roller})},
                                        {"roller_centre", xy(p.roller)},
                                        {"roller", polyline(circle_points({p.roller, m.roller_radius}))},
                                        {"gears", gears}};
    }
    frames.push_back(frame);
  }
  const Point2 pivot{m.linkage.pivot_x(), m.linkage.pivot_y()};
  double x0 = e.x_min, x1 = e.x_max, y0 = e.y_min, y1 = e.y_max;
  for (const Point2& p : also_shown) {
    x0 = std::min(x0, p.x);
    x1 = std::max(x1, p.x);
    y0 = std::min(y0, p.y);
    y1 = std::max(y1, p.y);
  }
  return {{"frames", frames},
          {"shaft", polyline(circle_points({pivot, m.shaft_radius}))},
          {"footprint", polyline({{e.x_min, e.y_min}, {e.x_max, e.y_min}, {e.x_max, e.y_max}, {e.x_min, e.y_max}, {e.x_min, e.y_min}})},
          {"view", {{"x_min", x0 - kViewMargin}, {"x_max", x1 + kViewMargin}, {"y_min", y0 - kViewMargin}, {"y_max", y1 + kViewMargin}}}};
}

}  // namespace synth
