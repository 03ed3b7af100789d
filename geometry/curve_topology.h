#pragma once
// Exact topological facts about a closed polyline (a sampled coupler curve or
// a target path), decided with CGAL's exact predicates.
#include <vector>

#include "geometry/ordered_match.h"

namespace synth::geometry {

struct ClosedCurveTopology {
  bool simple = false;     // no two non-adjacent edges meet
  int orientation = 0;     // +1 counter-clockwise, -1 clockwise, 0 degenerate/not simple
  double signed_area = 0;  // shoelace area, positive for counter-clockwise
};

ClosedCurveTopology closed_curve_topology(const std::vector<Point2>& vertices);

}  // namespace synth::geometry
