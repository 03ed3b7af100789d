// The pipeline hands each stage the previous stage's result as values; the
// stage commands read the same result back from its document. Both paths
// must give the same numbers, bit for bit, or a design would not be
// reproducible from its own file.
#include <sstream>

#include <gtest/gtest.h>

#include "problems/timing/timing_json.h"
#include "synth/commands/design_command.h"

namespace synth {
namespace {

using nlohmann::json;

// The document as a file holds it: written, then read.
json through_file(const json& doc) { return json::parse(doc.dump(1)); }

void expect_same_context(const problems::TimingContext& a, const problems::TimingContext& b) {
  EXPECT_EQ(a.linkage.p, b.linkage.p);
  EXPECT_EQ(a.linkage.branch, b.linkage.branch);
  EXPECT_EQ(a.leg.thigh, b.leg.thigh);
  EXPECT_EQ(a.leg.shank, b.leg.shank);
  ASSERT_EQ(a.targets.size(), b.targets.size());
  for (size_t i = 0; i < a.targets.size(); ++i) {
    EXPECT_EQ(a.targets[i].x, b.targets[i].x) << i;
    EXPECT_EQ(a.targets[i].y, b.targets[i].y) << i;
  }
  EXPECT_EQ(a.hip_mean, b.hip_mean);
  EXPECT_EQ(a.knee_mean, b.knee_mean);
  EXPECT_EQ(a.hip_sd, b.hip_sd);
  EXPECT_EQ(a.knee_sd, b.knee_sd);
  EXPECT_EQ(a.design_theta, b.design_theta);
  EXPECT_EQ(a.design_direction, b.design_direction);
}

void expect_same_function(const geometry::FittedFunction& a, const geometry::FittedFunction& b) {
  EXPECT_EQ(a.basis.kind(), b.basis.kind());
  EXPECT_EQ(a.basis.degree(), b.basis.degree());
  EXPECT_EQ(a.basis.x0(), b.basis.x0());
  EXPECT_EQ(a.basis.x1(), b.basis.x1());
  EXPECT_EQ(a.slope, b.slope);
  EXPECT_EQ(a.coefficients, b.coefficients);
}

class StageHandoff : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    config_ = new DesignConfig;
    for (const char* s : {"linkage.starts=40", "linkage.refine=2", "cam.samples=1800"}) apply_config_setting(s, config_, "--set");
    config_->linkage.quiet = config_->timing.quiet = config_->cam.quiet = true;
    std::ostringstream err;
    run_ = new DesignRun(run_pipeline(*config_, err));
  }
  static void TearDownTestSuite() {
    delete run_;
    delete config_;
  }
  static DesignConfig* config_;
  static DesignRun* run_;
};
DesignConfig* StageHandoff::config_ = nullptr;
DesignRun* StageHandoff::run_ = nullptr;

TEST_F(StageHandoff, TheTimingStageGetsFromTheLinkageWhatItsDocumentHolds) {
  const TimingSource direct = timing_source(run_->linkage, "linkage stage");
  const TimingSource read = timing_source_from_json(through_file(run_->linkage.doc), "linkage.json", "");
  expect_same_context(direct.context, read.context);
  EXPECT_EQ(direct.gait_source, read.gait_source);
  EXPECT_EQ(direct.feasible, read.feasible);
  // The recorded linkage is the designed one to within the document's rounding.
  for (size_t k = 0; k < direct.context.linkage.p.size(); ++k) {
    EXPECT_NEAR(direct.context.linkage.p[k], run_->linkage.result.design.linkage.p[k], 1e-11) << k;
  }
}

TEST_F(StageHandoff, TheCamStageGetsFromTheTimingWhatItsDocumentHolds) {
  const problems::TimingDocument& direct = run_->timing.handoff;
  const problems::TimingDocument read = problems::timing_document_from_json(through_file(run_->timing.doc), "timing.json");
  expect_same_context(direct.context, read.context);
  EXPECT_EQ(direct.direction, read.direction);
  EXPECT_EQ(direct.theta_ref, read.theta_ref);
  EXPECT_EQ(direct.map_theta, read.map_theta);
  expect_same_function(direct.timing, read.timing);
  expect_same_function(direct.follower, read.follower);
  EXPECT_EQ(direct.shift_deg, read.shift_deg);
  EXPECT_EQ(direct.rotation_deg, read.rotation_deg);
}

TEST_F(StageHandoff, TheStageCommandsOnTheDesignsFilesRemakeItsDocuments) {
  // What `synth timing --linkage design.json` and `synth cam --timing` compute,
  // with the options the pipeline gave its stages.
  std::ostringstream err;
  TimingStageOptions timing_options = config_->timing;
  timing_options.degree = run_->linkage.spec.cam->interpolation->harmonics;
  const json linkage_doc = through_file(run_->linkage.doc);
  TimingStage timing = timing_stage(timing_options, timing_source_from_json(linkage_doc, "linkage stage", ""), "linkage stage", err);
  timing.doc["source_linkage"] = linkage_record(linkage_doc);
  EXPECT_EQ(timing.doc, run_->timing.doc);
  CamStageOptions cam_options = config_->cam;
  cam_options.direction = run_->cam.spec.cam_direction > 0 ? "ccw" : "cw";
  const CamStage cam = cam_stage(cam_options, problems::timing_document_from_json(through_file(timing.doc), "timing stage"),
                                 "timing stage", err);
  EXPECT_EQ(cam.doc, run_->cam.doc);
}

}  // namespace
}  // namespace synth
