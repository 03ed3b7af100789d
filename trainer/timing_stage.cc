#include "trainer/timing_stage.h"

#include <cmath>
#include <ostream>

#include <nlohmann/json.hpp>

#include "common/input_error.h"
#include "common/number_list.h"
#include "common/option_range.h"
#include "common/outcome.h"
#include "common/read_json.h"
#include "common/units.h"
#include "problems/timing/gear_train.h"
#include "problems/timing/timing_json.h"
#include "trainer/linkage_stage.h"

namespace synth {

using nlohmann::json;

problems::DegreeRange parse_degree_range(const std::string& text, const std::string& option) {
  const std::vector<double> v = parse_number_list(text, ':', 2, option, "A:B with whole numbers");
  if (v[0] != std::floor(v[0]) || v[1] != std::floor(v[1]) || std::abs(v[0]) > 1e6 || std::abs(v[1]) > 1e6) {
    throw InputError(option, text, "expected A:B with whole numbers");
  }
  problems::DegreeRange r;
  r.lo = static_cast<int>(v[0]);
  r.hi = static_cast<int>(v[1]);
  if (r.lo > r.hi) throw InputError(option, text, "needs A <= B");
  r.given = true;
  return r;
}

problems::TimingContext timing_context_from_linkage(const std::string& text, const std::string& origin,
                                                    const std::string& gait_override, std::string* gait_source) {
  return problems::timing_context_from_json(parse_json_text(text, "linkage_file", origin), origin, gait_override, gait_source);
}

TimingFitOptions timing_fit_options(const TimingStageOptions& o) {
  problems::TimingBasis basis;
  if (o.basis == "polynomial") {
    basis = problems::TimingBasis::kPolynomial;
  } else if (o.basis == "fourier") {
    basis = problems::TimingBasis::kFourier;
  } else {
    throw InputError("basis", o.basis, "must be polynomial or fourier");
  }
  if (o.crank_angles != "matched" && o.crank_angles != "design") {
    throw InputError("crank_angles", o.crank_angles, "must be matched or design");
  }
  if (o.continuity < 1 || o.continuity > 3) throw InputError("continuity", std::to_string(o.continuity), "must be 1, 2 or 3");
  for (auto [option, degree] : {std::pair{"degree", o.degree}, std::pair{"follower_degree", o.follower_degree}}) {
    if (degree && *degree < 0) throw InputError(option, std::to_string(*degree), "must be a whole number >= 0");
  }
  TimingFitOptions fit;
  problems::TimingOptions& to = fit.timing;
  to.basis = basis;
  if (!o.degree_range.empty()) to.range = parse_degree_range(o.degree_range, "degree_range");
  to.degree = o.degree;
  to.continuity = o.continuity;
  problems::FollowerOptions& fo = fit.follower;
  fo.basis = basis;
  if (!o.follower_degree_range.empty()) {
    fo.range = parse_degree_range(o.follower_degree_range, "follower_degree_range");
  }
  fo.degree = o.follower_degree;
  fo.continuity = o.continuity;
  fo.p0_slope = require_in_range("p0_slope", o.p0_slope, -100.0, 100.0, "deg/deg");
  fo.pin_start_weight = require_in_range("pin_start_weight", o.pin_start_weight, 0.0, 1e6, "(0: off)");
  return fit;
}

json linkage_record(const json& given) {
  const json& doc = problems::is_design_document(given) ? given.at("linkage") : given;
  return {{"linkage", doc.at("linkage")},
          {"crank_direction", doc.value("crank_direction", "")},
          {"input", doc.at("input")},
          {"targets", doc.at("targets")}};
}

TimingSource timing_source_from_json(const json& given, const std::string& origin, const std::string& gait_override) {
  // A design.json is read for the linkage stage's document inside it.
  const json& doc = problems::is_design_document(given) ? given.at("linkage") : given;
  TimingSource s;
  s.context = problems::timing_context_from_json(doc, origin, gait_override, &s.gait_source);
  s.feasible = doc.value("feasible", true);
  return s;
}

TimingSource timing_source(const LinkageStage& linkage, const std::string& origin) {
  TimingSource s;
  s.context = problems::timing_context(linkage.spec, linkage.result.design, origin);
  s.gait_source = linkage.spec.leg ? linkage.spec.leg->gait_source : "";
  s.feasible = linkage.result.found();
  return s;
}

TimingStage timing_stage(const TimingStageOptions& o, const TimingSource& source, const std::string& origin,
                         std::ostream& err) {
  const TimingFitOptions fit = timing_fit_options(o);
  const problems::TimingOptions& to = fit.timing;
  const problems::FollowerOptions& fo = fit.follower;
  const problems::TimingContext& ctx = source.context;
  if (!o.quiet) err << "synth timing: " << origin << " (gait " << source.gait_source << ")\n";
  // The closest design of a failed synthesis has a timing too; it is computed, with a warning (also under -q).
  if (!source.feasible) {
    err << "synth timing: warning: " << origin << " records feasible: false (the linkage misses a condition of its synthesis; see its violations)\n";
  }
  TimingStage stage;
  problems::TimingMap& map = stage.map;
  if (o.crank_angles == "design" && (ctx.design_theta.empty() || ctx.design_direction == 0)) {
    throw InputError("crank_angles", "design", "the linkage file has no crank_deg per target or no crank_direction");
  }
  stage.outcome = outcome_of([&] {
    map = o.crank_angles == "design"
              ? problems::timing_map_from_angles(ctx.linkage, ctx.targets, ctx.design_theta, ctx.design_direction)
              : problems::timing_map(ctx.linkage, ctx.targets);
  });
  if (!stage.outcome.solved()) return stage;
  stage.outcome = outcome_of([&] {
    stage.timing = problems::fit_timing(ctx, map, to);
    stage.follower = problems::fit_follower(ctx, stage.timing, fo);
  });
  if (!stage.outcome.solved()) return stage;
  stage.gears = problems::gear_options(map.direction);
  json& doc = stage.doc;
  doc["synth_version"] = SYNTH_VERSION;
  doc["input"] = {{"linkage_file", o.linkage_file},
                  {"gait", source.gait_source},
                  {"crank_angles", o.crank_angles},
                  {"basis", o.basis},
                  {"continuity", o.continuity},
                  {"degree_range", o.degree_range.empty() ? "default" : o.degree_range},
                  {"degree", o.degree ? json(*o.degree) : json(nullptr)},
                  {"follower_degree_range", o.follower_degree_range.empty() ? "default" : o.follower_degree_range},
                  {"follower_degree", o.follower_degree ? json(*o.follower_degree) : json(nullptr)},
                  {"p0_slope", o.p0_slope},
                  {"pin_start_weight", o.pin_start_weight}};
  doc["timing"] = problems::timing_to_json(stage.timing, to);
  doc["follower"] = problems::follower_to_json(stage.follower, fo);
  doc["gears"] = problems::gears_to_json(stage.gears);
  stage.handoff = problems::timing_document(ctx, stage.timing, stage.follower);
  return stage;
}

}  // namespace synth
