// Ceres backend: Levenberg-Marquardt on the residual terms plus quadratic
// penalties of the constraint violations, with the penalty weight raised over
// a few rounds until the constraints hold to the tolerance. Variable bounds
// are handled by Ceres itself (projected trust region steps).
#include <ceres/ceres.h>

#include <algorithm>
#include <cmath>

#include "solvers/constrained_lsq.h"

namespace synth::solvers {
namespace {

// sqrt(weight) * (amount by which g leaves [lower, upper]) for each output.
class PenaltyCost : public ceres::CostFunction {
 public:
  PenaltyCost(const Term& term, const double* weight) : term_(term), weight_(weight) {
    set_num_residuals(term.function->num_residuals());
    *mutable_parameter_block_sizes() = term.function->parameter_block_sizes();
  }

  bool Evaluate(double const* const* parameters, double* residuals,
                double** jacobians) const override {
    if (!term_.function->Evaluate(parameters, residuals, jacobians)) return false;
    const double s = std::sqrt(*weight_);
    const int m = num_residuals();
    const std::vector<int32_t>& sizes = parameter_block_sizes();
    for (int k = 0; k < m; ++k) {
      const double g = residuals[k];
      double scale = 0.0;
      if (g > term_.upper[static_cast<size_t>(k)]) {
        residuals[k] = s * (g - term_.upper[static_cast<size_t>(k)]);
        scale = s;
      } else if (g < term_.lower[static_cast<size_t>(k)]) {
        residuals[k] = s * (term_.lower[static_cast<size_t>(k)] - g);
        scale = -s;
      } else {
        residuals[k] = 0.0;
      }
      if (jacobians == nullptr) continue;
      for (size_t b = 0; b < sizes.size(); ++b) {
        if (jacobians[b] == nullptr) continue;
        for (int j = 0; j < sizes[b]; ++j) jacobians[b][k * sizes[b] + j] *= scale;
      }
    }
    return true;
  }

 private:
  const Term& term_;
  const double* weight_;
};

// Non-owning view so that the problem keeps ownership of its terms.
class Borrowed : public ceres::CostFunction {
 public:
  explicit Borrowed(const ceres::CostFunction* f) : f_(f) {
    set_num_residuals(f->num_residuals());
    *mutable_parameter_block_sizes() = f->parameter_block_sizes();
  }
  bool Evaluate(double const* const* p, double* r, double** j) const override {
    return f_->Evaluate(p, r, j);
  }

 private:
  const ceres::CostFunction* f_;
};

std::vector<double*> block_pointers(const ConstrainedLeastSquares& p, const Term& t) {
  std::vector<double*> out;
  for (int b : t.blocks) out.push_back(p.blocks()[static_cast<size_t>(b)].data);
  return out;
}

}  // namespace

void quiet_solver_logging(const char* program) {
  static bool done = false;
  if (done) return;
  done = true;
  FLAGS_logtostderr = true;  // no log files in /tmp
  FLAGS_minloglevel = google::GLOG_ERROR;
  if (!google::IsGoogleLoggingInitialized()) google::InitGoogleLogging(program);
}

SolveResult solve_with_ceres(ConstrainedLeastSquares& problem, const CeresOptions& options) {
  double weight = options.initial_penalty;
  ceres::Problem::Options po;
  po.cost_function_ownership = ceres::TAKE_OWNERSHIP;
  ceres::Problem cp(po);
  for (const ParameterBlock& b : problem.blocks()) {
    cp.AddParameterBlock(b.data, b.size);
    for (int k = 0; k < b.size; ++k) {
      if (std::isfinite(b.lower[static_cast<size_t>(k)])) cp.SetParameterLowerBound(b.data, k, b.lower[static_cast<size_t>(k)]);
      if (std::isfinite(b.upper[static_cast<size_t>(k)])) cp.SetParameterUpperBound(b.data, k, b.upper[static_cast<size_t>(k)]);
    }
  }
  for (const Term& t : problem.residuals()) {
    cp.AddResidualBlock(new Borrowed(t.function.get()), nullptr, block_pointers(problem, t));
  }
  for (const Term& t : problem.constraints()) {
    cp.AddResidualBlock(new PenaltyCost(t, &weight), nullptr, block_pointers(problem, t));
  }

  ceres::Solver::Options so;
  so.minimizer_type = ceres::TRUST_REGION;
  so.trust_region_strategy_type = ceres::LEVENBERG_MARQUARDT;
  so.linear_solver_type = options.use_schur ? ceres::DENSE_SCHUR : ceres::DENSE_QR;
  so.max_num_iterations = options.max_iterations;
  so.function_tolerance = options.function_tolerance;
  so.gradient_tolerance = 1e-14;
  so.parameter_tolerance = 1e-12;
  so.logging_type = ceres::SILENT;
  so.minimizer_progress_to_stdout = false;
  so.num_threads = 1;

  SolveResult result;
  ceres::Solver::Summary summary;
  for (int round = 0; round < std::max(1, options.penalty_rounds); ++round) {
    ceres::Solve(so, &cp, &summary);
    result.iterations += static_cast<int>(summary.iterations.size());
    if (!summary.IsSolutionUsable()) break;
    double violation = 0.0;
    if (!problem.max_violation(&violation)) break;
    result.max_violation = violation;
    if (feasible_within(violation, options.feasibility_tolerance)) break;
    weight *= options.penalty_growth;
  }
  result.status = ceres::TerminationTypeToString(summary.termination_type);
  result.converged = summary.IsSolutionUsable();
  double f = 0.0;
  const bool evaluated = problem.objective(&f) && problem.max_violation(&result.max_violation);
  if (!evaluated) {
    result.converged = false;
    result.status += " (final point does not evaluate)";
  }
  result.objective = f;
  result.outcome = solve_outcome(evaluated, result.converged, result.max_violation, options.feasibility_tolerance, result.status);
  return result;
}

}  // namespace synth::solvers
