#include "synth/commands/design_command.h"

#include <filesystem>
#include <fstream>
#include <set>
#include <sstream>

#include <gtest/gtest.h>

#include "common/input_error.h"
#include "common/read_file.h"
#include "synth/commands/stage_flags.h"

namespace synth {
namespace {

TEST(DesignConfig, RoundTripsThroughJson) {
  DesignConfig a;
  a.linkage.height_m = 1.6;
  a.timing.degree = 9;
  a.cam.alpha_max_deg = 55;
  a.cam.direction = "ccw";
  a.linkage.objective = problems::Objective::kJoints;
  const nlohmann::json j = config_to_json(a);
  DesignConfig b;
  apply_config_json(j, "test", &b);
  EXPECT_EQ(config_to_json(b), j);
  EXPECT_EQ(*b.linkage.height_m, 1.6);
  EXPECT_EQ(*b.timing.degree, 9);
}

TEST(DesignConfig, SettingsAndErrorsNameTheField) {
  DesignConfig c;
  apply_config_setting("cam.alpha_max_deg=57.5", &c, "--set");
  apply_config_setting("cam.direction=ccw", &c, "--set");  // a bare word is a string
  apply_config_setting("linkage.height_m=null", &c, "--set");
  EXPECT_EQ(c.cam.alpha_max_deg, 57.5);
  EXPECT_EQ(c.cam.direction, "ccw");
  EXPECT_FALSE(c.linkage.height_m.has_value());
  auto field_of = [&](const std::string& s) {
    try {
      apply_config_setting(s, &c, "--set");
    } catch (const InputError& e) {
      return e.field();
    }
    return std::string("no error");
  };
  EXPECT_EQ(field_of("cam.alpha=1"), "--set: cam.alpha");
  EXPECT_EQ(field_of("pump.rate=1"), "--set: pump");
  EXPECT_EQ(field_of("linkage.starts=\"many\""), "--set: linkage.starts");
  EXPECT_EQ(field_of("nodot=1"), "--set");
}

// Every option of the configuration that a stage command has a flag for is
// renamed to it: a key renamed in one table and not the other fails here.
TEST(DesignConfig, EveryStageOptionHasItsCommandsFlag) {
  const std::set<std::string> design_only = {"linkage.cam_aware", "linkage.cam_harmonics", "cam.max_base_radius_m",
                                             "cam.min_shaft_clearance_m", "tolerance.length_m", "tolerance.machines",
                                             "tolerance.seed", "tolerance.hip_box_m", "tolerance.enforce"};
  int flagged = 0;
  const nlohmann::json config = config_to_json(DesignConfig{});
  for (const auto& [section, fields] : config.items()) {
    for (const auto& [key, value] : fields.items()) {
      const std::string named = named_as_flag(InputError(key, "", "test"), section).field();
      // The dynamics stage has no stage command of flags: synth dynamics takes --set dynamics.KEY.
      if (design_only.count(section + "." + key) || section == "dynamics") {
        EXPECT_EQ(named, key) << section << "." << key;
      } else {
        EXPECT_EQ(named.rfind("--", 0), 0u) << section << "." << key << " has no flag";
        ++flagged;
      }
    }
  }
  EXPECT_EQ(flagged, 16 + 9 + 13);  // linkage, timing, cam: every option but the design-only ones
}

// A stage names its option by key; the stage command renames it to its
// flag, the design to where the value came from.
TEST(DesignConfig, StageErrorsNameTheKeyTheCommandsTheFlagOrOrigin) {
  const auto error_of = [](const auto& body) {
    try {
      body();
    } catch (const InputError& e) {
      return e;
    }
    return InputError("no error", "", "");
  };
  CamStageOptions cam;
  cam.samples = 5;
  const InputError e = error_of([&] { cam_options_spec(cam); });
  EXPECT_EQ(e.field(), "samples");
  EXPECT_EQ(named_as_flag(e, "cam").field(), "--samples");
  EXPECT_EQ(named_as_flag(e, "timing").field(), "samples");  // not a timing option
  DesignConfig c;
  EXPECT_EQ(named_by_origin(e, "cam", c).field(), "cam.samples");
  apply_config_setting("cam.samples=5", &c, "--set");
  EXPECT_EQ(named_by_origin(e, "cam", c).field(), "--set: cam.samples");
  apply_config_json(nlohmann::json{{"cam", {{"samples", 5}}}}, "design.json", &c);
  EXPECT_EQ(named_by_origin(e, "cam", c).field(), "design.json: cam.samples");
  LinkageStageOptions linkage;
  linkage.starts = 0;
  const InputError l = error_of([&] { linkage_spec(linkage, nullptr); });
  EXPECT_EQ(l.field(), "starts");
  EXPECT_EQ(named_as_flag(l, "linkage").field(), "--starts");
  // The options a reason refers to are renamed with it.
  linkage.starts = 10;
  linkage.height_m = 1.7;
  linkage.thigh_m = 0.4;
  const InputError both = error_of([&] { linkage_spec(linkage, nullptr); });
  EXPECT_EQ(std::string(both.what()), "height_m = 1.7: give either `height_m` or `thigh_m` and `shank_m`");
  EXPECT_EQ(std::string(named_as_flag(both, "linkage").what()), "--height = 1.7: give either --height or --thigh and --shank");
  DesignConfig shortcut;
  apply_config_setting("linkage.height_m=1.7", &shortcut, "--height");
  EXPECT_EQ(std::string(named_by_origin(both, "linkage", shortcut).what()),
            "--height = 1.7: give either --height or linkage.thigh_m and linkage.shank_m");
  // Validation of the whole configuration names the origin before any stage runs.
  DesignConfig bad;
  apply_config_setting("timing.basis=\"spline\"", &bad, "--set");
  EXPECT_EQ(error_of([&] { validate_design_config(bad); }).field(), "--set: timing.basis");
}

TEST(Design, WholePipelinePassesAndReproducesFromItsConfig) {
  const std::string dir = ::testing::TempDir() + "/synth_design_test";
  std::filesystem::remove_all(dir);
  DesignCommandOptions o;
  o.output_dir = dir;
  o.quiet = true;
  o.settings = {"linkage.starts=40", "linkage.refine=2", "cam.samples=1800"};
  std::ostringstream out, err;
  ASSERT_EQ(run_design(o, out, err), 0) << err.str();
  const nlohmann::json doc = nlohmann::json::parse(read_text_file(dir + "/design.json", "test"));
  EXPECT_TRUE(doc.at("passed").get<bool>());
  // Every enforced check passed; the tolerance's worst case is reported (and fails at +-0.5 mm).
  for (const auto& c : doc.at("checks")) EXPECT_TRUE(c.at("pass").get<bool>() || !c.at("enforced").get<bool>()) << c.dump();
  for (const char* key : {"linkage", "timing", "cam", "config", "synth_version"}) EXPECT_TRUE(doc.contains(key)) << key;
  EXPECT_TRUE(std::filesystem::exists(dir + "/cam.dxf"));
  // The config in the file alone reproduces the design.
  const std::string config = dir + "/config.json";
  {
    std::ofstream f(config);
    f << doc.at("config").dump();
  }
  DesignCommandOptions again;
  again.config_file = config;
  again.output_dir = dir + "/again";
  again.quiet = true;
  ASSERT_EQ(run_design(again, out, err), 0);
  const nlohmann::json doc2 = nlohmann::json::parse(read_text_file(dir + "/again/design.json", "test"));
  EXPECT_EQ(doc2.at("linkage"), doc.at("linkage"));
  EXPECT_EQ(doc2.at("cam"), doc.at("cam"));
  std::filesystem::remove_all(dir);
}

}  // namespace
}  // namespace synth
