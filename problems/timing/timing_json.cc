#include "problems/timing/timing_json.h"

#include <cmath>

#include "common/input_error.h"
#include "common/number_text.h"
#include "common/units.h"
#include "problems/gait/ankle_trajectory.h"
#include "problems/gait/gait_data.h"
#include "problems/linkage/linkage_json.h"

namespace synth::problems {
namespace {

using nlohmann::json;

json num(double v) { return std::isfinite(v) ? json(v) : json(nullptr); }

json series(const std::vector<double>& v) {
  json out = json::array();
  for (double x : v) out.push_back(num(x));
  return out;
}

json joints_json(const JointFit& j) {
  return {{"hip_F_deg2", num(j.hip_F_deg2)}, {"knee_F_deg2", num(j.knee_F_deg2)}, {"ik_failures", j.ik_failures},
          {"hip_deg", series(j.hip_deg)}, {"knee_deg", series(j.knee_deg)}};
}

json degree_table_json(const std::vector<DegreeRow>& rows) {
  json out = json::array();
  for (const DegreeRow& r : rows) {
    json row = {{"degree", r.degree}, {"ok", r.ok}};
    if (r.ok) {
      row["objective_deg2"] = num(r.objective_deg2);
      row["hip_F_deg2"] = num(r.joints.hip_F_deg2);
      row["knee_F_deg2"] = num(r.joints.knee_F_deg2);
      row["ik_failures"] = r.joints.ik_failures;
      row["seam_residual"] = num(r.seam_residual);
      row["condition_estimate"] = num(r.condition);
      row["rejected"] = r.rejected;
    } else {
      row["message"] = r.message;
    }
    out.push_back(row);
  }
  return out;
}

geometry::BasisKind basis_from_name(const std::string& name, const std::string& where) {
  if (name == "chebyshev") return geometry::BasisKind::kChebyshev;
  if (name == "monomial") return geometry::BasisKind::kMonomial;
  if (name == "fourier") return geometry::BasisKind::kFourier;
  throw InputError(where + ".basis", name, "must be chebyshev, monomial or fourier");
}

json follower_fit_json(const FollowerFitReport& r) {
  return {{"degree", r.degree},
          {"function", function_to_json(r.fit.function)},
          {"objective_deg2", num(r.fit.objective)},
          {"seam_residual", num(r.fit.seam_residual)},
          {"amplitude_deg", num(r.amplitude_deg)},
          {"min_deg", num(r.min_deg)},
          {"min_at_cam_deg", num(r.min_at_cam_deg)},
          {"max_deg", num(r.max_deg)},
          {"negative_excursion", r.min_deg < -1e-9},
          {"max_fit_error_deg", num(r.max_fit_error_deg)},
          {"max_fit_error_at", {{"gait_sample", r.max_fit_error_sample + 1}, {"cam_deg", num(r.max_fit_error_cam_deg)}}},
          {"gait_start",
           {{"fitted_deg", num(r.start_fitted_deg)},
            {"crank_lead_deg", num(r.start_crank_lead_deg)},
            {"reached_at_x_deg", num(r.gait_start_x_deg)}}},
          {"joints", joints_json(r.joints)}};
}

// A linkage file's targets must be the gait path of its own leg and table.
constexpr double kTargetTolerance = 1e-9;  // m

const json& field(const json& j, const std::string& key, const std::string& where) {
  if (!j.is_object() || !j.contains(key)) throw InputError(where + "." + key, "", "missing");
  return j.at(key);
}

constexpr double kMaxCrankDeg = 3600.0;
constexpr double kMaxSlope = 1000.0;           // deg per deg
constexpr double kMaxCoefficientDeg = 1e6;

double number(const json& j, const std::string& key, const std::string& where) {
  const json& v = field(j, key, where);
  if (!v.is_number() || !std::isfinite(v.get<double>())) throw InputError(where + "." + key, v.dump(), "must be a finite number");
  return v.get<double>();
}

// A crank angle of a design (deg in the document, rad returned): the angles
// go once round from within a turn of zero, so a bound far beyond that.
double crank_angle(const json& j, const std::string& key, const std::string& where) {
  const double deg = number(j, key, where);
  if (std::abs(deg) > kMaxCrankDeg) {
    throw InputError(where + "." + key, number_text(deg), "must be within +-" + number_text(kMaxCrankDeg) + " deg");
  }
  return deg_to_rad(deg);
}

void require_crank_rocker(const geometry::FourBar& fb, const std::string& where) {
  const geometry::GrashofClass g = geometry::grashof_class(fb.crank(), fb.coupler(), fb.rocker(), fb.frame());
  if (g != geometry::GrashofClass::kCrankRocker) {
    throw InputError(where, geometry::to_string(g),
                     "is not a crank-rocker: the crank cannot turn fully, so it has no timing function");
  }
}

// The crank angle and theta_ref as a timing document records them (deg).
double recorded_deg(double rad) { return rad_to_deg(rad); }

}  // namespace

TimingContext timing_context(const SynthesisSpec& spec, const LinkageState& design, const std::string& origin) {
  if (!spec.leg || !spec.closed) {
    throw InputError(origin + ": targets", "", "the linkage was synthesized for a point path, not a gait: timing needs gait samples");
  }
  TimingContext ctx;
  ctx.linkage = recorded_linkage(design.linkage);
  require_crank_rocker(ctx.linkage, origin + ": linkage");
  const LegConditions& leg = *spec.leg;
  ctx.leg = leg.leg;
  ctx.targets = spec.targets;
  ctx.hip_mean = leg.hip_mean;
  ctx.knee_mean = leg.knee_mean;
  ctx.hip_sd = leg.hip_sd;
  ctx.knee_sd = leg.knee_sd;
  for (double theta : design.theta) ctx.design_theta.push_back(recorded_crank_angle(theta));
  ctx.design_direction = design.direction > 0 ? 1 : -1;
  return ctx;
}

TimingDocument timing_document(const TimingContext& ctx, const TimingResult& timing, const FollowerResult& follower) {
  TimingDocument d;
  d.context = ctx;
  const TimingMap& map = timing.map;
  d.direction = map.direction;
  d.theta_ref = deg_to_rad(recorded_deg(map.theta_ref));
  for (size_t i = 0; i < ctx.targets.size(); ++i) {
    d.map_theta.push_back(deg_to_rad(recorded_deg(map.crank_at(map.crank_out_deg[i]))));
  }
  d.timing = timing.fit.function;
  d.follower = follower.fit.fit.function;
  d.shift_deg = follower.shift_deg;
  d.rotation_deg = follower.rotation_deg;
  return d;
}

bool is_design_document(const json& doc) {
  return doc.is_object() && doc.contains("checks") && doc.contains("linkage") && doc.contains("timing") &&
         doc.at("linkage").is_object() && doc.at("timing").is_object() && doc.at("timing").contains("source_linkage");
}

TimingContext timing_context_from_json(const json& doc, const std::string& origin, const std::string& gait_override,
                                       std::string* gait_source) {
  const std::string where = origin;
  TimingContext ctx;
  ctx.linkage = linkage_from_json(field(doc, "linkage", where), where + ": linkage");
  require_crank_rocker(ctx.linkage, where + ": linkage");
  const json& input = field(doc, "input", where);
  const json& points = field(input, "points_file", where + ": input");
  if (!points.is_string() || !points.get<std::string>().empty()) {
    throw InputError(where + ": input.points_file", points.dump(),
                     "the linkage was synthesized for a point path, not a gait: timing needs gait samples");
  }
  const json& leg = field(input, "leg", where + ": input");
  ctx.leg.thigh = number(leg, "thigh_m", where + ": input.leg");
  ctx.leg.shank = number(leg, "shank_m", where + ": input.leg");
  for (auto [key, v] : {std::pair{"thigh_m", ctx.leg.thigh}, std::pair{"shank_m", ctx.leg.shank}}) {
    if (v < kMinSegmentLength || v > kMaxSegmentLength) {
      throw InputError(where + ": input.leg." + key, number_text(v),
                       "must be between " + number_text(kMinSegmentLength) + " and " + number_text(kMaxSegmentLength) + " m");
    }
  }
  std::string gait_file = gait_override;
  if (gait_file.empty()) {
    const json& gf = field(input, "gait_file", where + ": input");
    if (!gf.is_string()) throw InputError(where + ": input.gait_file", gf.dump(), "must be a string");
    gait_file = gf.get<std::string>();
  }
  // A recorded gait file is named by the field that records it, --gait by the option.
  GaitTable table = gait_file.empty() ? default_gait_table()
                                      : load_gait_file(gait_file, gait_override.empty() ? where + ": input.gait_file" : "gait_file");
  close_cycle(&table);
  if (gait_source) *gait_source = table.source;
  const AnklePath path = ankle_path(table, ctx.leg);
  const json& targets = field(doc, "targets", where);
  if (!targets.is_array()) throw InputError(where + ": targets", targets.dump().substr(0, 40), "must be an array of targets");
  if (targets.size() != path.samples.size()) {
    throw InputError(where + ": targets", std::to_string(targets.size()) + " entries",
                     "must hold one entry per distinct gait sample (" + std::to_string(path.samples.size()) + ")");
  }
  for (size_t i = 0; i < path.samples.size(); ++i) {
    const std::string at = where + ": targets[" + std::to_string(i) + "].target";
    const json& t = field(targets[i], "target", where + ": targets[" + std::to_string(i) + "]");
    const double x = number(t, "x_m", at), y = number(t, "y_m", at);
    const geometry::Point2& q = path.samples[i].ankle;
    if (std::hypot(x - q.x, y - q.y) > kTargetTolerance) {
      throw InputError(at, "(" + std::to_string(x) + ", " + std::to_string(y) + ")",
                       "differs from the ankle path of the gait table " + table.source + " and leg (" +
                           std::to_string(q.x) + ", " + std::to_string(q.y) + "): give the gait table it was designed with");
    }
    ctx.targets.push_back(q);
    ctx.hip_mean.push_back(path.samples[i].hip_mean);
    ctx.knee_mean.push_back(path.samples[i].knee_mean);
    // The design's own crank angles are optional, but all or none.
    const bool has_angle = targets[i].contains("crank_deg");
    if (i > 0 && has_angle != !ctx.design_theta.empty()) {
      throw InputError(where + ": targets[" + std::to_string(i) + "].crank_deg", "", has_angle ? "given, but not for targets[0]" : "missing (targets[0] has one)");
    }
    if (has_angle) ctx.design_theta.push_back(crank_angle(targets[i], "crank_deg", where + ": targets[" + std::to_string(i) + "]"));
    ctx.hip_sd.push_back(path.samples[i].hip_sd);
    ctx.knee_sd.push_back(path.samples[i].knee_sd);
  }
  if (doc.contains("feasible") && !doc.at("feasible").is_boolean()) {
    throw InputError(where + ": feasible", doc.at("feasible").dump().substr(0, 40), "must be true or false");
  }
  if (doc.contains("crank_direction")) {
    const json& dir = doc.at("crank_direction");
    if (dir != "ccw" && dir != "cw") throw InputError(where + ": crank_direction", dir.dump().substr(0, 40), "must be ccw or cw");
    ctx.design_direction = dir == "ccw" ? 1 : -1;
  }
  return ctx;
}

json function_to_json(const geometry::FittedFunction& f) {
  return {{"basis", geometry::to_string(f.basis.kind())},
          {"degree", f.basis.degree()},
          {"domain_deg", {f.basis.x0(), f.basis.x1()}},
          {"slope", f.slope},
          {"coefficients", f.coefficients}};
}

geometry::FittedFunction function_from_json(const json& j, const std::string& where) {
  if (!j.is_object()) throw InputError(where, "", "must be an object");
  auto need = [&](const char* key) -> const json& {
    if (!j.contains(key)) throw InputError(where + "." + key, "", "missing");
    return j.at(key);
  };
  if (!need("basis").is_string()) throw InputError(where + ".basis", "", "must be a string");
  const geometry::BasisKind kind = basis_from_name(j.at("basis").get<std::string>(), where);
  if (!need("degree").is_number_integer() || j.at("degree").get<int>() < 0) {
    throw InputError(where + ".degree", need("degree").dump(), "must be a whole number >= 0");
  }
  // Bounds far beyond any fit of a gait cycle, so that evaluating the function stays finite.
  const auto within = [](const json& v, double bound) { return v.is_number() && std::abs(v.get<double>()) <= bound; };
  const json& dom = need("domain_deg");
  if (!dom.is_array() || dom.size() != 2 || !within(dom[0], kMaxCrankDeg) || !within(dom[1], kMaxCrankDeg) ||
      !(dom[1].get<double>() > dom[0].get<double>())) {
    throw InputError(where + ".domain_deg", dom.dump().substr(0, 60),
                     "must be [x0, x1] with x0 < x1, within +-" + number_text(kMaxCrankDeg) + " deg");
  }
  if (!within(need("slope"), kMaxSlope)) {
    throw InputError(where + ".slope", need("slope").dump().substr(0, 40), "must be a number within +-" + number_text(kMaxSlope));
  }
  geometry::FittedFunction f;
  f.basis = geometry::FunctionBasis(kind, j.at("degree").get<int>(), dom[0].get<double>(), dom[1].get<double>());
  f.slope = j.at("slope").get<double>();
  const json& c = need("coefficients");
  if (!c.is_array() || static_cast<int>(c.size()) != f.basis.size()) {
    throw InputError(where + ".coefficients", "", "must be an array of " + std::to_string(f.basis.size()) + " numbers");
  }
  for (size_t k = 0; k < c.size(); ++k) {
    if (!within(c[k], kMaxCoefficientDeg)) {
      throw InputError(where + ".coefficients[" + std::to_string(k) + "]", c[k].dump().substr(0, 40),
                       "must be a number within +-" + number_text(kMaxCoefficientDeg) + " deg");
    }
    f.coefficients.push_back(c[k].get<double>());
  }
  return f;
}

CamProfile cam_profile(const TimingDocument& t, CamProfile::Source source) {
  CamProfile p;
  p.source = source;
  p.timing = t.timing;
  p.refit = t.follower;
  p.shift_deg = t.shift_deg;
  p.rotation_deg = t.rotation_deg;
  return p;
}

TimingDocument timing_document_from_json(const json& doc, const std::string& origin) {
  if (is_design_document(doc)) return timing_document_from_json(doc.at("timing"), origin + ": timing");
  TimingDocument d;
  d.context = timing_context_from_json(field(doc, "source_linkage", origin), origin + ": source_linkage", "", nullptr);
  const json& t = field(doc, "timing", origin);
  const json& dir = field(t, "direction", origin + ": timing");
  if (dir != "ccw" && dir != "cw") throw InputError(origin + ": timing.direction", dir.dump(), "must be ccw or cw");
  d.direction = dir == "ccw" ? 1 : -1;
  d.theta_ref = deg_to_rad(number(t, "theta_ref_deg", origin + ": timing"));
  d.timing = function_from_json(field(t, "function", origin + ": timing"), origin + ": timing.function");
  const json& samples = field(t, "samples", origin + ": timing");
  if (!samples.is_array() || samples.size() != d.context.targets.size() + 1) {
    throw InputError(origin + ": timing.samples", "", "must hold one entry per gait sample of the closed cycle");
  }
  for (size_t i = 0; i < d.context.targets.size(); ++i) {
    d.map_theta.push_back(crank_angle(samples[i], "crank_absolute_deg", origin + ": timing.samples[" + std::to_string(i) + "]"));
  }
  const json& f = field(doc, "follower", origin);
  d.follower = function_from_json(field(f, "function", origin + ": follower"), origin + ": follower.function");
  d.shift_deg = number(f, "shift_deg", origin + ": follower");
  d.rotation_deg = number(f, "rotation_deg", origin + ": follower");
  return d;
}

json timing_to_json(const TimingResult& t, const TimingOptions& o) {
  json samples = json::array();
  for (size_t i = 0; i < t.map.x_deg.size(); ++i) {
    const size_t k = i % t.map.theta.size();
    json s = {{"x_deg", t.map.x_deg[i]},
              {"crank_deg", t.map.crank_out_deg[i]},
              {"crank_absolute_deg", recorded_deg(t.map.crank_at(t.map.crank_out_deg[i]))},
              {"distance_m", t.map.distance[k]}};
    s["fitted_deg"] = t.fit.function(t.map.x_deg[i]);
    samples.push_back(s);
  }
  const geometry::FittedFunction& f = t.fit.function;
  json j;
  j["direction"] = t.map.direction > 0 ? "ccw" : "cw";
  j["theta_ref_deg"] = recorded_deg(t.map.theta_ref);
  j["samples"] = samples;
  j["basis"] = to_string(o.basis);
  j["continuity"] = o.continuity;
  j["degree"] = t.degree;
  j["selection"] = t.selection;
  j["function"] = function_to_json(f);
  j["coefficients"] = f.coefficients;
  j["objective_deg2"] = t.fit.objective;
  if (t.c1_objective_deg2) {
    j["continuity_price"] = {{"objective_c1_deg2", *t.c1_objective_deg2},
                             {"increase_deg2", t.fit.objective - *t.c1_objective_deg2}};
  }
  j["seam"] = {{"y_start_deg", f(0.0)},
               {"y_end_deg", f(360.0)},
               {"d1_start", f(0.0, 1)}, {"d1_end", f(360.0, 1)},
               {"d2_start", f(0.0, 2)}, {"d2_end", f(360.0, 2)},
               {"d3_start", f(0.0, 3)}, {"d3_end", f(360.0, 3)},
               {"max_residual", t.fit.seam_residual}};
  j["min_slope"] = {{"value", t.min_slope}, {"at_x_deg", t.min_slope_at_deg}, {"crank_turns_back", t.min_slope < 0}};
  j["joints"] = joints_json(t.joints);
  j["discrete_joints"] = joints_json(t.discrete_joints);
  j["degree_table"] = degree_table_json(t.table);
  return j;
}

json follower_to_json(const FollowerResult& f, const FollowerOptions& o) {
  json samples = json::array();
  for (const FollowerSample& s : f.samples) {
    samples.push_back({{"gait_sample", s.gait_sample + 1}, {"cam_deg", s.cam_deg}, {"value_deg", s.value_deg},
                       {"fitted_deg", f.fit.fit.function(s.cam_deg)}});
  }
  json j = follower_fit_json(f.fit);
  j["shift_deg"] = f.shift_deg;
  j["rotation_deg"] = f.rotation_deg;
  j["theta_ref2_deg"] = f.theta_ref2_deg;
  j["samples_deg"] = samples;
  j["basis"] = to_string(o.basis);
  j["continuity"] = o.continuity;
  j["p0_slope"] = o.p0_slope;
  j["selection"] = f.selection;
  j["coefficients"] = f.fit.fit.function.coefficients;
  j["degree_table"] = degree_table_json(f.table);
  if (f.c1_objective_deg2) {
    j["continuity_price"] = {{"objective_c1_deg2", *f.c1_objective_deg2},
                             {"increase_deg2", f.fit.fit.objective - *f.c1_objective_deg2}};
  }
  if (f.pinned) {
    json p = follower_fit_json(*f.pinned);
    p["weight"] = o.pin_start_weight;
    p["objective_unweighted_deg2"] = f.pinned->objective_unpinned_deg2;
    p["price"] = {{"objective_increase_deg2", f.pinned->objective_unpinned_deg2 - f.fit.objective_unpinned_deg2},
                  {"hip_F_change_deg2", f.pinned->joints.hip_F_deg2 - f.fit.joints.hip_F_deg2},
                  {"knee_F_change_deg2", f.pinned->joints.knee_F_deg2 - f.fit.joints.knee_F_deg2}};
    j["pinned_start"] = p;
  }
  return j;
}

json gears_to_json(const std::vector<GearOption>& gears) {
  json out = json::array();
  for (const GearOption& g : gears) {
    out.push_back({{"cam_direction", g.cam_relative > 0 ? "ccw" : "cw"},
                   {"carrier_speed", g.carrier_speed},
                   {"cam_speed", g.cam_speed},
                   {"ns_over_np", g.ns_over_np},
                   {"idlers", g.idlers},
                   {"pulleys_possible", g.pulleys_possible}});
  }
  return out;
}

json gear_train_to_json(const GearTrain& t) {
  json gears = json::array(), meshes = json::array();
  for (const TrainGear& g : t.gears) {
    gears.push_back({{"gear", g.name}, {"teeth", g.teeth}, {"pitch_radius_m", g.pitch_radius},
                     {"tip_radius_m", g.tip_radius}, {"root_radius_m", g.root_radius},
                     {"from_pivot_m", g.along}, {"across_m", g.across}});
  }
  for (size_t k = 0; k < t.centre_distances.size(); ++k) {
    meshes.push_back({{"mesh", t.gears[k].name + "-" + t.gears[k + 1].name},
                      {"centre_distance_m", t.centre_distances[k]},
                      {"min_backlash_m", t.min_backlash[k]}});
  }
  return {{"module_mm", 1e3 * t.module}, {"pressure_angle_deg", kGearPressureAngleDeg}, {"face_width_m", t.face_width},
          {"pivot_distance_m", t.pivot_distance}, {"placement", t.placement}, {"ratio_sun_over_planet", t.ratio()},
          {"cam_play_deg", t.cam_play_deg}, {"gears", gears}, {"meshes", meshes}};
}

}  // namespace synth::problems
