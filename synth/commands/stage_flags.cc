#include "synth/commands/stage_flags.h"

#include <map>
#include <utility>

namespace synth {
namespace {

using FlagTable = std::map<std::pair<std::string, std::string>, std::string>;  // (section, key) -> flag

const FlagTable& flags() {
  static const FlagTable t = {
      {{"linkage", "height_m"}, "--height"},
      {{"linkage", "thigh_m"}, "--thigh"},
      {{"linkage", "shank_m"}, "--shank"},
      {{"linkage", "gait_file"}, "--gait"},
      {{"linkage", "points_file"}, "--points"},
      {{"linkage", "open_path"}, "--open"},
      {{"linkage", "seed"}, "--seed"},
      {{"linkage", "starts"}, "--starts"},
      {{"linkage", "refine"}, "--refine"},
      {{"linkage", "min_transmission_deg"}, "--min-transmission"},
      {{"linkage", "band_sd"}, "--band-sd"},
      {{"linkage", "knee_margin_deg"}, "--knee-margin"},
      {{"linkage", "reach_margin_m"}, "--reach-margin"},
      {{"linkage", "pivot_region"}, "--pivot-region"},
      {{"linkage", "max_lag_range_deg"}, "--max-lag-range"},
      {{"linkage", "max_size_m"}, "--max-size"},
      {{"linkage", "objective"}, "--objective"},
      {{"linkage", "backend"}, "--backend"},
      {{"timing", "linkage_file"}, "--linkage"},
      {{"timing", "gait_file"}, "--gait"},
      {{"timing", "crank_angles"}, "--crank-angles"},
      {{"timing", "degree"}, "--degree"},
      {{"timing", "degree_range"}, "--degree-range"},
      {{"timing", "follower_degree"}, "--follower-degree"},
      {{"timing", "follower_degree_range"}, "--follower-degree-range"},
      {{"timing", "continuity"}, "--continuity"},
      {{"timing", "basis"}, "--basis"},
      {{"timing", "p0_slope"}, "--p0-slope"},
      {{"timing", "pin_start_weight"}, "--pin-start-weight"},
      {{"cam", "timing_file"}, "--timing"},
      {{"cam", "alpha_max_deg"}, "--alpha-max"},
      {{"cam", "max_pivot_distance_m"}, "--max-pivot-distance"},
      {{"cam", "direction"}, "--direction"},
      {{"cam", "follower_length_m"}, "--follower-length"},
      {{"cam", "roller_ratio"}, "--roller-ratio"},
      {{"cam", "objective"}, "--objective"},
      {{"cam", "profile"}, "--profile"},
      {{"cam", "allow_undercut"}, "--allow-undercut"},
      {{"cam", "min_pitch_radius_ratio"}, "--min-pitch-radius-ratio"},
      {{"cam", "shaft_radius_m"}, "--shaft-radius"},
      {{"cam", "gear_module_mm"}, "--gear-module"},
      {{"cam", "samples"}, "--samples"},
      {{"cam", "cross_check"}, "--no-cross-check"},
  };
  return t;
}

}  // namespace

InputError named_as_flag(const InputError& e, const std::string& section) {
  const auto flag = [&](const std::string& key) {
    const auto f = flags().find({section, key});
    return f == flags().end() ? std::string() : f->second;
  };
  const std::string field = flag(e.field());
  return InputError(field.empty() ? e.field() : field, e.value(), with_keys_named(e.why(), flag));
}

}  // namespace synth
