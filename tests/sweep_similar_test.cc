#include "trainer/sweep_similar.h"

#include <sstream>
#include <utility>
#include <vector>

#include <gtest/gtest.h>

#include "geometry/fourbar.h"
#include "problems/similar_design.h"
#include "synth/design_command.h"

namespace synth {
namespace {

// The stages one after the other, a short search (as tests/cli_sweep.sh).
DesignConfig cheap_config(double height, const std::vector<std::string>& more = {}) {
  DesignConfig c;
  std::vector<std::string> settings = {"linkage.cam_aware=false", "linkage.objective=sum", "linkage.starts=20",
                                       "linkage.refine=2", "timing.crank_angles=matched", "timing.basis=polynomial",
                                       "timing.degree=null", "cam.alpha_max_deg=null", "cam.max_pivot_distance_m=0.5",
                                       "cam.max_base_radius_m=null", "cam.direction=cw", "cam.cross_check=false",
                                       "cam.samples=1800"};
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
  for (const DesignCheck& c : scaled.checks) EXPECT_TRUE(c.pass) << c.stage << " " << c.check;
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
  for (const DesignCheck& c : fallback.checks) EXPECT_TRUE(c.pass) << c.stage << " " << c.check;

  // Not similar (an absolute size bound): searched, not copied.
  const DesignRun bounded = design_from_anchor(anchor, cheap_config(1.45, {"linkage.max_size_m=1.5"}), err, &outcome);
  EXPECT_EQ(outcome, SimilarOutcome::kNotSimilar);
  EXPECT_EQ(bounded.linkage.spec.max_link, 1.5);
}

}  // namespace
}  // namespace synth
