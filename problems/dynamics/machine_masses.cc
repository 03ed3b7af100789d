#include "problems/dynamics/machine_masses.h"

#include <cmath>

#include "common/units.h"

namespace synth::problems {

namespace {

using geometry::Point2;

double dist2(Point2 a, Point2 b) { return (a.x - b.x) * (a.x - b.x) + (a.y - b.y) * (a.y - b.y); }

}  // namespace

PlanarMass bar_mass(Point2 a, Point2 b, double w, double t, double rho) {
  // A rectangle l x w and two half discs of diameter w at its ends.
  const double l = std::sqrt(dist2(a, b));
  const double m_rect = rho * t * l * w, m_ends = rho * t * kPi * w * w / 4;
  PlanarMass p;
  p.mass = m_rect + m_ends;
  p.com = {(a.x + b.x) / 2, (a.y + b.y) / 2};
  // The rectangle about its centre; each half disc as a disc of half the mass at its end.
  p.inertia = m_rect * (l * l + w * w) / 12 + m_ends * (w * w / 8 + l * l / 4);
  return p;
}

PlanarMass disc_mass(Point2 c, double r, double t, double rho) {
  PlanarMass p;
  p.mass = rho * t * kPi * r * r;
  p.com = c;
  p.inertia = p.mass * r * r / 2;
  return p;
}

PlanarMass polygon_mass(const std::vector<Point2>& q, double t, double rho) {
  // Green's theorem over the outline: area, first and second moments.
  double a = 0, cx = 0, cy = 0, jo = 0;
  const size_t n = q.size();
  for (size_t i = 0; i < n; ++i) {
    const Point2 p0 = q[i], p1 = q[(i + 1) % n];
    const double cr = p0.x * p1.y - p1.x * p0.y;
    a += cr / 2;
    cx += (p0.x + p1.x) * cr / 6;
    cy += (p0.y + p1.y) * cr / 6;
    jo += (p0.x * p0.x + p0.x * p1.x + p1.x * p1.x + p0.y * p0.y + p0.y * p1.y + p1.y * p1.y) * cr / 12;
  }
  PlanarMass p;
  if (a == 0) return p;
  const double s = rho * t;
  p.mass = s * std::abs(a);
  p.com = {cx / a, cy / a};
  p.inertia = s * std::abs(jo) - p.mass * (p.com.x * p.com.x + p.com.y * p.com.y);
  return p;
}

PlanarMass combined(const std::vector<PlanarMass>& parts) {
  PlanarMass c;
  for (const PlanarMass& p : parts) {
    c.com.x += p.mass * p.com.x;
    c.com.y += p.mass * p.com.y;
    c.mass += p.mass;
  }
  if (!(c.mass > 0)) return PlanarMass{};
  c.com = {c.com.x / c.mass, c.com.y / c.mass};
  for (const PlanarMass& p : parts) c.inertia += p.inertia + p.mass * dist2(p.com, c.com);
  return c;
}

LinkInertia link_inertia(const PlanarMass& part, Point2 from, Point2 to) {
  const double dx = to.x - from.x, dy = to.y - from.y, l = std::hypot(dx, dy);
  const double ux = dx / l, uy = dy / l, rx = part.com.x - from.x, ry = part.com.y - from.y;
  return {part.mass, part.inertia, rx * ux + ry * uy, -rx * uy + ry * ux};
}

double MachineMasses::total() const {
  double t = 0;
  for (const NamedMass& p : parts) t += p.mass;
  return t;
}

MachineMasses machine_masses(const MachineLayout& layout, const MachineMaterial& m) {
  MachineMasses out;
  const geometry::FourBar& fb = layout.linkage;
  const double w = m.link_width, t = m.plate_thickness, rho = m.plate_density;
  // Each link in its own frame: its first joint at the origin, its second on +x.
  const double L = layout.follower_length, a = fb.crank();
  const PlanarMass crank_bar = bar_mass({0, 0}, {std::max(a, L), 0}, w, t, rho);
  const PlanarMass roller = disc_mass({L, 0}, layout.roller_radius, m.roller_width, m.steel_density);
  out.crank = link_inertia(combined({crank_bar, roller}), {0, 0}, {1, 0});
  const double b = fb.coupler(), e = fb.p[geometry::kPointDistance], g = fb.p[geometry::kPointAngle];
  const PlanarMass bc = bar_mass({0, 0}, {b, 0}, w, t, rho);
  const PlanarMass bp = bar_mass({0, 0}, {e * std::cos(g), e * std::sin(g)}, w, t, rho);
  out.coupler = link_inertia(combined({bc, bp}), {0, 0}, {1, 0});
  const PlanarMass rocker = bar_mass({0, 0}, {fb.rocker(), 0}, w, t, rho);
  out.rocker = link_inertia(rocker, {0, 0}, {1, 0});
  // The carrier in its frame, the cam centre at layout.cam_centre.
  const Point2 c = layout.cam_centre;
  std::vector<PlanarMass> carrier{bar_mass({0, 0}, c, w, t, rho)};
  out.parts = {{"crank and follower arm", crank_bar.mass, false, t}, {"roller", roller.mass, true, m.roller_width},
               {"coupler", bc.mass + bp.mass, false, t}, {"rocker", rocker.mass, false, t}, {"carrier", carrier[0].mass, false, t}};
  for (const TrainGear& gp : layout.gears.gears) {
    if (gp.name == "sun") continue;  // fixed on the frame, about the shaft
    // A disc of its pitch circle, the train's face width thick.
    carrier.push_back(disc_mass(gear_centre(gp, c), gp.pitch_radius, layout.gears.face_width, m.steel_density));
    out.parts.push_back({gp.name + " gear", carrier.back().mass, true, layout.gears.face_width});
  }
  out.carrier = combined(carrier);
  out.cam = polygon_mass(layout.cam_profile, t, rho);
  out.parts.push_back({"cam", out.cam.mass, false, t});
  return out;
}

}  // namespace synth::problems
