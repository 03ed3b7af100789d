#pragma once
// `synth design`: patient to complete trainer design. Runs the linkage,
// timing (with follower profile and gears), cam and simulation stages,
// checks each before the next, and writes DIR/design.json with every
// stage's document, the configuration and the version, so the design can
// be reproduced from its file alone.
#include <iosfwd>
#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "synth/cam_command.h"
#include "synth/linkage_command.h"
#include "synth/timing_command.h"

namespace synth {

// Every option of every stage (file paths and output flags excluded).
struct DesignConfig {
  DesignConfig();  // the design defaults (see design_command.cc), over each stage's own
  LinkageCommandOptions linkage;
  TimingCommandOptions timing;
  CamCommandOptions cam;
};

nlohmann::json config_to_json(const DesignConfig& c);
// Overlays the fields present in j (unknown fields are an InputError naming them).
void apply_config_json(const nlohmann::json& j, const std::string& origin, DesignConfig* c);
// "section.key=value": the value is parsed as JSON, or taken as a string.
void apply_config_setting(const std::string& setting, DesignConfig* c);
// A config file (if given) and then the settings, over `c`.
void load_design_config(const std::string& config_file, const std::vector<std::string>& settings, DesignConfig* c);

struct DesignCommandOptions {
  std::string config_file;
  std::vector<std::string> settings;  // --set, applied after the config file
  bool print_config = false;
  std::string output_dir = "design";
  bool json_stdout = false;
  bool quiet = false;
};

struct DesignCheck {
  std::string stage, check;
  double value = 0, bound = 0;
  bool pass = true;
};

// One run of the pipeline: every stage, checked in order. Throws
// InfeasibleError naming the stage (and the check and bound) that failed.
struct DesignRun {
  LinkageStage linkage;
  TimingStage timing;
  CamStage cam;
  std::vector<DesignCheck> checks;
};
DesignRun run_pipeline(const DesignConfig& config, std::ostream& err);

// Patient shortcuts of the command line (turned into --set lines).
struct DesignShortcuts {
  std::optional<double> height, thigh, shank;
  std::string gait;
};
// The --set lines of the shortcuts given (applied after the config file, before explicit --set).
std::vector<std::string> shortcut_settings(const DesignShortcuts& s);

// Exit status: 0 design written; 3 a stage or check failed (nothing written).
int run_design(const DesignCommandOptions& o, std::ostream& out, std::ostream& err);

}  // namespace synth
