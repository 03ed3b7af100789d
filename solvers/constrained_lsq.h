#pragma once
// A constrained nonlinear least-squares problem, stated independently of how
// it is solved:
//   minimize    1/2 sum_k |r_k(x)|^2
//   subject to  lo_j <= g_j(x) <= hi_j,   bounds on each variable.
// Residual and constraint terms are ceres::CostFunction objects (so Ceres
// autodiff supplies exact Jacobians) over caller-owned parameter blocks.
// Backends: solve_with_ceres (penalty method, Levenberg-Marquardt with a
// Schur solver) and solve_with_ipopt (interior point, explicit constraints).
#include <limits>
#include <memory>
#include <string>
#include <vector>

#include "common/outcome.h"

namespace ceres {
class CostFunction;
}

namespace synth::solvers {

constexpr double kUnbounded = std::numeric_limits<double>::infinity();

struct ParameterBlock {
  double* data = nullptr;
  int size = 0;
  std::vector<double> lower, upper;
  int offset = 0;  // position in the stacked variable vector
};

struct Term {
  std::shared_ptr<ceres::CostFunction> function;
  std::vector<int> blocks;            // indices into ConstrainedLeastSquares::blocks()
  std::vector<double> lower, upper;   // constraints only: bounds of each output
  bool linear = false;                // constraints only: affine in its variables (no Hessian part)
};

class ConstrainedLeastSquares {
 public:
  // Registers caller-owned storage as a block; returns its index. A block is
  // registered once; its values are the starting point and receive the result.
  int add_block(double* data, int size);
  void set_bounds(int block, int index, double lower, double upper);
  void add_residual(ceres::CostFunction* f, std::vector<int> blocks);
  // `linear`: g is affine in its variables, so it adds nothing to the
  // Hessian of the Lagrangian (a constraint over many variables stays cheap).
  void add_constraint(ceres::CostFunction* g, std::vector<int> blocks, std::vector<double> lower,
                      std::vector<double> upper, bool linear = false);

  const std::vector<ParameterBlock>& blocks() const { return blocks_; }
  const std::vector<Term>& residuals() const { return residuals_; }
  const std::vector<Term>& constraints() const { return constraints_; }
  int num_variables() const { return num_variables_; }
  int num_constraint_rows() const { return num_constraint_rows_; }

  // Evaluations at the current block values (for checks and reports).
  // Returns false if any term fails to evaluate.
  bool objective(double* value) const;
  // Largest violation of any constraint or variable bound (0 if feasible).
  bool max_violation(double* value) const;

 private:
  std::vector<ParameterBlock> blocks_;
  std::vector<Term> residuals_;
  std::vector<Term> constraints_;
  int num_variables_ = 0;
  int num_constraint_rows_ = 0;
};

struct SolveResult {
  bool converged = false;       // the backend reports a (local) solution
  // Solved: max_violation <= the options' feasibility_tolerance, converged
  // or not (the same test in both backends: solve_outcome). Infeasible: the
  // backend's answer misses it (check "max_violation"). Solver failure: it
  // stopped with no usable point.
  Outcome outcome = Outcome::solver_failure("not solved");
  bool feasible() const { return outcome.solved(); }
  std::string status;           // backend's own words
  int iterations = 0;
  double objective = 0.0;
  double max_violation = 0.0;
};

struct CeresOptions {
  int max_iterations = 200;           // per penalty round
  int penalty_rounds = 6;
  double initial_penalty = 1e2;       // weight of squared constraint violations
  double penalty_growth = 10.0;
  double feasibility_tolerance = 1e-7;
  double function_tolerance = 1e-12;
  bool use_schur = true;              // DENSE_SCHUR, eliminating small independent blocks
};

struct IpoptOptions {
  int max_iterations = 1000;
  double tolerance = 1e-9;
  double feasibility_tolerance = 1e-7;
  double objective_scaling = 0.0;  // 0: 1 / objective at the start
  // Hessian of the Lagrangian: Gauss-Newton plus central differences of the
  // exact Jacobians (true), or Ipopt's limited-memory quasi-Newton (false).
  bool exact_hessian = true;
  // Ipopt relaxes every bound by this much (relative) before solving; 0
  // keeps them exact, for problems whose optimum sits on many constraints.
  double bound_relax_factor = 1e-8;
  int print_level = 0;
};

// The feasibility test of both backends: every constraint and bound, exact
// (unscaled, unrelaxed), violated by at most `tolerance`.
bool feasible_within(double max_violation, double tolerance);
// The outcome of a solve by that test: `evaluated` (objective and
// constraints computable at the final point), `answered` (the backend
// stopped at a point it stands by: converged, or reported the problem
// locally infeasible) and the final point's max_violation.
Outcome solve_outcome(bool evaluated, bool answered, double max_violation, double tolerance, const std::string& status);

SolveResult solve_with_ceres(ConstrainedLeastSquares& problem, const CeresOptions& options);
// Initializes Ceres' logging (glog) once, to stderr only and errors only:
// no "Logging before InitGoogleLogging()" notice, no warnings, no log files.
// The CLI calls it first thing, so a message of ours is the only line.
void quiet_solver_logging(const char* program);
SolveResult solve_with_ipopt(ConstrainedLeastSquares& problem, const IpoptOptions& options);

// The backend of a local solve, and its name ("ceres", "ipopt").
enum class Backend { kCeres, kIpopt };
const char* to_string(Backend b);
// One local solve with the backend's default options: Ceres with
// `max_iterations` per penalty round, Ipopt with five times as many (an
// interior-point iteration is one Newton step, a penalty round many).
SolveResult solve_with(Backend backend, ConstrainedLeastSquares& problem, int max_iterations);

}  // namespace synth::solvers
