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

#include "trainer/design_config.h"
#include "trainer/pipeline.h"

namespace synth {

// A config file (if given), the patient shortcuts (flag, setting) and then the settings, over `c`.
void load_design_config(const std::string& config_file, const std::vector<std::string>& settings, DesignConfig* c,
                        const std::vector<std::pair<std::string, std::string>>& shortcuts = {});

struct DesignCommandOptions {
  std::string config_file;
  std::vector<std::pair<std::string, std::string>> shortcuts;  // (flag, setting): --height and the like
  std::vector<std::string> settings;  // --set, applied after the config file and the shortcuts
  bool print_config = false;
  std::string output_dir = "design";
  bool json_stdout = false;
  bool quiet = false;
};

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
