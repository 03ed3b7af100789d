// Outcomes are values: a design that misses a check, a stage with no
// result and a request with no solution come back as the run's outcome
// (status, the check, its value and bound), not as exceptions.
#include <sstream>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "common/outcome.h"
#include "common/units.h"
#include "problems/linkage/linkage_evaluation.h"
#include "synth/commands/design_command.h"
#include "trainer/pipeline.h"

namespace synth {
namespace {

// The stages one after the other, a short search.
DesignConfig sequential(const std::vector<std::string>& more = {}) {
  DesignConfig c;
  std::vector<std::string> settings = {"linkage.cam_aware=false", "linkage.starts=20", "linkage.refine=2",
                                       "cam.direction=cw", "cam.cross_check=false", "cam.samples=1800"};
  settings.insert(settings.end(), more.begin(), more.end());
  load_design_config("", settings, &c);
  c.linkage.quiet = c.timing.quiet = c.cam.quiet = true;
  return c;
}

const LinkageStage& searched_linkage() {
  static const LinkageStage* stage = [] {
    std::ostringstream quiet;
    return new LinkageStage(linkage_stage(design_linkage_options(sequential()), quiet));
  }();
  return *stage;
}

DesignRun judged(const std::vector<std::string>& settings) {
  std::ostringstream quiet;
  return run_pipeline_from_linkage(sequential(settings), searched_linkage(), quiet);
}

TEST(Outcome, AMissedCheckIsTheRunsOutcomeWithItsValueAndBound) {
  ASSERT_TRUE(searched_linkage().outcome.solved()) << searched_linkage().outcome.reason;
  const DesignRun run = judged({"cam.alpha_max_deg=60", "cam.max_pivot_distance_m=10", "cam.max_base_radius_m=0.001"});
  EXPECT_EQ(run.outcome.status, Status::kInfeasible);
  EXPECT_EQ(run.outcome.check, "base_radius_max_m");
  ASSERT_FALSE(run.checks.empty());
  const DesignCheck& last = run.checks.back();
  EXPECT_EQ(last.check, "base_radius_max_m");
  EXPECT_FALSE(last.pass);
  EXPECT_EQ(run.outcome.value, last.value);
  EXPECT_EQ(run.outcome.value, run.cam.design.base_radius);
  EXPECT_EQ(run.outcome.bound, 0.001);
  EXPECT_EQ(run.outcome.reason.rfind("stage cam: check base_radius_max_m failed: ", 0), 0u) << run.outcome.reason;
  for (size_t k = 0; k + 1 < run.checks.size(); ++k) EXPECT_TRUE(run.checks[k].held()) << run.checks[k].check;
  // The same linkage with the bound met: every check passes, none after the last.
  const DesignRun made = judged({"cam.alpha_max_deg=60", "cam.max_pivot_distance_m=10", "cam.max_base_radius_m=10"});
  EXPECT_TRUE(made.outcome.solved()) << made.outcome.reason;
  EXPECT_GT(made.checks.size(), run.checks.size());
}

TEST(Outcome, AStageWithNoResultIsTheRunsOutcomeNamedByTheStage) {
  const DesignRun run = judged({"cam.alpha_max_deg=20"});
  EXPECT_EQ(run.outcome.status, Status::kInfeasible);
  EXPECT_EQ(run.outcome.check, "alpha_max_deg");
  EXPECT_EQ(run.outcome.value, 20.0);
  EXPECT_GT(run.outcome.bound, 20.0);  // the smallest limit with a cam
  EXPECT_EQ(run.outcome.reason.rfind("stage cam: the permissible region is empty", 0), 0u) << run.outcome.reason;
  EXPECT_FALSE(run.cam.outcome.solved());
  // The checks before the cam stage, every one passed.
  ASSERT_EQ(run.checks.size(), 4u);
  for (const DesignCheck& c : run.checks) EXPECT_TRUE(c.held()) << c.check;
  // Both directions tried: each one's reason.
  const DesignRun either = judged({"cam.alpha_max_deg=20", "cam.direction=either"});
  EXPECT_EQ(either.outcome.status, Status::kInfeasible);
  EXPECT_NE(either.outcome.reason.find("stage cam: cw: "), std::string::npos) << either.outcome.reason;
  EXPECT_NE(either.outcome.reason.find("; ccw: "), std::string::npos) << either.outcome.reason;
}

TEST(Outcome, AKneeBandBelowTheMarginIsInfeasibleBeforeAnySearch) {
  std::ostringstream quiet;
  const DesignRun run = run_pipeline(sequential({"linkage.knee_margin_deg=10", "linkage.band_sd=0.01"}), quiet);
  EXPECT_EQ(run.outcome.status, Status::kInfeasible);
  EXPECT_EQ(run.outcome.check, "knee_band");
  EXPECT_EQ(run.outcome.bound, deg_to_rad(10.0));
  EXPECT_LT(run.outcome.value, deg_to_rad(10.0));  // the band's top at that gait sample, rad
  EXPECT_EQ(run.outcome.reason.rfind("stage linkage: gait sample ", 0), 0u) << run.outcome.reason;
  EXPECT_FALSE(run.linkage.searched());
  EXPECT_TRUE(run.checks.empty());
}

TEST(Outcome, TheSearchsOutcomeIsItsFirstViolation) {
  problems::LinkageEvaluation ev;
  EXPECT_TRUE(problems::linkage_outcome(ev).solved());
  ev.violations = {{"transmission_angle_min", "linkage", 0.4, 0.5}, {"knee_band", "target 3", 0.1, 0.2}};
  const Outcome o = problems::linkage_outcome(ev);
  EXPECT_EQ(o.status, Status::kInfeasible);
  EXPECT_EQ(o.check, "transmission_angle_min");
  EXPECT_EQ(o.value, 0.4);
  EXPECT_EQ(o.bound, 0.5);
  EXPECT_EQ(o.reason, "no design meets every condition; closest misses " + problems::describe(ev.violations[0]));
}

TEST(Outcome, AStagesNameGoesBeforeTheReasonOfAFailureOnly) {
  EXPECT_EQ(Outcome::infeasible("x").within("stage cam").reason, "stage cam: x");
  EXPECT_EQ(Outcome::success().within("stage cam").reason, "");
  const Outcome m = Outcome::missed("c", 1, 2, "why").within("stage s");
  EXPECT_EQ(m.check, "c");
  EXPECT_EQ(m.value, 1);
  EXPECT_EQ(m.bound, 2);
}

}  // namespace
}  // namespace synth
