#include "trainer/sweep_similar.h"

#include <algorithm>
#include <sstream>
#include <utility>
#include <vector>

#include <gtest/gtest.h>

#include "geometry/fourbar.h"
#include "problems/linkage/similar_design.h"
#include "trainer/sweep_continuation.h"
#include "synth/commands/design_command.h"

namespace synth {
namespace {

// The stages one after the other, a short search (as tests/cli_sweep.sh).
// The cam-free linkage's timing has no cam within 0.5 m at the default
// pitch radius ratio 2 (it needs 0.64 m): these tests are about
// similarity, so they keep the old floor 1.1.
DesignConfig cheap_config(double height, const std::vector<std::string>& more = {}) {
  DesignConfig c;
  std::vector<std::string> settings = {"linkage.cam_aware=false", "linkage.objective=sum", "linkage.starts=20",
                                       "linkage.refine=2", "timing.crank_angles=matched", "timing.basis=polynomial",
                                       "timing.degree=null", "cam.alpha_max_deg=null", "cam.max_pivot_distance_m=0.5",
                                       "cam.max_base_radius_m=null", "cam.direction=cw", "cam.cross_check=false",
                                       "cam.samples=1800", "cam.min_pitch_radius_ratio=1.1"};
  settings.insert(settings.end(), more.begin(), more.end());
  load_design_config("", settings, &c);
  c.linkage.height_m = height;
  c.linkage.quiet = c.timing.quiet = c.cam.quiet = true;
  return c;
}

problems::SynthesisSpec spec_of(const DesignConfig& c) {
  std::string description;
  return linkage_spec(design_linkage_options(c), &description);
}

TEST(SimilarProblem, HeightsWithRelativeBoundsOnlyAreScaledCopies) {
  // The default design (cam-aware) and the sequential one: every bound relative.
  for (const DesignConfig& base : {DesignConfig(), cheap_config(1.5)}) {
    DesignConfig a = base, b = base;
    a.linkage.height_m = 1.5;
    b.linkage.height_m = 1.8;
    EXPECT_TRUE(problems::is_scaled_problem(spec_of(a), spec_of(b), 1.2));
    EXPECT_FALSE(problems::is_scaled_problem(spec_of(a), spec_of(b), 1.2 * (1 + 1e-6)));
    EXPECT_FALSE(problems::is_scaled_problem(spec_of(a), spec_of(b), 1.0));
  }
  // Absolute lengths (a size bound, the floor clearance) break the
  // similarity; a band in SD does not, but only between equal bands.
  for (const auto& [s, similar] : std::vector<std::pair<std::string, bool>>{
           {"linkage.max_size_m=1.0", false}, {"linkage.pivot_region=floor", false}, {"linkage.band_sd=1.5", true}}) {
    const DesignConfig a = cheap_config(1.5, {s}), b = cheap_config(1.8, {s}), c = cheap_config(1.8);
    EXPECT_EQ(problems::is_scaled_problem(spec_of(a), spec_of(b), 1.2), similar) << s;
    EXPECT_FALSE(problems::is_scaled_problem(spec_of(a), spec_of(c), 1.2)) << s;
  }
  DesignConfig legs = cheap_config(1.5);
  legs.linkage.height_m.reset();
  legs.linkage.thigh_m = 0.25 * 1.8;
  legs.linkage.shank_m = 0.246 * 1.8;
  EXPECT_FALSE(problems::is_scaled_problem(spec_of(cheap_config(1.5)), spec_of(legs), 1.2));
}

TEST(SimilarProblem, ScaledLinkageTracesTheScaledCurveAtTheSameCrankAngles) {
  problems::LinkageState s;
  s.linkage.p = {0.1, -0.3, 0.08, 0.25, 0.2, 0.3, 0.4, 0.5, -1.2};
  s.theta = {0.1, 1.0, 2.5};
  const problems::LinkageState t = problems::scaled_design(s, 1.3);
  EXPECT_EQ(t.theta, s.theta);
  for (double th : {0.0, 1.1, 3.0, 5.2}) {
    double x0 = 0, y0 = 0, x1 = 0, y1 = 0;
    ASSERT_TRUE(geometry::coupler_point(s.linkage, th, &x0, &y0));
    ASSERT_TRUE(geometry::coupler_point(t.linkage, th, &x1, &y1));
    EXPECT_NEAR(x1, 1.3 * x0, 1e-12);
    EXPECT_NEAR(y1, 1.3 * y0, 1e-12);
  }
}

TEST(SimilarDesign, ScaledCopyPassesTheExactStagesAndABrokenOneFallsBackToTheSearch) {
  std::ostringstream err;
  const DesignRun anchor = run_pipeline(cheap_config(1.75), err);
  const DesignConfig config = cheap_config(1.45);
  SimilarOutcome outcome = SimilarOutcome::kAnchor;
  const DesignRun scaled = design_from_anchor(anchor, config, err, &outcome);
  EXPECT_EQ(outcome, SimilarOutcome::kScaled);
  for (const DesignCheck& c : scaled.checks) EXPECT_TRUE(c.held()) << c.stage << " " << c.check;
  EXPECT_GE(scaled.checks.size(), anchor.checks.size());
  const double f = 1.45 / 1.75;
  const problems::LinkageEvaluation& ev = scaled.linkage.result.evaluation;
  EXPECT_NEAR(ev.sum_distance, f * anchor.linkage.result.evaluation.sum_distance, 1e-9 * ev.sum_distance);
  EXPECT_EQ(scaled.linkage.result.design.theta, anchor.linkage.result.design.theta);
  EXPECT_NEAR(scaled.linkage.result.design.linkage.crank(), f * anchor.linkage.result.design.linkage.crank(), 1e-12);
  EXPECT_EQ(scaled.linkage.spec.targets.size(), anchor.linkage.spec.targets.size());
  EXPECT_NEAR(scaled.linkage.spec.targets[7].x, f * anchor.linkage.spec.targets[7].x, 1e-12);  // the 1.45 m path

  // Crank angles out of order: the copy fails the linkage checks, and the
  // design is the search's own at 1.45 m.
  DesignRun broken = anchor;
  std::swap(broken.linkage.result.design.theta[3], broken.linkage.result.design.theta[20]);
  const DesignRun fallback = design_from_anchor(broken, config, err, &outcome);
  EXPECT_EQ(outcome, SimilarOutcome::kFailedCheck);
  const DesignRun searched = run_pipeline(config, err);
  EXPECT_EQ(fallback.linkage.doc, searched.linkage.doc);
  EXPECT_EQ(fallback.cam.doc, searched.cam.doc);
  for (const DesignCheck& c : fallback.checks) EXPECT_TRUE(c.held()) << c.stage << " " << c.check;

  // Not similar (an absolute size bound): searched, not copied.
  const DesignRun bounded = design_from_anchor(anchor, cheap_config(1.45, {"linkage.max_size_m=1.5"}), err, &outcome);
  EXPECT_EQ(outcome, SimilarOutcome::kNotSimilar);
  EXPECT_EQ(bounded.linkage.spec.max_link, 1.5);
}

DesignConfig with_leg(DesignConfig c, double thigh, double shank) {
  c.linkage.height_m.reset();
  c.linkage.thigh_m = thigh;
  c.linkage.shank_m = shank;
  return c;
}

// A design carried to a leg of other proportions against the search at
// that leg: the same problem (the target leg's), every check passed, J no
// worse than the search's; one whose problem differs otherwise is not
// carried. `base`: the configuration; `slack`: the search's J noise.
void expect_carried_matches_search(const DesignConfig& base, double slack) {
  std::ostringstream err;
  const DesignConfig from = with_leg(base, 0.245 * 1.75, 0.246 * 1.75), to = with_leg(base, 0.262 * 1.70, 0.240 * 1.70);
  const DesignRun source = run_pipeline(from, err);
  ASSERT_TRUE(source.outcome.solved()) << source.outcome.reason;
  const std::optional<DesignRun> carried =
      design_across_proportions(source.linkage.spec, {source.linkage.result.design}, to, err);
  ASSERT_TRUE(carried.has_value());
  ASSERT_TRUE(carried->outcome.solved()) << carried->outcome.reason;
  for (const DesignCheck& c : carried->checks) EXPECT_TRUE(c.held()) << c.stage << " " << c.check;
  // The target leg's problem, not the source's nor the walk's last step's.
  const problems::SynthesisSpec want = spec_of(to);
  ASSERT_EQ(carried->linkage.spec.targets.size(), want.targets.size());
  for (size_t i = 0; i < want.targets.size(); ++i) {
    EXPECT_EQ(carried->linkage.spec.targets[i].x, want.targets[i].x) << i;
    EXPECT_EQ(carried->linkage.spec.targets[i].y, want.targets[i].y) << i;
  }
  EXPECT_EQ(carried->linkage.spec.leg->leg.thigh, 0.262 * 1.70);
  EXPECT_EQ(carried->linkage.spec.leg->leg.shank, 0.240 * 1.70);
  EXPECT_EQ(carried->linkage.spec.max_link, want.max_link);
  const DesignRun searched = run_pipeline(to, err);
  ASSERT_TRUE(searched.outcome.solved()) << searched.outcome.reason;
  EXPECT_LE(carried->linkage.result.evaluation.sum_distance, searched.linkage.result.evaluation.sum_distance * (1 + slack));
  // An absolute size bound at the target only: not the source's problem for another leg.
  DesignConfig bounded = to;
  bounded.linkage.max_size_m = 1.9;
  EXPECT_FALSE(design_across_proportions(source.linkage.spec, {source.linkage.result.design}, bounded, err).has_value());
}

TEST(CarriedDesign, SequentialStagesMatchTheSearchAtAnotherLeg) { expect_carried_matches_search(cheap_config(1.75), 1e-3); }

TEST(CarriedDesign, CamAwareDesignMatchesTheSearchAtAnotherLeg) {
  DesignConfig c;
  c.cam.cross_check = false;
  c.linkage.quiet = c.timing.quiet = c.cam.quiet = true;
  // With the reach held at every crank angle and the cam's pitch radius at
  // least twice the roller's, the carried design lands 3.6 % above the
  // search's (0.0629 against 0.0607 m; 1.6 % at the old floor 1.1).
  expect_carried_matches_search(c, 0.04);
  // Each cam-aware design of the search names the cam-free design it was walked from.
  std::ostringstream err;
  const problems::SearchResult r = run_pipeline(with_leg(c, 0.245 * 1.75, 0.246 * 1.75), err).linkage.result;
  ASSERT_EQ(r.ranked_start.size(), r.ranked.size());
  ASSERT_FALSE(r.ranked.empty());
  for (int s : r.ranked_start) EXPECT_TRUE(s >= 0 && s < std::max(1, c.linkage.refine / 2)) << s;
}

}  // namespace
}  // namespace synth
