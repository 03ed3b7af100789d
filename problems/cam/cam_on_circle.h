#pragma once
// A cam centre at a given pivot distance (the gears' centre distance): the
// arcs of the circle |C| = r that lie in the convex permissible region, and
// the point of them nearest a direction. Design frame, L = 1.
#include <optional>
#include <vector>

#include "geometry/cam_region.h"

namespace synth::problems {

// An arc of the circle of radius r about the follower pivot, from angle
// `from` to angle `to` (rad, CCW, to > from, to - from <= 2 pi).
struct CircleArc {
  double radius = 0, from = 0, to = 0;
  geometry::Point2 at(double angle) const;
};

// The arcs of the circle inside the region (the whole circle as one arc
// from -pi to pi when no edge crosses it and it is inside), in CCW order.
std::vector<CircleArc> arcs_in_region(const geometry::PermissibleRegion& region, double radius);

// The angle of `arcs` nearest `angle` (rad) and the arc it is on; nullopt
// when there is no arc.
struct ArcPoint {
  CircleArc arc;
  double angle = 0;
};
std::optional<ArcPoint> nearest_on_arcs(const std::vector<CircleArc>& arcs, double angle);

}  // namespace synth::problems
