#include "problems/linkage/motion_bands.h"

#include <ceres/cost_function.h>
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

#include "common/read_file.h"
#include "common/units.h"
#include "geometry/leg.h"
#include "problems/linkage/linkage_evaluation.h"
#include "problems/timing/timing_function.h"
#include "problems/timing/timing_map.h"
#include "solvers/constrained_lsq.h"
#include "trainer/linkage_stage.h"
#include "trainer/timing_stage.h"

namespace synth::problems {
namespace {

// The shipped H = 1.75 m linkage shrunk by 0.2 % about the hip (inside the
// leg's reach at every instant), with its own crank angles, and a
// cam-aware problem for it.
struct Fixture {
  SynthesisSpec spec;
  LinkageState design;
  TimingContext ctx;
};
Fixture fixture() {
  const std::string path = std::string(SYNTH_TEST_DATA) + "/linkage-H1.75.json";
  Fixture f;
  f.ctx = timing_context_from_linkage(read_text_file(path, "fixture"), path, "", nullptr);
  LinkageStageOptions o;
  o.height_m = 1.75;
  f.spec = linkage_spec(o, nullptr);
  f.spec.cam = CamProxy{};
  f.spec.cam->alpha_max = deg_to_rad(50.0);
  const int n = static_cast<int>(f.spec.targets.size());
  set_interpolations(&*f.spec.cam, n, max_proxy_harmonics(n));  // as the cam-aware linkage stage
  f.design.linkage = geometry::transformed(f.ctx.linkage, 0.998, 0.0);
  f.design.theta = f.ctx.design_theta;
  f.design.direction = f.ctx.design_direction;
  return f;
}

TEST(MotionBands, TheLinkageStagesTimingIsTheTimingStagesFit) {
  const Fixture f = fixture();
  const CrankOfTime crank = fitted_crank_of_time(f.spec, f.design);
  const TimingMap map = timing_map_from_angles(f.design.linkage, f.ctx.targets, f.design.theta, f.design.direction);
  TimingOptions o;
  o.basis = TimingBasis::kFourier;
  o.degree = f.spec.cam->interpolation->harmonics;
  const TimingResult t = fit_timing(f.ctx, map, o);
  ASSERT_TRUE(t.fit.ok) << t.fit.message;
  for (int k = 0; k < 720; ++k) {
    const double x = 0.5 * k;
    EXPECT_NEAR(crank(x), map.theta_ref + map.direction * deg_to_rad(t.fit.function(x)), 1e-9) << x;
  }
}

// Bands as narrow as 0.05 deg about the design's own hip and knee at the
// samples: met at every sample, missed between them, where the motion
// leaves the chords the bands interpolate.
TEST(MotionBands, ANarrowBandMetAtTheSamplesAndMissedBetweenThemIsRefused) {
  Fixture f = fixture();
  LegConditions& L = *f.spec.leg;
  LinkageEvaluation at_samples = evaluate_linkage(f.spec, f.design);
  ASSERT_EQ(at_samples.ik_failures, 0);
  L.hip_mean = at_samples.hip;
  L.knee_mean = at_samples.knee;
  std::fill(L.hip_sd.begin(), L.hip_sd.end(), deg_to_rad(0.05));
  std::fill(L.knee_sd.begin(), L.knee_sd.end(), deg_to_rad(0.05));
  L.knee_min = 0.0;
  const LinkageEvaluation ev = evaluate_linkage(f.spec, f.design);
  EXPECT_EQ(ev.outside_band, 0);
  const auto v = std::find_if(ev.violations.begin(), ev.violations.end(),
                              [](const Violation& x) { return x.check == "motion_band"; });
  ASSERT_NE(v, ev.violations.end());
  EXPECT_LT(v->value, 0.0);

  // An independent scan at every 0.01 deg of gait time finds the same least margin.
  const CrankOfTime crank = fitted_crank_of_time(f.spec, f.design);
  double scan = 1e9;
  for (int k = 0; k < 36000; ++k) {
    const double x = 0.01 * k;
    double px = 0, py = 0, hip = 0, knee = 0;
    ASSERT_TRUE(geometry::coupler_point(f.design.linkage, crank(x), &px, &py));
    ASSERT_TRUE(geometry::leg_inverse(L.leg, px, py, &hip, &knee));
    const BandEdges b = band_edges_at(L, x);
    scan = std::min({scan, hip - b.hip_lo, b.hip_hi - hip, knee - b.knee_lo, b.knee_hi - knee});
  }
  EXPECT_LT(scan, 0.0);
  EXPECT_LE(ev.motion_band_margin, scan + 1e-12);
  EXPECT_NEAR(ev.motion_band_margin, scan, 1e-6);
  EXPECT_NEAR(v->value, ev.motion_band_margin, 1e-15);

  // A walk's start widens the bands between the samples: by what they
  // miss, the design meets them; by less, it does not.
  f.spec.cam->band_relaxation = -scan + 1e-6;
  const LinkageEvaluation relaxed = evaluate_linkage(f.spec, f.design);
  EXPECT_TRUE(std::none_of(relaxed.violations.begin(), relaxed.violations.end(),
                           [](const Violation& x) { return x.check == "motion_band"; }));
  f.spec.cam->band_relaxation = -scan - 1e-6;
  const LinkageEvaluation short_of_it = evaluate_linkage(f.spec, f.design);
  EXPECT_TRUE(std::any_of(short_of_it.violations.begin(), short_of_it.violations.end(),
                          [](const Violation& x) { return x.check == "motion_band"; }));
}

// Every constraint of the cam-aware problem (the crank angles between the
// samples tied to the samples' by the timing fit, the bands there, the
// reach at every 2 deg of crank, the cam proxy) has the Jacobian of central
// differences.
TEST(MotionBands, EveryConstraintsJacobianEqualsCentralDifferences) {
  Fixture f = fixture();
  LinkageState s = f.design;
  solvers::ConstrainedLeastSquares problem = build_path_problem(f.spec, Objective::kDistance, ConstraintSet::kAll, &s);
  ASSERT_FALSE(s.band_theta.empty());
  // The auxiliary crank angles start where the timing fit puts them.
  double worst_definition = 0;
  const std::vector<solvers::ParameterBlock>& blocks = problem.blocks();
  int checked = 0;
  for (const solvers::Term& t : problem.constraints()) {
    const ceres::CostFunction& g = *t.function;
    const int m = g.num_residuals();
    std::vector<double*> params;
    for (int b : t.blocks) params.push_back(blocks[static_cast<size_t>(b)].data);
    std::vector<std::vector<double>> jac(t.blocks.size());
    std::vector<double*> jp;
    for (size_t b = 0; b < t.blocks.size(); ++b) {
      jac[b].assign(static_cast<size_t>(m * blocks[static_cast<size_t>(t.blocks[b])].size), 0.0);
      jp.push_back(jac[b].data());
    }
    std::vector<double> r(static_cast<size_t>(m)), rp(r), rm(r);
    ASSERT_TRUE(g.Evaluate(params.data(), r.data(), jp.data()));
    if (t.linear && t.blocks.size() == f.design.theta.size() + 1) worst_definition = std::max(worst_definition, std::abs(r[0]));
    for (size_t b = 0; b < t.blocks.size(); ++b) {
      const int size = blocks[static_cast<size_t>(t.blocks[b])].size;
      for (int c = 0; c < size; ++c) {
        double& x = params[b][c];
        const double x0 = x, h = 1e-6 * std::max(1.0, std::abs(x0));
        x = x0 + h;
        ASSERT_TRUE(g.Evaluate(params.data(), rp.data(), nullptr));
        x = x0 - h;
        ASSERT_TRUE(g.Evaluate(params.data(), rm.data(), nullptr));
        x = x0;
        for (int q = 0; q < m; ++q) {
          const double fd = (rp[static_cast<size_t>(q)] - rm[static_cast<size_t>(q)]) / (2 * h);
          EXPECT_NEAR(jac[b][static_cast<size_t>(q * size + c)], fd, 1e-5 * std::max(1.0, std::abs(fd)));
        }
      }
    }
    ++checked;
  }
  EXPECT_GT(checked, 200);
  EXPECT_LT(worst_definition, 1e-10);
}

}  // namespace
}  // namespace synth::problems
