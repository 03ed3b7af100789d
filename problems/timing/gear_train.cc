#include "problems/timing/gear_train.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "common/input_error.h"
#include "common/number_text.h"
#include "common/units.h"

namespace synth::problems {

std::vector<GearOption> gear_options(int crank_direction) {
  std::vector<GearOption> out;
  const double carrier = crank_direction >= 0 ? 1.0 : -1.0;  // Eq. 3.26, in the crank's direction
  const double sun = 0.0;
  for (int rel : {1, -1}) {
    GearOption g;
    g.cam_relative = rel;
    g.carrier_speed = carrier;
    g.cam_speed = rel + carrier;                             // Eq. 3.27 (Eq. 3.28: 2 or 0)
    g.ns_over_np = (g.cam_speed - carrier) / (sun - carrier);  // Eq. 3.29
    const bool same_way = g.ns_over_np > 0;
    g.idlers = same_way ? "odd (1 idler)" : "even (0: sun and planet in direct mesh)";
    g.pulleys_possible = same_way;  // Eq. 3.30: R_S / R_P > 0
    out.push_back(g);
  }
  return out;
}

const std::vector<double>& iso54_modules() {
  static const std::vector<double> m = {1e-3, 1.25e-3, 1.5e-3, 2e-3, 2.5e-3, 3e-3, 4e-3, 5e-3, 6e-3, 8e-3, 10e-3};
  return m;
}

bool is_iso54_module(double module) {
  const std::vector<double>& all = iso54_modules();
  return std::any_of(all.begin(), all.end(), [&](double m) { return std::abs(module - m) <= 1e-9 * m; });
}

void require_iso54_module(const std::string& field, double module_mm) {
  if (is_iso54_module(1e-3 * module_mm)) return;
  throw InputError(field, exact_number_text(module_mm),
                   "must be an ISO 54 first-choice module: 1, 1.25, 1.5, 2, 2.5, 3, 4, 5, 6, 8 or 10 mm");
}

double train_pivot_distance(const GearOption& g, double pivot_distance, double module) {
  if (g.ns_over_np > 0) return pivot_distance;
  return module * std::max<double>(kMinGearTeeth, std::round(pivot_distance / module));
}

namespace {

TrainGear gear(const std::string& name, int teeth, double module, double along, double across) {
  const double r = 0.5 * module * teeth;
  return {name, teeth, r, r + module, r - 1.25 * module, along, across};
}

std::string mm(double m) { return number_text(1e3 * m) + " mm"; }

// ISO/TR 10064-2: j_bn,min = 2/3 (0.06 + 0.0005 a + 0.03 m), in mm.
double min_normal_backlash(double centre_distance, double module) {
  return 1e-3 * (2.0 / 3.0) * (0.06 + 0.0005 * 1e3 * centre_distance + 0.03 * 1e3 * module);
}

}  // namespace

GearTrain gear_train(const GearOption& g, double d, double module, const std::string& module_field) {
  require_iso54_module(module_field, 1e3 * module);
  if (!(d > 0) || !std::isfinite(d)) throw InfeasibleError("gears: the pivot distance " + number_text(d) + " m is not a length");
  GearTrain t;
  t.module = module;
  t.face_width = kFaceWidthModules * module;
  t.pivot_distance = d;
  const double n = d / module;  // the pivot distance in modules
  if (g.ns_over_np < 0) {
    const int z = static_cast<int>(std::lround(n));
    if (std::abs(module * z - d) > 1e-9 * d) {
      throw InfeasibleError("gears: sun and planet in direct mesh are m z = " + mm(module * z) + " apart, not the pivot distance " +
                            mm(d) + " (module " + mm(module) + ")");
    }
    if (z < kMinGearTeeth) {
      throw InfeasibleError("gears: the pivot distance " + mm(d) + " gives sun and planet " + std::to_string(z) +
                            " teeth of module " + mm(module) + ", fewer than " + std::to_string(kMinGearTeeth) +
                            "; a module of at most " + mm(d / kMinGearTeeth) + " gives enough");
    }
    t.placement = "direct mesh";
    t.gears = {gear("sun", z, module, 0, 0), gear("planet", z, module, d, 0)};
  } else {
    // Sun and planet near a quarter of the pivot distance each (the idler
    // as large), their tip circles apart: z + 2 < d / m.
    const int z = std::min(static_cast<int>(std::lround(n / 2)), static_cast<int>(std::ceil(n - 2.0)) - 1);
    const int zi = std::max(kMinGearTeeth, static_cast<int>(std::ceil(n - z - 1e-9)));
    if (z < kMinGearTeeth) {
      throw InfeasibleError("gears: the pivot distance " + mm(d) + " holds no sun and planet of " +
                            std::to_string(kMinGearTeeth) + " teeth of module " + mm(module) +
                            " whose tips clear each other; a module of at most " + mm(d / (kMinGearTeeth + 3)) + " does");
    }
    const double a = 0.5 * module * (z + zi);  // either mesh's centre distance
    const double half = 0.5 * d;
    const double across = a - half > 1e-12 * d ? std::sqrt((a - half) * (a + half)) : 0.0;
    t.placement = across > 0 ? "idler off the line of centres" : "idler on the line of centres";
    t.gears = {gear("sun", z, module, 0, 0), gear("idler", zi, module, half, across), gear("planet", z, module, d, 0)};
  }
  const double planet = t.gears.back().pitch_radius;
  double play = 0;
  for (size_t k = 0; k + 1 < t.gears.size(); ++k) {
    const double a = 0.5 * module * (t.gears[k].teeth + t.gears[k + 1].teeth);
    t.centre_distances.push_back(a);
    t.min_backlash.push_back(min_normal_backlash(a, module));
    play += t.min_backlash.back() / std::cos(deg_to_rad(kGearPressureAngleDeg)) / planet;
  }
  t.cam_play_deg = rad_to_deg(play);
  return t;
}

std::string gear_train_summary(const GearTrain& t) {
  std::string teeth, centres;
  for (const TrainGear& g : t.gears) teeth += (teeth.empty() ? "" : ", ") + g.name + " " + std::to_string(g.teeth);
  for (double a : t.centre_distances) centres += (centres.empty() ? "" : " + ") + mm(a);
  std::string s = t.placement + ", module " + mm(t.module) + ": " + teeth + " teeth; centres " + centres;
  if (t.gears.size() > 2) s += " (the idler " + mm(t.gears[1].across) + " off the line)";
  return s + ", face width " + mm(t.face_width) + "; the least backlash lets the cam play " + number_text(t.cam_play_deg) + " deg";
}

geometry::Point2 gear_centre(const TrainGear& g, geometry::Point2 c) {
  const double d = std::hypot(c.x, c.y);
  const double ux = d > 0 ? c.x / d : 1.0, uy = d > 0 ? c.y / d : 0.0;
  return {g.along * ux - g.across * uy, g.along * uy + g.across * ux};
}

GearTrainFit gear_train_fit(const GearTrain& t, const GearOption& g, geometry::Point2 cam_centre) {
  GearTrainFit f;
  std::vector<geometry::Point2> at;
  for (const TrainGear& gear : t.gears) at.push_back(gear_centre(gear, cam_centre));
  const auto apart = [&](size_t i, size_t j) { return std::hypot(at[i].x - at[j].x, at[i].y - at[j].y); };
  f.min_teeth = t.gears.empty() ? 0 : t.gears.front().teeth;
  f.tip_clearance = std::numeric_limits<double>::infinity();
  for (size_t i = 0; i < t.gears.size(); ++i) {
    f.min_teeth = std::min(f.min_teeth, t.gears[i].teeth);
    for (size_t j = i + 1; j < t.gears.size(); ++j) {
      if (j == i + 1) {
        f.mesh_error = std::max(f.mesh_error, std::abs(apart(i, j) - 0.5 * t.module * (t.gears[i].teeth + t.gears[j].teeth)));
      } else {
        f.tip_clearance = std::min(f.tip_clearance, apart(i, j) - t.gears[i].tip_radius - t.gears[j].tip_radius);
      }
    }
  }
  if (!at.empty()) f.planet_offset = std::hypot(at.back().x - cam_centre.x, at.back().y - cam_centre.y);
  f.ratio_error = t.gears.empty() ? 1.0 : t.ratio() - std::abs(g.ns_over_np);
  return f;
}

}  // namespace synth::problems
