#include "problems/cam/cam_on_circle.h"

#include <algorithm>
#include <cmath>

#include "common/units.h"

namespace synth::problems {

using geometry::Point2;

Point2 CircleArc::at(double angle) const { return {radius * std::cos(angle), radius * std::sin(angle)}; }

namespace {

// Inside the CCW convex polygon, its edges included to a relative tolerance.
bool inside(const std::vector<Point2>& poly, Point2 p, double scale) {
  for (size_t i = 0; i < poly.size(); ++i) {
    const Point2 a = poly[i], b = poly[(i + 1) % poly.size()];
    const double cross = (b.x - a.x) * (p.y - a.y) - (b.y - a.y) * (p.x - a.x);
    if (cross < -1e-12 * scale * std::hypot(b.x - a.x, b.y - a.y)) return false;
  }
  return true;
}

// Angles where the segment a-b crosses the circle of radius r.
void crossings(Point2 a, Point2 b, double r, std::vector<double>* out) {
  const double dx = b.x - a.x, dy = b.y - a.y;
  const double qa = dx * dx + dy * dy, qb = 2 * (a.x * dx + a.y * dy), qc = a.x * a.x + a.y * a.y - r * r;
  const double disc = qb * qb - 4 * qa * qc;
  if (!(qa > 0) || disc < 0) return;
  const double s = std::sqrt(disc);
  for (double t : {(-qb - s) / (2 * qa), (-qb + s) / (2 * qa)}) {
    if (t >= 0 && t <= 1) out->push_back(std::atan2(a.y + t * dy, a.x + t * dx));
  }
}

double wrapped(double angle) { return std::remainder(angle, kTwoPi); }

}  // namespace

std::vector<CircleArc> arcs_in_region(const geometry::PermissibleRegion& region, double r) {
  const std::vector<Point2>& poly = region.polygon;
  std::vector<CircleArc> arcs;
  if (!region.feasible || poly.size() < 3 || !(r > 0)) return arcs;
  std::vector<double> t;
  for (size_t i = 0; i < poly.size(); ++i) crossings(poly[i], poly[(i + 1) % poly.size()], r, &t);
  std::sort(t.begin(), t.end());
  if (t.empty()) {
    if (inside(poly, {r, 0}, r)) arcs.push_back({r, -kPi, kPi});
    return arcs;
  }
  for (size_t i = 0; i < t.size(); ++i) {
    const double from = t[i], to = i + 1 < t.size() ? t[i + 1] : t[0] + kTwoPi;
    if (!(to - from > 1e-15)) continue;
    const CircleArc arc{r, from, to};
    if (inside(poly, arc.at(0.5 * (from + to)), r)) arcs.push_back(arc);
  }
  return arcs;
}

std::optional<ArcPoint> nearest_on_arcs(const std::vector<CircleArc>& arcs, double angle) {
  std::optional<ArcPoint> best;
  double best_gap = 0;
  for (const CircleArc& a : arcs) {
    // The angle on the arc nearest `angle`: itself when the arc holds it, an end otherwise.
    const double rel = wrapped(angle - a.from);
    const double into = rel < 0 ? rel + kTwoPi : rel;
    double at = 0, gap = 0;
    if (into <= a.to - a.from) {
      at = a.from + into;
    } else {
      const double past_end = into - (a.to - a.from), before_start = kTwoPi - into;
      at = past_end < before_start ? a.to : a.from;
      gap = std::min(past_end, before_start);
    }
    if (!best || gap < best_gap) {
      best = ArcPoint{a, at};
      best_gap = gap;
    }
  }
  return best;
}

}  // namespace synth::problems
