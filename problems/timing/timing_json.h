#pragma once
// JSON form of the timing stage (fields documented in docs/stages.md).
#include <nlohmann/json.hpp>

#include "geometry/function_basis.h"
#include "problems/timing/follower_profile.h"
#include "problems/timing/gear_train.h"
#include "problems/linkage/path_synthesis_problem.h"
#include "problems/timing/timing_function.h"

namespace synth::problems {

// {"basis", "degree", "domain_deg": [x0, x1], "slope", "coefficients"}.
nlohmann::json function_to_json(const geometry::FittedFunction& f);
// Inverse of function_to_json; throws synth::InputError naming the field.
geometry::FittedFunction function_from_json(const nlohmann::json& j, const std::string& where);

// A `synth design` document holds each stage's document under its own key
// (linkage, timing, cam): the entry points that read one stage's output
// (the timing stage, timing_document_from_json) take it from there too.
bool is_design_document(const nlohmann::json& doc);

// Everything the timing stage needs from a `synth linkage` document (or the
// `source_linkage` copy of it in a timing document): linkage (a crank-rocker),
// leg, targets (checked against the gait table) and normative means. Throws
// InputError naming `origin` and the field.
TimingContext timing_context_from_json(const nlohmann::json& doc, const std::string& origin,
                                       const std::string& gait_override, std::string* gait_source);
// The same context of a design handed over directly (the pipeline): what
// timing_context_from_json reads from its document, bit for bit (the
// linkage and crank angles as recorded). Throws InputError if the design
// is not a crank-rocker or was made for points rather than a gait, naming
// `origin` as timing_context_from_json names the document.
TimingContext timing_context(const SynthesisSpec& spec, const LinkageState& design, const std::string& origin);

// What later stages read back from a `synth timing` document.
struct TimingDocument {
  TimingContext context;              // from its source_linkage
  int direction = 1;                  // crank: +1 CCW, -1 CW
  double theta_ref = 0;               // rad
  std::vector<double> map_theta;      // rad: the timing map's crank angle per distinct target
  geometry::FittedFunction timing;    // y(x), deg
  geometry::FittedFunction follower;  // P(x_c), deg (the refit)
  double shift_deg = 0, rotation_deg = 0;
};
// The cam profile of a timing document.
CamProfile cam_profile(const TimingDocument& t, CamProfile::Source source);
TimingDocument timing_document_from_json(const nlohmann::json& doc, const std::string& origin);
// The same of a timing handed over directly: what timing_document_from_json
// reads from the document timing_to_json and follower_to_json write, bit for bit.
TimingDocument timing_document(const TimingContext& ctx, const TimingResult& timing, const FollowerResult& follower);

nlohmann::json timing_to_json(const TimingResult& t, const TimingOptions& o);
nlohmann::json follower_to_json(const FollowerResult& f, const FollowerOptions& o);
nlohmann::json gears_to_json(const std::vector<GearOption>& gears);
// A whole-tooth train: module, placement, each gear and each mesh (docs/stages.md).
nlohmann::json gear_train_to_json(const GearTrain& t);

}  // namespace synth::problems
