#pragma once
// `synth design`: patient to complete trainer design. Runs the linkage,
// timing (with follower profile and gears), cam and simulation stages,
// checks each before the next, and writes DIR/design.json with every
// stage's document, the configuration and the version, so the design can
// be reproduced from its file alone.
#include <iosfwd>
#include <map>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include <nlohmann/json.hpp>

#include "common/input_error.h"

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
  // Where each value that is not a default came from, by "section.key": a
  // configuration file's name, "--set", or a patient shortcut's flag.
  std::map<std::string, std::string> origin;
};

nlohmann::json config_to_json(const DesignConfig& c);
// Overlays the fields present in j (unknown fields are an InputError naming them).
void apply_config_json(const nlohmann::json& j, const std::string& origin, DesignConfig* c);
// "section.key=value": the value is parsed as JSON, or taken as a string;
// `origin` names it in errors and in DesignConfig::origin.
void apply_config_setting(const std::string& setting, DesignConfig* c, const std::string& origin = "--set");
// A config file (if given), the patient shortcuts (flag, setting) and then the settings, over `c`.
void load_design_config(const std::string& config_file, const std::vector<std::string>& settings, DesignConfig* c,
                        const std::vector<std::pair<std::string, std::string>>& shortcuts = {});
// An error about an option of one stage (`section`: linkage, timing, cam),
// named as the stage's flag or as "section.key", renamed to where the value
// came from: "FILE: section.key", "--set: section.key", the shortcut's flag,
// or "section.key" for a default. Any other error as it is.
InputError named_by_origin(const InputError& e, const std::string& section, const DesignConfig& c);

// Every stage's options and the design's own bounds, checked before any
// stage runs: InputError named by origin (see named_by_origin).
void validate_design_config(const DesignConfig& c);

// An error of a stage's library code, which names its option by key
// ("degree"), renamed to the stage command's flag ("--degree"); any other as it is.
InputError named_as_flag(const InputError& e, const std::string& section);

struct DesignCommandOptions {
  std::string config_file;
  std::vector<std::pair<std::string, std::string>> shortcuts;  // (flag, setting): --height and the like
  std::vector<std::string> settings;  // --set, applied after the config file and the shortcuts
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
// The checks as design.json lists them ({stage, check, value, bound, pass}).
nlohmann::json checks_json(const std::vector<DesignCheck>& checks);

// One run of the pipeline: every stage, checked in order. Throws
// InfeasibleError naming the stage (and the check and bound) that failed.
struct DesignRun {
  LinkageStage linkage;
  TimingStage timing;
  CamStage cam;
  std::vector<DesignCheck> checks;
};
DesignRun run_pipeline(const DesignConfig& config, std::ostream& err);
// The linkage stage's options of a configuration (with its cam when cam-aware).
LinkageCommandOptions design_linkage_options(const DesignConfig& config);
// The stages after the linkage (timing, cam, simulation) on run->linkage and
// every check of the pipeline (run->checks, from the linkage's own); throws
// InfeasibleError at the first check missed, the checks so far recorded.
// With `machine_cam`, that cam is the design's (not designed again): the
// timing's follower profile must be the one it was made for (check
// profile_difference_deg), and it is simulated with this linkage.
void judge_design(const DesignConfig& config, DesignRun* run, std::ostream& err, const CamStage* machine_cam = nullptr);
// The pipeline from the linkage stage's checks on, judging `linkage`'s
// design (run_pipeline does this for the search's ranked designs in turn).
DesignRun run_pipeline_from_linkage(const DesignConfig& config, LinkageStage linkage, std::ostream& err);

// Patient shortcuts of the command line (turned into --set lines).
struct DesignShortcuts {
  std::optional<double> height, thigh, shank;
  std::string gait;
};
// The (flag, --set line) of each shortcut given (applied after the config file, before explicit --set).
std::vector<std::pair<std::string, std::string>> shortcut_settings(const DesignShortcuts& s);

// Exit status: 0 design written; 3 a stage or check failed (nothing written).
int run_design(const DesignCommandOptions& o, std::ostream& out, std::ostream& err);

}  // namespace synth
