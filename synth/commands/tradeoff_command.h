#pragma once
// `synth tradeoff`: whole designs over a grid of pressure-angle limits and
// cam size bounds (each cell one `synth design` with those bounds), the
// front they make (J non-increasing as any bound loosens: a cell uses the
// best design of any cell that also meets its bounds), the designs no other
// beats in J, pressure angle and cam size, and the published designs held
// against them. Shardable; `synth tradeoff merge` joins the shards.
#include <iosfwd>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include <nlohmann/json.hpp>

#include "synth/commands/design_command.h"
#include "synth/io/shard.h"

namespace synth {

struct TradeoffOptions {
  DesignShortcuts patient;
  std::string config_file;
  std::vector<std::string> settings;
  std::string alphas = "35,40,45,50,55,60";  // deg
  std::string size_bounds = "0.291/0.086,0.5";  // PIVOT[/BASE] m; no BASE: PIVOT * 0.086 / 0.291
  int jobs = 1;
  std::string shard = "1/1";
  std::string output_file, csv_file, report_file;
  bool json_stdout = false;
  bool quiet = false;
};

int run_tradeoff(const TradeoffOptions& o, std::ostream& out, std::ostream& err);

using TradeoffMergeOptions = MergeOptions;

int run_tradeoff_merge(const TradeoffMergeOptions& o, std::ostream& out, std::ostream& err);

// A cell row's columns, in order (CSV header and JSON keys).
const std::vector<std::string>& tradeoff_columns();

// The shard documents (file name, parsed JSON) as one grid: the cells of
// every shard, checked, each cell of the grid exactly once; InputError
// naming file: field otherwise. Returns the whole grid's document (no front yet).
nlohmann::json merge_tradeoff_shards(const std::vector<std::pair<std::string, nlohmann::json>>& files);

// A whole grid's document with its front, each cell's non-dominated mark
// and the published designs held against it.
nlohmann::json with_tradeoff_front(nlohmann::json doc);

}  // namespace synth
