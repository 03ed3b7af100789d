// The patients file of synth sweep patients: what it accepts and the cases it makes.
#include <gtest/gtest.h>

#include "common/input_error.h"
#include "synth/commands/patients_file.h"

namespace synth {
namespace {

TEST(PatientsFile, HeightsTakeWintersLegInTheFilesOrder) {
  const std::vector<DesignCase> c = parse_patients_csv("\xEF\xBB\xBFid,height_m\r\n# ward 3\r\n\r\nbed-2 , 1.62\r\nbed-1,+1.9\r\n", "p.csv");
  ASSERT_EQ(c.size(), 2u);
  EXPECT_EQ(c[0].id, "bed-2");
  EXPECT_EQ(c[1].id, "bed-1");
  EXPECT_FALSE(c[0].measured);
  EXPECT_DOUBLE_EQ(c[0].height, 1.62);
  EXPECT_DOUBLE_EQ(c[0].thigh, 0.245 * 1.62);
  EXPECT_DOUBLE_EQ(c[1].shank, 0.246 * 1.9);
  EXPECT_EQ(c[0].height_origin, "p.csv:4");  // a failure of this patient's design names its line
  EXPECT_EQ(c[1].height_origin, "p.csv:5");
}

TEST(PatientsFile, MeasuredLegsLabelTheRowWithTheirHeight) {
  const std::vector<DesignCase> c = parse_patients_csv("shank_m,id,thigh_m\n0.44,A,0.41\n", "p.csv");
  ASSERT_EQ(c.size(), 1u);
  EXPECT_TRUE(c[0].measured);
  EXPECT_DOUBLE_EQ(c[0].thigh, 0.41);
  EXPECT_DOUBLE_EQ(c[0].shank, 0.44);
  EXPECT_NEAR(c[0].height, 0.85 / 0.491, 1e-12);
  EXPECT_EQ(c[0].thigh_origin, "p.csv:2");
}

TEST(PatientsFile, RefusesNamingLineColumnAndValue) {
  const auto message = [](const std::string& text) {
    try {
      parse_patients_csv(text, "p.csv");
    } catch (const InputError& e) {
      return std::string(e.what());
    }
    return std::string("accepted");
  };
  EXPECT_EQ(message("id,height_m\nA,1.7\nB,2.6\n"), "p.csv:3 column height_m = 2.6: must be between 0.5 and 2.5 m");
  EXPECT_EQ(message("id,thigh_m,shank_m\nA,0.05,0.4\n"), "p.csv:2 column thigh_m = 0.05: must be between 0.1 and 1.0 m");
  EXPECT_EQ(message("id,height_m\nA,inf\n"), "p.csv:2 column height_m = inf: must be a finite number");
  EXPECT_EQ(message("id,height_m\nA,1.7\nA,1.8\n"), "p.csv:3 column id = A: repeats the id of line 2: each id once");
  EXPECT_EQ(message("id,height_m,shank_m\nA,1.7,0.4\n"),
            "p.csv: header = shank_m: mixes height_m with measured legs: expected id and height_m, or id, thigh_m and shank_m");
  EXPECT_EQ(message("id,height_m\nA\x01,1.7\n"), "p.csv:2 column id = byte 1: control characters are not allowed in an id");
  EXPECT_EQ(message("id,height_m\n" + std::string(65, 'x') + ",1.7\n").substr(0, 30), "p.csv:2 column id = xxxxxxxxxx");
  std::string many = "id,height_m\n";
  for (int i = 0; i < kMaxPatients; ++i) many += "P" + std::to_string(i) + ",1.7\n";
  EXPECT_EQ(parse_patients_csv(many, "p.csv").size(), static_cast<size_t>(kMaxPatients));
  EXPECT_EQ(message(many + "Q,1.7\n"), "p.csv:10002: more than 10000 patients: split the file");
}

}  // namespace
}  // namespace synth
