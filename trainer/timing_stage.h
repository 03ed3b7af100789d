#pragma once
// The timing stage: from a linkage, the crank's timing function, the
// follower compensation profile and the gear train, and the stage's document.
#include <iosfwd>
#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "common/outcome.h"
#include "problems/timing/follower_profile.h"
#include "problems/timing/gear_train.h"
#include "problems/timing/timing_function.h"
#include "problems/timing/timing_json.h"
#include "problems/timing/timing_map.h"

namespace synth {

struct TimingStageOptions {
  std::string linkage_file;  // recorded in the document's input (empty: handed over by the pipeline)
  std::string gait_file;  // overrides the one recorded in the linkage file
  std::optional<int> degree, follower_degree;
  std::string degree_range, follower_degree_range;  // "A:B"; empty: 5:20, raised to the lowest degree allowed
  int continuity = 1;
  // matched: closest points in order on the coupler curve (§3.3);
  // design: the crank angles the linkage was synthesized with (they carry
  // its band and lag conditions).
  std::string crank_angles = "matched";
  std::string basis = "polynomial";
  double p0_slope = 0.0;
  double pin_start_weight = 0.0;
  bool quiet = false;  // no progress on the error stream
};

// The fit options of the stage, every value checked (throws InputError
// naming the option): nothing here needs the linkage.
struct TimingFitOptions {
  problems::TimingOptions timing;
  problems::FollowerOptions follower;
};
TimingFitOptions timing_fit_options(const TimingStageOptions& o);

// "A:B" -> range; throws InputError naming `option`.
problems::DegreeRange parse_degree_range(const std::string& text, const std::string& option);

// Everything the timing stage needs from a `synth linkage` document:
// linkage, leg, targets (checked against the gait table) and normative means.
// Throws InputError naming the file and field.
problems::TimingContext timing_context_from_linkage(const std::string& linkage_text, const std::string& origin,
                                                    const std::string& gait_override, std::string* gait_source);

// What the timing stage takes from its linkage.
struct TimingSource {
  problems::TimingContext context;
  std::string gait_source;  // the gait table's name
  bool feasible = true;     // the linkage met every condition of its synthesis
};
// From a `synth linkage` document or a design.json (`origin` names it in
// errors); `gait_override` replaces the gait file it records.
TimingSource timing_source_from_json(const nlohmann::json& doc, const std::string& origin, const std::string& gait_override);
// From the linkage stage itself: the same as from its document (`origin`
// names it in errors).
struct LinkageStage;
TimingSource timing_source(const LinkageStage& linkage, const std::string& origin);

// What a timing document records of its linkage's document (source_linkage;
// of a design.json, its linkage stage's).
nlohmann::json linkage_record(const nlohmann::json& linkage_doc);

// The timing stage on its linkage (`origin` names it in messages); its
// document's source_linkage is the caller's to record (linkage_record).
// Infeasible (the rest unset) when the linkage does not close at a target's
// crank angle, no ordered match exists, or no fit succeeds.
struct TimingStage {
  Outcome outcome;
  nlohmann::json doc;
  problems::TimingMap map;
  problems::TimingResult timing;
  problems::FollowerResult follower;
  std::vector<problems::GearOption> gears;
  // What the cam stage takes: what it reads from the stage's document (its
  // own context where a gait_file override replaced the linkage's).
  problems::TimingDocument handoff;
};
TimingStage timing_stage(const TimingStageOptions& o, const TimingSource& source, const std::string& origin,
                         std::ostream& err);

}  // namespace synth
