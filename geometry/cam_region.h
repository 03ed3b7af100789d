#pragma once
// Permissible region of cam centres (Ji & Manna 2008): the intersection,
// over the sampled cam angles, of the half-planes where the pressure angle
// stays within alpha_max (see cam.h), computed with CGAL's exact
// constructions (every vertex is the exact intersection of two sampled
// lines), clipped to a square box. The region is convex; the closest point
// of it to a given point is unique.
#include <vector>

#include "geometry/cam.h"

namespace synth::geometry {

struct RegionLine {
  int sample = -1;  // -1: a side of the clip box
  int side = 0;     // +1: the u_upper line (binds when k > 0), -1: u_lower
};

struct ClosestPoint {
  Point2 point;
  double distance = 0.0;
  std::vector<RegionLine> active;  // the region lines through the point (1: on an edge, 2: a vertex)
};

struct PermissibleRegion {
  bool feasible = false;
  std::vector<Point2> polygon;     // CCW vertices; edge i runs from polygon[i] to polygon[i+1]
  std::vector<RegionLine> edges;   // the line of each edge
  bool touches_box = false;        // some edge is a side of the clip box
  double box_half_width = 0.0;
  ClosestPoint closest;            // to the target point (exact predicates and constructions)
};

// `samples` at equally spaced cam angles over one turn. The box is centred
// on the follower pivot. `target`: the point whose nearest region point is
// wanted (B0 for the smallest prime circle, O for the shortest pivot distance).
PermissibleRegion permissible_region(double follower_length, int sigma, double alpha_max,
                                     const std::vector<FollowerState>& samples, double box_half_width, Point2 target);

}  // namespace synth::geometry
