#include "problems/gait/gait_data.h"

#include <gtest/gtest.h>

#include "common/input_error.h"

namespace synth::problems {
namespace {

TEST(GaitData, EmbeddedTableIsTheDissertationsAppendixA) {
  const GaitTable t = default_gait_table();
  ASSERT_EQ(t.samples(), 51u);
  ASSERT_TRUE(t.has_ankle);
  EXPECT_DOUBLE_EQ(t.hip.mean_deg[0], 25.264);   // Table A.1, sample 1
  EXPECT_DOUBLE_EQ(t.hip.sd_deg[50], 7.94);      // sample 51
  EXPECT_DOUBLE_EQ(t.knee.mean_deg[21], 2.032);  // Table A.2, sample 22 (fullest extension)
  EXPECT_DOUBLE_EQ(t.knee.sd_deg[37], 5.384);    // sample 38
  EXPECT_DOUBLE_EQ(t.ankle.mean_deg[33], -10.11);
  EXPECT_FALSE(t.closed);
}

TEST(GaitData, CloseCycleSetsLastEqualToFirstAndRecordsIt) {
  GaitTable t = default_gait_table();
  close_cycle(&t);
  EXPECT_TRUE(t.closed);
  EXPECT_DOUBLE_EQ(t.replaced_hip_deg, 26.632);
  EXPECT_DOUBLE_EQ(t.replaced_knee_deg, 4.722);
  EXPECT_DOUBLE_EQ(t.hip.mean_deg[50], t.hip.mean_deg[0]);
  EXPECT_DOUBLE_EQ(t.knee.sd_deg[50], t.knee.sd_deg[0]);
}

std::string json_table(const std::string& hip_mean, const std::string& hip_sd = "") {
  const std::string sd = hip_sd.empty() ? "[1,1,1,1,1,1,1,1]" : hip_sd;
  return R"({"hip_flexion_deg": {"mean": )" + hip_mean + R"(, "sd": )" + sd +
         R"(}, "knee_flexion_deg": {"mean": [5,10,20,40,60,40,20,5], "sd": [1,1,1,1,1,1,1,1]}})";
}

void expect_error(const std::string& text, const std::string& needle, bool csv = false) {
  try {
    if (csv) parse_gait_csv(text, "t.csv"); else parse_gait_json(text, "t.json");
    FAIL() << "no error for: " << text;
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find(needle), std::string::npos) << e.what();
  }
}

TEST(GaitData, JsonValidationNamesTheField) {
  EXPECT_NO_THROW(parse_gait_json(json_table("[20,15,10,0,-10,0,10,20]"), "t.json"));
  expect_error(json_table("[20,15,10,0,-10,0,10]"), "hip_flexion_deg.sd");
  expect_error(json_table("[20,15,10,0,-10,0,10,20]", "[1,1,1,-1,1,1,1,1]"), "hip_flexion_deg.sd[3] = -1");
  expect_error(json_table("[20,15,10,0,-10,0,10,\"x\"]"), "hip_flexion_deg.mean[7]");
  expect_error(json_table("[20,15,10,0,-10,0,10,400]"), "plausible range");
  expect_error(json_table("[20,15,10,0,-10,0,10]", "[1,1,1,1,1,1,1]"), "knee_flexion_deg.mean");
  expect_error(R"({"hip_flexion_deg": {"mean": [1,2,3,4,5,6,7], "sd": [1,1,1,1,1,1,1]},
                  "knee_flexion_deg": {"mean": [1,2,3,4,5,6,7], "sd": [1,1,1,1,1,1,1]}})", "at least 8 samples");
  expect_error("{\"hip_flexion_deg\": ", "not valid JSON");
  expect_error(R"({"hip_flexion_deg": {"mean": [1]}})", "hip_flexion_deg.sd");
}

TEST(GaitData, CsvWithHeaderAndLineNumbers) {
  std::string csv = "hip_mean_deg,hip_sd_deg,knee_mean_deg,knee_sd_deg\n";
  for (int i = 0; i < 8; ++i) csv += std::to_string(20 - 5 * i) + ",3," + std::to_string(5 + 7 * i) + ",4\n";
  const GaitTable t = parse_gait_csv(csv, "t.csv");
  EXPECT_EQ(t.samples(), 8u);
  EXPECT_FALSE(t.has_ankle);
  expect_error("hip,knee\n1,2\n", "header", true);
  expect_error(csv + "1,2,abc,4\n", "t.csv:10 column knee_mean_deg", true);
  expect_error(csv + "1,2,3\n", "t.csv:10", true);
  expect_error(csv + "nan,2,3,4\n", "t.csv:10 column hip_mean_deg", true);
}

}  // namespace
}  // namespace synth::problems
