#include "problems/cam/cam_center.h"

#include <ceres/ceres.h>

namespace synth::problems {
namespace {

struct TargetResidual {
  double tx, ty;
  template <typename T>
  bool operator()(const T* c, T* r) const {
    r[0] = c[0] - tx;
    r[1] = c[1] - ty;
    return true;
  }
};

struct PressureRows {
  geometry::Point2 u1, u2;
  template <typename T>
  bool operator()(const T* c, T* out) const {
    out[0] = u1.x * c[0] + u1.y * c[1];
    out[1] = u2.x * c[0] + u2.y * c[1];
    return true;
  }
};

// Signed pitch curvature as a function of the cam centre (geometry/cam.h).
struct CurvatureRow {
  geometry::FollowerState s;
  int sigma;
  template <typename T>
  bool operator()(const T* c, T* out) const {
    return geometry::pitch_curvature_of(1.0, sigma, T(s.psi), T(s.dpsi), T(s.ddpsi), c, out);
  }
};

}  // namespace

solvers::SolveResult solve_cam_center(const UnitCamProblem& p, const CamSamples& pressure, const CamSamples* curvature,
                                      geometry::Point2* center) {
  double x[2] = {center->x, center->y};
  solvers::ConstrainedLeastSquares problem;
  const int b = problem.add_block(x, 2);
  problem.add_residual(new ceres::AutoDiffCostFunction<TargetResidual, 2, 2>(new TargetResidual{p.target.x, p.target.y}), {b});
  for (const geometry::FollowerState& s : pressure.state) {
    const geometry::PressureHalfPlanes h = geometry::pressure_half_planes(1.0, p.sigma, p.alpha_max, s);
    problem.add_constraint(new ceres::AutoDiffCostFunction<PressureRows, 2, 2>(new PressureRows{h.u_upper, h.u_lower}),
                           {b}, {-solvers::kUnbounded, h.r}, {h.r, solvers::kUnbounded});
  }
  if (curvature) {
    for (const geometry::FollowerState& s : curvature->state) {
      problem.add_constraint(new ceres::AutoDiffCostFunction<CurvatureRow, 1, 2>(new CurvatureRow{s, p.sigma}), {b},
                             {-solvers::kUnbounded}, {p.kappa_max});
    }
  }
  solvers::IpoptOptions o;
  o.tolerance = 1e-12;
  o.feasibility_tolerance = 1e-12;
  o.bound_relax_factor = 0.0;
  const solvers::SolveResult r = solvers::solve_with_ipopt(problem, o);
  *center = {x[0], x[1]};
  return r;
}

}  // namespace synth::problems
