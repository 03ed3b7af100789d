// Ipopt backend: the residual terms form the objective 1/2 |r|^2 (exact
// gradient J^T r), the constraint terms are explicit nonlinear constraints
// with exact Jacobians, and the Hessian of the Lagrangian is approximated by
// limited-memory quasi-Newton updates.
#include <IpIpoptApplication.hpp>
#include <IpSolveStatistics.hpp>
#include <IpTNLP.hpp>
#include <ceres/cost_function.h>

#include <algorithm>
#include <cmath>

#include "solvers/constrained_lsq.h"

namespace synth::solvers {
namespace {

using Ipopt::Index;
using Ipopt::Number;

constexpr double kIpoptInf = 1e20;

double finite_or(double v, double inf) { return std::isfinite(v) ? v : inf; }

class TnlpAdapter : public Ipopt::TNLP {
 public:
  explicit TnlpAdapter(ConstrainedLeastSquares& p) : p_(p) {
    for (const Term& t : p_.constraints()) {
      int vars = 0;
      for (int b : t.blocks) vars += p_.blocks()[static_cast<size_t>(b)].size;
      nnz_jac_ += vars * t.function->num_residuals();
    }
    start_.resize(static_cast<size_t>(p_.num_variables()));
    gather(start_.data());
  }

  bool get_nlp_info(Index& n, Index& m, Index& nnz_jac_g, Index& nnz_h_lag,
                    IndexStyleEnum& style) override {
    n = p_.num_variables();
    m = p_.num_constraint_rows();
    nnz_jac_g = nnz_jac_;
    nnz_h_lag = 0;
    style = C_STYLE;
    return true;
  }

  bool get_bounds_info(Index, Number* x_l, Number* x_u, Index, Number* g_l, Number* g_u) override {
    for (const ParameterBlock& b : p_.blocks()) {
      for (int k = 0; k < b.size; ++k) {
        x_l[b.offset + k] = finite_or(b.lower[static_cast<size_t>(k)], -kIpoptInf);
        x_u[b.offset + k] = finite_or(b.upper[static_cast<size_t>(k)], kIpoptInf);
      }
    }
    int row = 0;
    for (const Term& t : p_.constraints()) {
      for (size_t k = 0; k < t.lower.size(); ++k, ++row) {
        g_l[row] = finite_or(t.lower[k], -kIpoptInf);
        g_u[row] = finite_or(t.upper[k], kIpoptInf);
      }
    }
    return true;
  }

  bool get_starting_point(Index n, bool, Number* x, bool, Number*, Number*, Index, bool,
                          Number*) override {
    std::copy(start_.begin(), start_.begin() + n, x);
    return true;
  }

  bool eval_f(Index, const Number* x, bool, Number& f) override {
    scatter(x);
    double v = 0.0;
    if (!p_.objective(&v)) return false;
    f = v;
    return true;
  }

  bool eval_grad_f(Index n, const Number* x, bool, Number* grad) override {
    scatter(x);
    std::fill(grad, grad + n, 0.0);
    for (const Term& t : p_.residuals()) {
      std::vector<double> r;
      std::vector<std::vector<double>> jac;
      if (!evaluate(t, &r, &jac)) return false;
      for (size_t bi = 0; bi < t.blocks.size(); ++bi) {
        const ParameterBlock& b = p_.blocks()[static_cast<size_t>(t.blocks[bi])];
        for (size_t k = 0; k < r.size(); ++k) {
          for (int j = 0; j < b.size; ++j) grad[b.offset + j] += r[k] * jac[bi][k * static_cast<size_t>(b.size) + static_cast<size_t>(j)];
        }
      }
    }
    return true;
  }

  bool eval_g(Index, const Number* x, bool, Index, Number* g) override {
    scatter(x);
    int row = 0;
    for (const Term& t : p_.constraints()) {
      std::vector<double> r;
      if (!evaluate(t, &r, nullptr)) return false;
      for (double v : r) g[row++] = v;
    }
    return true;
  }

  bool eval_jac_g(Index, const Number* x, bool, Index, Index, Index* rows, Index* cols,
                  Number* values) override {
    int nz = 0, row = 0;
    if (values == nullptr) {
      for (const Term& t : p_.constraints()) {
        const int m = t.function->num_residuals();
        for (int k = 0; k < m; ++k) {
          for (int b : t.blocks) {
            const ParameterBlock& blk = p_.blocks()[static_cast<size_t>(b)];
            for (int j = 0; j < blk.size; ++j, ++nz) {
              rows[nz] = row + k;
              cols[nz] = blk.offset + j;
            }
          }
        }
        row += m;
      }
      return true;
    }
    scatter(x);
    for (const Term& t : p_.constraints()) {
      std::vector<double> r;
      std::vector<std::vector<double>> jac;
      if (!evaluate(t, &r, &jac)) return false;
      for (size_t k = 0; k < r.size(); ++k) {
        for (size_t bi = 0; bi < t.blocks.size(); ++bi) {
          const int size = p_.blocks()[static_cast<size_t>(t.blocks[bi])].size;
          for (int j = 0; j < size; ++j) values[nz++] = jac[bi][k * static_cast<size_t>(size) + static_cast<size_t>(j)];
        }
      }
    }
    return true;
  }

  void finalize_solution(Ipopt::SolverReturn status, Index, const Number* x, const Number*,
                         const Number*, Index, const Number*, const Number*, Number,
                         const Ipopt::IpoptData*, Ipopt::IpoptCalculatedQuantities*) override {
    status_ = status;
    scatter(x);
  }

  Ipopt::SolverReturn status() const { return status_; }

 private:
  void gather(double* x) const {
    for (const ParameterBlock& b : p_.blocks()) std::copy(b.data, b.data + b.size, x + b.offset);
  }
  void scatter(const double* x) {
    for (const ParameterBlock& b : p_.blocks()) std::copy(x + b.offset, x + b.offset + b.size, b.data);
  }
  bool evaluate(const Term& t, std::vector<double>* r, std::vector<std::vector<double>>* jac) const {
    std::vector<const double*> params;
    std::vector<double*> jptr;
    r->assign(static_cast<size_t>(t.function->num_residuals()), 0.0);
    if (jac) jac->clear();
    for (int b : t.blocks) {
      const ParameterBlock& blk = p_.blocks()[static_cast<size_t>(b)];
      params.push_back(blk.data);
      if (jac) jac->emplace_back(static_cast<size_t>(blk.size * t.function->num_residuals()), 0.0);
    }
    if (jac) for (auto& j : *jac) jptr.push_back(j.data());
    if (!t.function->Evaluate(params.data(), r->data(), jac ? jptr.data() : nullptr)) return false;
    for (double v : *r) if (!std::isfinite(v)) return false;
    return true;
  }

  ConstrainedLeastSquares& p_;
  int nnz_jac_ = 0;
  std::vector<double> start_;
  Ipopt::SolverReturn status_ = Ipopt::INTERNAL_ERROR;
};

const char* status_name(Ipopt::SolverReturn s) {
  switch (s) {
    case Ipopt::SUCCESS: return "SUCCESS";
    case Ipopt::MAXITER_EXCEEDED: return "MAXITER_EXCEEDED";
    case Ipopt::CPUTIME_EXCEEDED: return "CPUTIME_EXCEEDED";
    case Ipopt::STOP_AT_TINY_STEP: return "STOP_AT_TINY_STEP";
    case Ipopt::STOP_AT_ACCEPTABLE_POINT: return "STOP_AT_ACCEPTABLE_POINT";
    case Ipopt::LOCAL_INFEASIBILITY: return "LOCAL_INFEASIBILITY";
    case Ipopt::USER_REQUESTED_STOP: return "USER_REQUESTED_STOP";
    case Ipopt::DIVERGING_ITERATES: return "DIVERGING_ITERATES";
    case Ipopt::RESTORATION_FAILURE: return "RESTORATION_FAILURE";
    case Ipopt::ERROR_IN_STEP_COMPUTATION: return "ERROR_IN_STEP_COMPUTATION";
    case Ipopt::INVALID_NUMBER_DETECTED: return "INVALID_NUMBER_DETECTED";
    default: return "IPOPT_ERROR";
  }
}

}  // namespace

SolveResult solve_with_ipopt(ConstrainedLeastSquares& problem, const IpoptOptions& options) {
  Ipopt::SmartPtr<TnlpAdapter> nlp = new TnlpAdapter(problem);
  Ipopt::SmartPtr<Ipopt::IpoptApplication> app = IpoptApplicationFactory();
  app->Options()->SetStringValue("sb", "yes");
  app->Options()->SetIntegerValue("print_level", options.print_level);
  app->Options()->SetStringValue("hessian_approximation", "limited-memory");
  app->Options()->SetIntegerValue("max_iter", options.max_iterations);
  app->Options()->SetNumericValue("tol", options.tolerance);
  app->Options()->SetNumericValue("constr_viol_tol", options.feasibility_tolerance);
  app->Options()->SetStringValue("mu_strategy", "adaptive");
  SolveResult result;
  if (app->Initialize() != Ipopt::Solve_Succeeded) {
    result.status = "IPOPT_INITIALIZE_FAILED";
    return result;
  }
  const Ipopt::ApplicationReturnStatus rs = app->OptimizeTNLP(Ipopt::SmartPtr<Ipopt::TNLP>(GetRawPtr(nlp)));
  result.status = status_name(nlp->status());
  result.converged = rs == Ipopt::Solve_Succeeded || rs == Ipopt::Solved_To_Acceptable_Level;
  Ipopt::SmartPtr<Ipopt::SolveStatistics> stats = app->Statistics();
  if (IsValid(stats)) result.iterations = stats->IterationCount();
  double f = 0.0;
  if (!problem.objective(&f) || !problem.max_violation(&result.max_violation)) {
    result.converged = false;
  }
  result.objective = f;
  result.feasible = result.max_violation <= options.feasibility_tolerance * 10.0;
  return result;
}

}  // namespace synth::solvers
