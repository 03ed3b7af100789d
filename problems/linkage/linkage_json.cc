#include "problems/linkage/linkage_json.h"

#include <cmath>

#include "common/input_error.h"
#include "common/number_text.h"
#include "common/units.h"
#include "geometry/cognates.h"

namespace synth::problems {
namespace {

using nlohmann::json;

// Rounds away float noise below 1e-12 so equal designs print equal text.
double clean(double v) {
  if (!std::isfinite(v)) return v;
  return std::round(v * 1e12) / 1e12;
}
json num_or_null(double v) { return std::isfinite(v) ? json(clean(v)) : json(nullptr); }

// No gait trainer is this large: a bound that keeps every figure derived from a document finite.
constexpr double kMaxDocumentLength = 100.0;

double wrap_deg(double rad) { return rad_to_deg(std::remainder(rad, kTwoPi)); }
// How a document records a linkage angle and a design's crank angle (deg).
double recorded_angle_deg(double rad) { return clean(wrap_deg(rad)); }
double recorded_crank_deg(double rad) { return clean(rad_to_deg(rad)); }

json transmission_json(const geometry::FourBar& fb) {
  double lo = 0, hi = 0;
  if (!geometry::transmission_range(fb, &lo, &hi)) return {{"min", nullptr}, {"max", nullptr}};
  return {{"min", clean(rad_to_deg(lo))}, {"max", clean(rad_to_deg(hi))}};
}

json violations_json(const std::vector<Violation>& vs) {
  json out = json::array();
  for (const Violation& v : vs) {
    out.push_back({{"check", v.check}, {"where", v.where}, {"value", num_or_null(v.value)}, {"bound", num_or_null(v.bound)}});
  }
  return out;
}

json cognate_json(const SynthesisSpec& spec, const LinkageState& design, const geometry::Cognate& c,
                  const char* kind) {
  json j;
  j["kind"] = kind;
  j["linkage"] = linkage_to_json(c.linkage);
  j["transmission_angle_deg"] = transmission_json(c.linkage);
  j["grashof"] = geometry::to_string(
      geometry::grashof_class(c.linkage.crank(), c.linkage.coupler(), c.linkage.rocker(), c.linkage.frame()));
  j["input_follows"] = c.follows_crank ? "crank" : "coupler";
  j["input_phase_deg"] = clean(rad_to_deg(c.phase));
  std::vector<Violation> vs;
  if (c.follows_crank) {
    LinkageState s = design;
    s.linkage = c.linkage;
    for (double& t : s.theta) t += c.phase;
    vs = evaluate_linkage(spec, s).violations;
  } else {
    vs = check_linkage(spec, c.linkage);
  }
  j["passes"] = vs.empty();
  j["violations"] = violations_json(vs);
  return j;
}

}  // namespace

json linkage_to_json(const geometry::FourBar& fb) {
  return {{"crank_pivot_m", {clean(fb.pivot_x()), clean(fb.pivot_y())}},
          {"rocker_pivot_m", {clean(fb.rocker_pivot_x()), clean(fb.rocker_pivot_y())}},
          {"crank_m", clean(fb.crank())},
          {"coupler_m", clean(fb.coupler())},
          {"rocker_m", clean(fb.rocker())},
          {"frame_m", clean(fb.frame())},
          {"frame_angle_deg", recorded_angle_deg(fb.p[geometry::kFrameAngle])},
          {"coupler_point_m", clean(fb.p[geometry::kPointDistance])},
          {"coupler_point_angle_deg", recorded_angle_deg(fb.p[geometry::kPointAngle])},
          {"branch", fb.branch}};
}

geometry::FourBar recorded_linkage(const geometry::FourBar& fb) {
  geometry::FourBar r = fb;
  for (int k : {geometry::kPivotX, geometry::kPivotY, geometry::kCrank, geometry::kCoupler, geometry::kRocker,
                geometry::kFrame, geometry::kPointDistance}) {
    r.p[k] = clean(fb.p[k]);
  }
  for (int k : {geometry::kFrameAngle, geometry::kPointAngle}) r.p[k] = deg_to_rad(recorded_angle_deg(fb.p[k]));
  return r;
}

double recorded_crank_angle(double theta) { return deg_to_rad(recorded_crank_deg(theta)); }

geometry::FourBar linkage_from_json(const json& j, const std::string& where) {
  if (!j.is_object()) throw InputError(where, j.dump().substr(0, 40), "must be an object");
  auto get = [&](const char* key) {
    if (!j.contains(key)) throw InputError(where + "." + key, "", "missing");
    if (!j.at(key).is_number()) throw InputError(where + "." + key, j.at(key).dump().substr(0, 40), "must be a number");
    const double v = j.at(key).get<double>();
    if (!std::isfinite(v)) throw InputError(where + "." + key, number_text(v), "must be finite");
    return v;
  };
  // Link lengths are lengths: a negative crank would turn the design by 180 deg unnoticed.
  auto length = [&](const char* key, bool zero_allowed) {
    const double v = get(key);
    if (v < 0 || (v == 0 && !zero_allowed) || v > kMaxDocumentLength) {
      throw InputError(where + "." + key, number_text(v),
                       std::string(zero_allowed ? "must be a length >= 0 m" : "must be a length > 0 m") + " and at most " +
                           number_text(kMaxDocumentLength) + " m");
    }
    return v;
  };
  geometry::FourBar fb;
  const auto coordinate = [](const json& v) { return v.is_number() && std::abs(v.get<double>()) <= kMaxDocumentLength; };
  if (!j.contains("crank_pivot_m") || !j.at("crank_pivot_m").is_array() || j.at("crank_pivot_m").size() != 2 ||
      !coordinate(j.at("crank_pivot_m")[0]) || !coordinate(j.at("crank_pivot_m")[1])) {
    throw InputError(where + ".crank_pivot_m", j.value("crank_pivot_m", json()).dump().substr(0, 60),
                     "must be [x, y] in metres, each within +-" + number_text(kMaxDocumentLength) + " m");
  }
  fb.p[geometry::kPivotX] = j.at("crank_pivot_m")[0].get<double>();
  fb.p[geometry::kPivotY] = j.at("crank_pivot_m")[1].get<double>();
  fb.p[geometry::kCrank] = length("crank_m", false);
  fb.p[geometry::kCoupler] = length("coupler_m", false);
  fb.p[geometry::kRocker] = length("rocker_m", false);
  fb.p[geometry::kFrame] = length("frame_m", false);
  fb.p[geometry::kFrameAngle] = deg_to_rad(get("frame_angle_deg"));
  fb.p[geometry::kPointDistance] = length("coupler_point_m", true);
  fb.p[geometry::kPointAngle] = deg_to_rad(get("coupler_point_angle_deg"));
  const double br = get("branch");
  if (br != 1.0 && br != -1.0) throw InputError(where + ".branch", std::to_string(br), "must be 1 or -1");
  fb.branch = static_cast<int>(br);
  return fb;
}

json design_to_json(const SynthesisSpec& spec, const SearchResult& result) {
  const LinkageState& d = result.design;
  const LinkageEvaluation& ev = result.evaluation;
  const geometry::FourBar& fb = d.linkage;
  json j;
  j["feasible"] = result.found();
  j["violations"] = violations_json(ev.violations);
  j["linkage"] = linkage_to_json(fb);
  j["grashof"] = geometry::to_string(ev.grashof);
  j["crank_direction"] = d.direction > 0 ? "ccw" : "cw";
  j["fit"] = {{"sum_distance_m", clean(ev.sum_distance)},
              {"rms_distance_m", clean(ev.rms_distance)},
              {"max_distance_m", clean(ev.max_distance)},
              {"mean_square_distance_m2", clean(ev.mean_square_distance)}};
  j["objectives"] = {{"distance_mean_square_m2", clean(ev.mean_square_distance)},
                     {"joints_mean_square_z", ev.has_leg ? num_or_null(ev.joint_z_mean_square) : json(nullptr)}};
  j["transmission_angle_deg"] = transmission_json(fb);
  if (spec.closed) {
    j["timing_lag_range_deg"] = clean(rad_to_deg(ev.lag_range));
    j["max_timing_lag_range_deg"] = spec.max_lag_range ? json(clean(rad_to_deg(*spec.max_lag_range))) : json(nullptr);
  }
  const double a = fb.crank();
  j["shape"] = {{"b_over_a", clean(fb.coupler() / a)},
                {"c_over_a", clean(fb.rocker() / a)},
                {"d_over_a", clean(fb.frame() / a)},
                {"e_over_a", clean(fb.p[geometry::kPointDistance] / a)},
                {"gamma_deg", clean(wrap_deg(fb.p[geometry::kPointAngle]))}};
  if (ev.has_leg) {
    // Over the gait samples, the closing sample (equal to the first) included.
    json hip = json::array(), knee = json::array();
    for (size_t i = 0; i <= ev.hip.size(); ++i) {
      const size_t k = i % ev.hip.size();
      hip.push_back(num_or_null(rad_to_deg(ev.hip[k])));
      knee.push_back(num_or_null(rad_to_deg(ev.knee[k])));
    }
    j["joints"] = {{"hip_deg", hip},
                   {"knee_deg", knee},
                   {"ik_failures", ev.ik_failures},
                   {"outside_band", ev.outside_one_sd},
                   {"outside_band_sd", ev.outside_band},
                   {"band_sd", spec.leg->band_sd}};
  }
  json targets = json::array();
  for (size_t i = 0; i < spec.targets.size(); ++i) {
    targets.push_back({{"crank_deg", recorded_crank_deg(d.theta[i])},
                       {"target", {{"x_m", clean(spec.targets[i].x)}, {"y_m", clean(spec.targets[i].y)}}},
                       {"coupler", {{"x_m", num_or_null(ev.matched[i].x)}, {"y_m", num_or_null(ev.matched[i].y)}}},
                       {"distance_m", num_or_null(ev.distance[i])}});
  }
  j["targets"] = targets;
  const geometry::CognatePair cog = geometry::roberts_cognates(fb, d.theta[0]);
  j["cognates"] = {cognate_json(spec, d, cog.crank_cognate, "crank"),
                   cognate_json(spec, d, cog.coupler_cognate, "coupler")};
  j["search"] = {{"starts", result.starts},
                 {"local_solves", result.local_solves},
                 {"feasible_designs", result.feasible_designs},
                 {"solver_status", result.solver_status},
                 {"from_cognate", result.from_cognate}};
  return j;
}

}  // namespace synth::problems
