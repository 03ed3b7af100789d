#include "geometry/curve_topology.h"

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Polygon_2.h>

namespace synth::geometry {

ClosedCurveTopology closed_curve_topology(const std::vector<Point2>& vertices) {
  using Kernel = CGAL::Exact_predicates_inexact_constructions_kernel;
  CGAL::Polygon_2<Kernel> poly;
  for (const Point2& v : vertices) poly.push_back(Kernel::Point_2(v.x, v.y));
  ClosedCurveTopology out;
  if (poly.size() < 3) return out;
  out.signed_area = CGAL::to_double(poly.area());
  out.simple = poly.is_simple();
  if (out.simple) {
    const CGAL::Orientation o = poly.orientation();
    out.orientation = o == CGAL::COUNTERCLOCKWISE ? 1 : (o == CGAL::CLOCKWISE ? -1 : 0);
  }
  return out;
}

}  // namespace synth::geometry
