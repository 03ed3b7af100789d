#include "trainer/linkage_stage.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <ostream>
#include <sstream>

#include "common/input_error.h"
#include "common/number_list.h"
#include "common/option_range.h"
#include "common/number_text.h"
#include "common/units.h"
#include "problems/gait/ankle_trajectory.h"
#include "problems/gait/gait_data.h"
#include "problems/linkage/linkage_json.h"
#include "trainer/points_file.h"

namespace synth {
namespace {

constexpr double kFloorClearance = 0.05;  // m below the lowest ankle point
constexpr size_t kMinPoints = 5;
// The search's time grows with the square of the target count (about 100 s
// at this limit with the default 100 starts).
constexpr size_t kMaxPoints = 1000;
constexpr double kMinKneeMarginDeg = 0.05;
// Points: the bound over the targets' bounding-box diagonal, and the
// shortest link (either path) over it.
constexpr double kMaxSizeOverDiagonal = 10.0, kMinLinkOverDiagonal = 0.01;

void require_finite(const char* field, double v) {
  if (!std::isfinite(v)) throw InputError(field, number_text(v), "must be a finite number");
}

problems::PivotRegion parse_region(const std::string& text, double lowest_y) {
  problems::PivotRegion r;
  if (text == "any") return r;
  if (text == "floor" || text.rfind("floor:", 0) == 0) {
    double clearance = kFloorClearance;
    if (text != "floor") {
      try {
        clearance = parse_number_list(text.substr(6), ',', 1, "pivot_region", "")[0];
      } catch (const InputError&) {
        throw InputError("pivot_region", text, "expected floor:CLEARANCE in metres");
      }
      if (std::abs(clearance) > 10.0) throw InputError("pivot_region", text, "the floor clearance must be within 10 m");
    }
    r.name = "floor";
    r.y_max = lowest_y - clearance;
    return r;
  }
  const std::vector<double> v = parse_number_list(text, ',', 4, "pivot_region",
                                                  "any, floor, floor:CLEARANCE or XMIN,XMAX,YMIN,YMAX in metres");
  if (!(v[0] < v[1]) || !(v[2] < v[3])) throw InputError("pivot_region", text, "needs XMIN < XMAX and YMIN < YMAX");
  r.name = "box";
  r.x_min = v[0];
  r.x_max = v[1];
  r.y_min = v[2];
  r.y_max = v[3];
  return r;
}

}  // namespace

std::string height_range() { return "must be between 0.5 and 2.5 m"; }
std::string segment_range() { return "must be between 0.1 and 1.0 m"; }

void require_leg_of_a_patient(const geometry::LegLengths& leg, const std::string& field) {
  const double h = problems::height_from_leg(leg);
  if (h < kMinHeightM || h > kMaxHeightM) {
    throw InputError(field, number_text(leg.thigh) + " + " + number_text(leg.shank) + " m",
                     "is the leg of a patient " + number_text(h) + " m tall (thigh + shank = " +
                         number_text(problems::kThighOverHeight + problems::kShankOverHeight) + " H): the height " + height_range());
  }
}

problems::SynthesisSpec linkage_spec(const LinkageStageOptions& o, std::string* description) {
  if (o.starts < 1) throw InputError("starts", std::to_string(o.starts), "must be at least 1");
  if (o.refine < 1) throw InputError("refine", std::to_string(o.refine), "must be at least 1");
  require_finite("min_transmission_deg", o.min_transmission_deg);
  require_in_range("min_transmission_deg", o.min_transmission_deg, 1.0, 89.0, "degrees");
  require_in_range("band_sd", o.band_sd, 0.01, 10.0, "SD");
  require_finite("knee_margin_deg", o.knee_margin_deg);
  if (o.knee_margin_deg < kMinKneeMarginDeg || o.knee_margin_deg > 10.0) {
    throw InputError("knee_margin_deg", number_text(o.knee_margin_deg),
                     "must be in [" + number_text(kMinKneeMarginDeg) +
                         ", 10] degrees (at full extension the leg's inverse kinematics is singular)");
  }

  require_finite("reach_margin_m", o.reach_margin_m);
  require_in_range("reach_margin_m", o.reach_margin_m, 0.0, kMaxReachMarginM, "m");

  problems::SynthesisSpec spec;
  spec.min_transmission = deg_to_rad(o.min_transmission_deg);
  spec.min_crank_step = deg_to_rad(0.5);
  std::ostringstream what;

  if (!o.points_file.empty()) {
    if (o.height_m || o.thigh_m || o.shank_m || !o.gait_file.empty()) {
      throw InputError("points_file", o.points_file, "cannot be combined with `height_m`, `thigh_m`, `shank_m` or `gait_file`");
    }
    if (o.objective == problems::Objective::kJoints) {
      throw InputError("objective", "joints", "needs a gait path (not `points_file`)");
    }
    std::vector<geometry::Point2> pts = load_points_file(o.points_file);
    if (!o.open_path && pts.size() > 1 && pts.front().x == pts.back().x && pts.front().y == pts.back().y) pts.pop_back();
    if (pts.size() < kMinPoints) {
      throw InputError(o.points_file, std::to_string(pts.size()) + " points",
                       "at least " + std::to_string(kMinPoints) + " distinct target points are needed");
    }
    if (pts.size() > kMaxPoints) {
      throw InputError(o.points_file, std::to_string(pts.size()) + " points",
                       "at most " + std::to_string(kMaxPoints) + " target points");
    }
    spec.targets = pts;
    spec.closed = !o.open_path;
    what << pts.size() << " target points from " << o.points_file << (o.open_path ? " (open path)" : " (closed path)");
  } else {
    if (o.open_path) throw InputError("open_path", "", "applies to `points_file` only");
    geometry::LegLengths leg;
    if (o.thigh_m || o.shank_m) {
      if (o.height_m) throw InputError("height_m", number_text(*o.height_m), "give either `height_m` or `thigh_m` and `shank_m`");
      if (!o.thigh_m || !o.shank_m) throw InputError(o.thigh_m ? "shank_m" : "thigh_m", "", "`thigh_m` and `shank_m` go together");
      for (auto [name, v] : {std::pair{"thigh_m", *o.thigh_m}, std::pair{"shank_m", *o.shank_m}}) {
        require_finite(name, v);
        if (v < kMinSegmentM || v > kMaxSegmentM) throw InputError(name, number_text(v), segment_range());
      }
      leg = {*o.thigh_m, *o.shank_m};
      require_leg_of_a_patient(leg, "thigh_m");
      what << "thigh " << leg.thigh << " m, shank " << leg.shank << " m";
    } else {
      const double h = o.height_m.value_or(1.75);
      require_finite("height_m", h);
      if (h < kMinHeightM || h > kMaxHeightM) throw InputError("height_m", number_text(h), height_range());
      leg = problems::leg_from_height(h);
      what << "height " << h << " m (thigh " << problems::kThighOverHeight << " H = " << leg.thigh << " m, shank "
           << problems::kShankOverHeight << " H = " << leg.shank << " m)";
    }
    problems::GaitTable table = o.gait_file.empty() ? problems::default_gait_table() : problems::load_gait_file(o.gait_file);
    problems::close_cycle(&table);
    const problems::AnklePath path = problems::ankle_path(table, leg);
    problems::LegConditions cond;
    cond.leg = leg;
    cond.band_sd = o.band_sd;
    cond.knee_min = deg_to_rad(o.knee_margin_deg);
    cond.reach_margin = o.reach_margin_m;
    spec.reach_tolerance = o.reach_tolerance_m;
    cond.gait_source = table.source;
    for (const problems::GaitSample& s : path.samples) {
      spec.targets.push_back(s.ankle);
      cond.hip_mean.push_back(s.hip_mean);
      cond.hip_sd.push_back(s.hip_sd);
      cond.knee_mean.push_back(s.knee_mean);
      cond.knee_sd.push_back(s.knee_sd);
    }
    spec.leg = cond;
    const double height_equiv = problems::height_from_leg(leg);
    spec.size_center = {0.0, 0.0};
    spec.max_link = kMaxSizeOverHeight * height_equiv;
    spec.max_pivot_radius = kMaxSizeOverHeight * height_equiv;
    what << "; gait " << table.source << ", " << table.samples() << " samples, cycle closed (sample "
         << table.samples() << " set equal to sample 1: hip " << table.replaced_hip_deg << " -> "
         << table.hip.mean_deg.back() << " deg, knee " << table.replaced_knee_deg << " -> "
         << table.knee.mean_deg.back() << " deg)";
  }
  spec.weights.assign(spec.targets.size(), 1.0);
  double xmin = std::numeric_limits<double>::infinity(), xmax = -xmin, ymin = xmin, ymax = -xmin;
  for (const geometry::Point2& q : spec.targets) {
    xmin = std::min(xmin, q.x);
    xmax = std::max(xmax, q.x);
    ymin = std::min(ymin, q.y);
    ymax = std::max(ymax, q.y);
  }
  const double diag = std::hypot(xmax - xmin, ymax - ymin);
  if (!(diag > 0.0)) throw InputError("targets", "", "all target points coincide");
  spec.length_scale = diag;
  if (!spec.leg) {
    spec.size_center = {(xmin + xmax) / 2, (ymin + ymax) / 2};
    spec.max_link = kMaxSizeOverDiagonal * diag;
    spec.max_pivot_radius = kMaxSizeOverDiagonal * diag;
  }
  spec.min_link = kMinLinkOverDiagonal * diag;
  if (o.max_size_m) {
    require_finite("max_size_m", *o.max_size_m);
    if (!(*o.max_size_m > 2.0 * spec.min_link) || *o.max_size_m > 100.0) {
      throw InputError("max_size_m", number_text(*o.max_size_m),
                       "must be above " + number_text(2.0 * spec.min_link) + " m (twice the shortest link) and at most 100 m");
    }
    spec.max_link = spec.max_pivot_radius = *o.max_size_m;
  }
  spec.region = parse_region(o.pivot_region, ymin);
  require_finite("max_lag_range_deg", o.max_lag_range_deg);
  if (o.max_lag_range_deg != 0) require_in_range("max_lag_range_deg", o.max_lag_range_deg, 1.0, 359.0, "deg (0: no limit)");
  if (o.max_lag_range_deg > 0) {
    if (!spec.closed) throw InputError("max_lag_range_deg", number_text(o.max_lag_range_deg), "needs a closed path");
    if (o.max_lag_range_deg >= 360) throw InputError("max_lag_range_deg", number_text(o.max_lag_range_deg), "must be below 360 deg");
    spec.max_lag_range = deg_to_rad(o.max_lag_range_deg);
  }
  if (o.cam) {
    if (!spec.closed || !spec.leg) throw InputError("linkage.cam_aware", "true", "needs a gait path (a closed cycle)");
    spec.cam = *o.cam;
    const int n = static_cast<int>(spec.targets.size());
    const int harmonics = o.cam_harmonics.value_or(problems::max_proxy_harmonics(n));
    problems::set_interpolations(&*spec.cam, n, harmonics);
    what << "; designed for its cam (alpha_max " << rad_to_deg(spec.cam->alpha_max) << " deg)";
  }
  if (description) *description = what.str();
  return spec;
}

problems::SearchOptions search_options(const LinkageStageOptions& o) {
  problems::SearchOptions so;
  so.seed = o.seed;
  so.starts = o.starts;
  so.refine = o.refine;
  so.backend = o.backend;
  so.objective = o.objective;
  return so;
}

namespace {

// The stage's document: its input and its design.
void write_stage_doc(const LinkageStageOptions& o, LinkageStage* stage) {
  const std::string& description = stage->description;
  const problems::SynthesisSpec& spec = stage->spec;
  const problems::SearchResult& result = stage->result;
  nlohmann::json& doc = stage->doc;
  doc["synth_version"] = SYNTH_VERSION;
  doc["input"] = {{"description", description},
                  {"seed", o.seed},
                  {"starts", o.starts},
                  {"refine", o.refine},
                  {"objective", problems::to_string(o.objective)},
                  {"backend", solvers::to_string(o.backend)},
                  {"min_transmission_deg", o.min_transmission_deg},
                  {"band_sd", o.band_sd},
                  {"knee_margin_deg", o.knee_margin_deg},
                  {"reach_margin_m", o.reach_margin_m},
                  {"reach_tolerance_m", o.reach_tolerance_m},
                  {"pivot_region", o.pivot_region},
                  {"max_lag_range_deg", o.max_lag_range_deg},
                  {"max_size_m", o.max_size_m ? nlohmann::json(*o.max_size_m) : nlohmann::json()},
                  {"max_link_m", spec.max_link},
                  {"max_pivot_radius_m", spec.max_pivot_radius},
                  {"points_file", o.points_file},
                  {"gait_file", o.gait_file}};
  if (spec.leg) doc["input"]["leg"] = {{"thigh_m", spec.leg->leg.thigh}, {"shank_m", spec.leg->leg.shank}};
  if (spec.cam) {
    const problems::CamProxy& c = *spec.cam;
    doc["input"]["cam_aware"] = {{"alpha_max_deg", rad_to_deg(c.alpha_max)},
                                 {"cam_direction", c.cam_direction == 0 ? "either" : c.cam_direction > 0 ? "ccw" : "cw"},
                                 {"follower_length_m", c.follower_length},
                                 {"roller_ratio", c.roller_ratio},
                                 {"max_pivot_distance_m", c.max_pivot_distance},
                                 {"max_prime_radius_m", std::isfinite(c.max_prime_radius) ? nlohmann::json(c.max_prime_radius) : nlohmann::json()},
                                 {"min_shaft_clearance_m", std::isfinite(c.min_shaft_clearance) ? nlohmann::json(c.min_shaft_clearance) : nlohmann::json()},
                                 {"harmonics", c.interpolation->harmonics},
                                 {"points", c.interpolation->points}};
  }
  doc.update(problems::design_to_json(spec, result));
}

}  // namespace

Outcome leg_band_outcome(const problems::SynthesisSpec& spec) {
  if (!spec.leg) return Outcome::success();
  const problems::LegConditions& cond = *spec.leg;
  for (size_t i = 0; i < cond.knee_mean.size(); ++i) {
    if (cond.knee_lower(i) > cond.knee_upper(i)) {
      return Outcome::missed("knee_band", cond.knee_upper(i), cond.knee_floor(),
                             "gait sample " + std::to_string(i + 1) + ": knee band [" +
                                 number_text(rad_to_deg(cond.knee_mean[i] - cond.band_sd * cond.knee_sd[i])) + ", " +
                                 number_text(rad_to_deg(cond.knee_upper(i))) + "] deg lies below the knee's floor " +
                                 number_text(rad_to_deg(cond.knee_floor())) + " deg (knee margin " +
                                 number_text(rad_to_deg(cond.knee_min)) + " deg, reach margin " +
                                 number_text(cond.reach_margin) + " m): no reachable ankle position satisfies it");
    }
  }
  return Outcome::success();
}

LinkageStage linkage_stage(const LinkageStageOptions& o, std::ostream& err) {
  LinkageStage stage;
  stage.spec = linkage_spec(o, &stage.description);
  const problems::SynthesisSpec& spec = stage.spec;
  stage.outcome = leg_band_outcome(spec);
  if (!stage.outcome.solved()) return stage;
  problems::SearchOptions so = search_options(o);
  if (!o.quiet) {
    err << "synth linkage: " << stage.description << "\n";
    so.progress = [&err](const std::string& s) { err << "  " << s << "\n"; };
  }
  stage.result = problems::synthesize_path(spec, so);
  if (stage.result.design.theta.size() != spec.targets.size()) {
    stage.outcome = Outcome::infeasible("no start of the search could be placed on the " + std::to_string(spec.targets.size()) +
                                        " targets (" + std::to_string(o.starts) + " starts)");
    return stage;
  }
  stage.outcome = stage.result.outcome;
  write_stage_doc(o, &stage);
  return stage;
}

namespace {

// A stage given its design: the knee bands' outcome, then the design's.
Outcome given_outcome(const LinkageStage& stage) {
  const Outcome band = leg_band_outcome(stage.spec);
  return band.solved() ? stage.result.outcome : band;
}

}  // namespace

LinkageStage given_linkage_stage(const LinkageStageOptions& o, problems::SynthesisSpec spec, std::string description,
                                 const problems::LinkageState& design, const std::string& status) {
  problems::SearchResult r;
  r.design = design;
  r.evaluation = problems::evaluate_linkage(spec, design);
  r.outcome = problems::linkage_outcome(r.evaluation);
  r.feasible_designs = r.found() ? 1 : 0;
  r.ranked = {design};
  r.solver_status = status;
  return linkage_stage_of(o, std::move(spec), std::move(description), std::move(r));
}

LinkageStage given_linkage_stage(const LinkageStageOptions& o, const problems::LinkageState& design) {
  std::string description;
  problems::SynthesisSpec spec = linkage_spec(o, &description);
  return given_linkage_stage(o, std::move(spec), std::move(description), design, "");
}

LinkageStage linkage_stage_of(const LinkageStageOptions& o, problems::SynthesisSpec spec, std::string description,
                              problems::SearchResult result) {
  LinkageStage stage;
  stage.spec = std::move(spec);
  stage.result = std::move(result);
  stage.description = std::move(description);
  stage.outcome = given_outcome(stage);
  write_stage_doc(o, &stage);
  return stage;
}

void select_design(LinkageStage* stage, const problems::LinkageState& design) {
  problems::SearchResult& r = stage->result;
  r.design = design;
  r.evaluation = problems::evaluate_linkage(stage->spec, r.design);
  stage->doc.update(problems::design_to_json(stage->spec, r));
}

void select_ranked_design(LinkageStage* stage, size_t k) { select_design(stage, stage->result.ranked.at(k)); }

}  // namespace synth
