#include "geometry/cam_region.h"

#include <CGAL/Exact_predicates_exact_constructions_kernel.h>

#include <algorithm>
#include <cmath>
#include <deque>
#include <stdexcept>

namespace synth::geometry {
namespace {

using Kernel = CGAL::Exact_predicates_exact_constructions_kernel;
using Line = Kernel::Line_2;
using Point = Kernel::Point_2;
using FT = Kernel::FT;

struct Edge {
  Line line;  // feasible side: positive (left of the line's direction)
  RegionLine tag;
};

// Half-plane u.C <= r as a line with its feasible side on the left: -u.C + r >= 0.
Line upper_line(Point2 u, double r) { return Line(-u.x, -u.y, r); }
// u.C >= r: u.C - r >= 0.
Line lower_line(Point2 u, double r) { return Line(u.x, u.y, -r); }

std::vector<Edge> region_lines(double L, int sigma, double a, const std::vector<FollowerState>& samples) {
  std::vector<Edge> out;
  out.reserve(2 * samples.size());
  for (size_t i = 0; i < samples.size(); ++i) {
    const PressureHalfPlanes h = pressure_half_planes(L, sigma, a, samples[i]);
    out.push_back({upper_line(h.u_upper, h.r), {static_cast<int>(i), 1}});
    out.push_back({lower_line(h.u_lower, h.r), {static_cast<int>(i), -1}});
  }
  return out;
}

Point vertex(const Line& a, const Line& b) {
  const auto x = CGAL::intersection(a, b);
  if (const Point* p = boost::get<Point>(&*x)) return *p;
  throw std::logic_error("permissible region: consecutive edges are parallel");
}

// Intersection of half-planes by the sorted-angle deque method (exact
// predicates on exact vertices): O(n log n). Returns the edges of the convex
// polygon in CCW order, or nothing if the intersection is empty (or has no
// interior). The input must contain a bounding box.
std::vector<Edge> intersect_half_planes(std::vector<Edge> lines) {
  std::stable_sort(lines.begin(), lines.end(), [](const Edge& a, const Edge& b) {
    return a.line.direction() < b.line.direction();
  });
  // Of lines with the same direction keep the most restrictive one.
  std::vector<Edge> unique;
  for (const Edge& e : lines) {
    if (!unique.empty() && unique.back().line.direction() == e.line.direction()) {
      if (unique.back().line.oriented_side(e.line.point()) == CGAL::ON_POSITIVE_SIDE) unique.back() = e;
      continue;
    }
    unique.push_back(e);
  }
  auto outside = [](const Edge& h, const Edge& a, const Edge& b) {
    // Vertex of a and b strictly outside h; parallel a, b never meet here.
    const auto x = CGAL::intersection(a.line, b.line);
    const Point* p = x ? boost::get<Point>(&*x) : nullptr;
    return p == nullptr || h.line.oriented_side(*p) == CGAL::ON_NEGATIVE_SIDE;
  };
  std::deque<Edge> dq;
  for (const Edge& e : unique) {
    while (dq.size() >= 2 && outside(e, dq[dq.size() - 2], dq.back())) dq.pop_back();
    while (dq.size() >= 2 && outside(e, dq[0], dq[1])) dq.pop_front();
    dq.push_back(e);
  }
  while (dq.size() >= 3 && outside(dq.front(), dq[dq.size() - 2], dq.back())) dq.pop_back();
  while (dq.size() >= 3 && outside(dq.back(), dq[0], dq[1])) dq.pop_front();
  std::vector<Edge> out(dq.begin(), dq.end());
  const size_t m = out.size();
  if (m < 3) return {};
  // Consistency: every edge must run forward along its own direction from
  // its start vertex to its end vertex, else the intersection is empty.
  for (size_t i = 0; i < m; ++i) {
    const Edge& prev = out[(i + m - 1) % m];
    const Edge& next = out[(i + 1) % m];
    const auto s = CGAL::intersection(prev.line, out[i].line);
    const auto t = CGAL::intersection(out[i].line, next.line);
    const Point* ps = s ? boost::get<Point>(&*s) : nullptr;
    const Point* pt = t ? boost::get<Point>(&*t) : nullptr;
    if (!ps || !pt) return {};
    if (!(CGAL::sign((*pt - *ps) * out[i].line.to_vector()) == CGAL::POSITIVE)) return {};
  }
  return out;
}

// Convex polygon as a cyclic list of edges; vertex i = edge i meets edge i+1.
class ConvexPolygon {
 public:
  explicit ConvexPolygon(std::vector<Edge> edges) : edges_(std::move(edges)) {
    for (size_t i = 0; i < edges_.size(); ++i) vertices_.push_back(vertex(edges_[i].line, edges_[(i + 1) % edges_.size()].line));
  }
  bool empty() const { return edges_.empty(); }
  const std::vector<Edge>& edges() const { return edges_; }
  const std::vector<Point>& vertices() const { return vertices_; }

 private:
  std::vector<Edge> edges_;
  std::vector<Point> vertices_;
};

std::vector<Edge> box(double h) {
  // CCW square: bottom, right, top, left; feasible side inside.
  return {{Line(0, 1, h), {-1, 0}}, {Line(-1, 0, h), {-1, 0}}, {Line(0, -1, h), {-1, 0}}, {Line(1, 0, h), {-1, 0}}};
}

Point2 to_point2(const Point& p) { return {CGAL::to_double(p.x()), CGAL::to_double(p.y())}; }

}  // namespace

namespace {

ClosestPoint closest(const ConvexPolygon& poly, Point2 p2) {
  const std::vector<Edge>& edges = poly.edges();
  const std::vector<Point>& v = poly.vertices();
  const size_t m = edges.size();
  const Point p(p2.x, p2.y);
  ClosestPoint out;
  bool inside = true;
  for (const Edge& e : edges) inside &= e.line.oriented_side(p) != CGAL::ON_NEGATIVE_SIDE;
  if (inside) {
    out.point = p2;
    return out;
  }
  // Edge i is the segment v[i-1] -> v[i].
  FT best_d2 = -1;
  Point best;
  size_t best_edge = 0;
  int at_vertex = 0;  // 0 inside the edge, -1 its start, +1 its end
  for (size_t i = 0; i < m; ++i) {
    const Point& s = v[(i + m - 1) % m];
    const Point& e = v[i];
    if (s == e) continue;
    const Kernel::Vector_2 d = e - s;
    const FT t = ((p - s) * d) / (d * d);
    Point q = s;
    int where = -1;
    if (t >= 1) {
      q = e;
      where = 1;
    } else if (t > 0) {
      q = s + t * d;
      where = 0;
    }
    const FT d2 = CGAL::squared_distance(p, q);
    if (best_d2 < 0 || d2 < best_d2) {
      best_d2 = d2;
      best = q;
      best_edge = i;
      at_vertex = where;
    }
  }
  out.point = to_point2(best);
  out.distance = std::sqrt(CGAL::to_double(best_d2));
  out.active.push_back(edges[best_edge].tag);
  if (at_vertex < 0) out.active.push_back(edges[(best_edge + m - 1) % m].tag);
  if (at_vertex > 0) out.active.push_back(edges[(best_edge + 1) % m].tag);
  return out;
}

}  // namespace

PermissibleRegion permissible_region(double L, int sigma, double a, const std::vector<FollowerState>& samples,
                                     double box_half_width, Point2 target) {
  PermissibleRegion r;
  r.box_half_width = box_half_width;
  std::vector<Edge> lines = region_lines(L, sigma, a, samples);
  for (const Edge& b : box(box_half_width)) lines.push_back(b);
  const ConvexPolygon poly(intersect_half_planes(std::move(lines)));
  if (poly.empty()) return r;
  r.feasible = true;
  for (size_t i = 0; i < poly.edges().size(); ++i) {
    // Edge i ends at vertex i; the polygon lists each edge's start first.
    const size_t start = (i + poly.edges().size() - 1) % poly.edges().size();
    r.polygon.push_back(to_point2(poly.vertices()[start]));
    r.edges.push_back(poly.edges()[i].tag);
    if (poly.edges()[i].tag.sample < 0) r.touches_box = true;
  }
  r.closest = closest(poly, target);
  return r;
}

}  // namespace synth::geometry
