// Ipopt backend: the residual terms form the objective 1/2 |r|^2 (exact
// gradient J^T r), the constraint terms are explicit nonlinear constraints
// with exact Jacobians, and the Hessian of the Lagrangian is built from them
// (see eval_h).
#include <IpIpoptApplication.hpp>
#include <IpSolveStatistics.hpp>
#include <IpTNLP.hpp>
#include <ceres/cost_function.h>

#include <algorithm>
#include <cmath>
#include <mutex>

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
    for (const Term& t : p_.constraints()) nnz_jac_ += term_size(t) * t.function->num_residuals();
    for (const std::vector<Term>* terms : {&p_.residuals(), &p_.constraints()}) {
      for (const Term& t : *terms) {
        if (t.linear) continue;
        const int k = term_size(t);
        nnz_h_ += k * (k + 1) / 2;
      }
    }
    start_.resize(static_cast<size_t>(p_.num_variables()));
    gather(start_.data());
  }

  bool get_nlp_info(Index& n, Index& m, Index& nnz_jac_g, Index& nnz_h_lag,
                    IndexStyleEnum& style) override {
    n = p_.num_variables();
    m = p_.num_constraint_rows();
    nnz_jac_g = nnz_jac_;
    nnz_h_lag = nnz_h_;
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
      const std::vector<int> vars = term_variables(t);
      const std::vector<double> j = dense_jacobian(t, jac);
      for (size_t k = 0; k < r.size(); ++k) {
        for (size_t c = 0; c < vars.size(); ++c) grad[vars[c]] += r[k] * j[k * vars.size() + c];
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
        const std::vector<int> vars = term_variables(t);
        const int m = t.function->num_residuals();
        for (int k = 0; k < m; ++k) {
          for (int v : vars) {
            rows[nz] = row + k;
            cols[nz++] = v;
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
      for (double v : dense_jacobian(t, jac)) values[nz++] = v;
    }
    return true;
  }

  // Hessian of the Lagrangian, lower triangle, one dense block per term:
  // residual terms give sigma (J^T J + sum_k r_k H_k), constraint terms
  // sum_j lambda_j H_j. The second-order parts H are central differences of
  // the terms' exact (autodiff) Jacobians.
  bool eval_h(Index, const Number* x, bool, Number sigma, Index, const Number* lambda, bool,
              Index, Index* rows, Index* cols, Number* values) override {
    int nz = 0;
    if (values == nullptr) {
      for (const std::vector<Term>* terms : {&p_.residuals(), &p_.constraints()}) {
        for (const Term& t : *terms) {
          if (t.linear) continue;
          const std::vector<int> vars = term_variables(t);
          for (size_t i = 0; i < vars.size(); ++i) {
            for (size_t j = 0; j <= i; ++j, ++nz) {
              rows[nz] = std::max(vars[i], vars[j]);
              cols[nz] = std::min(vars[i], vars[j]);
            }
          }
        }
      }
      return true;
    }
    scatter(x);
    for (const Term& t : p_.residuals()) {
      std::vector<double> r;
      std::vector<std::vector<double>> jac;
      if (!evaluate(t, &r, &jac)) return false;
      const std::vector<double> j = dense_jacobian(t, jac);
      const size_t k = static_cast<size_t>(term_size(t)), m = r.size();
      std::vector<double> h;
      if (!weighted_hessian(t, r, &h)) return false;
      for (size_t a = 0; a < k; ++a) {
        for (size_t b = 0; b <= a; ++b) {
          double gn = 0.0;
          for (size_t q = 0; q < m; ++q) gn += j[q * k + a] * j[q * k + b];
          values[nz++] = sigma * (gn + h[a * k + b]);
        }
      }
    }
    int row = 0;
    for (const Term& t : p_.constraints()) {
      const size_t m = static_cast<size_t>(t.function->num_residuals()), k = static_cast<size_t>(term_size(t));
      std::vector<double> w(lambda + row, lambda + row + m);
      row += static_cast<int>(m);
      if (t.linear) continue;
      std::vector<double> h;
      if (!weighted_hessian(t, w, &h)) return false;
      for (size_t a = 0; a < k; ++a) {
        for (size_t b = 0; b <= a; ++b) values[nz++] = h[a * k + b];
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
  int term_size(const Term& t) const {
    int k = 0;
    for (int b : t.blocks) k += p_.blocks()[static_cast<size_t>(b)].size;
    return k;
  }
  std::vector<int> term_variables(const Term& t) const {
    std::vector<int> v;
    for (int b : t.blocks) {
      const ParameterBlock& blk = p_.blocks()[static_cast<size_t>(b)];
      for (int j = 0; j < blk.size; ++j) v.push_back(blk.offset + j);
    }
    return v;
  }
  // Row-major m x k Jacobian over the term's variables, from per-block Jacobians.
  std::vector<double> dense_jacobian(const Term& t, const std::vector<std::vector<double>>& jac) const {
    const size_t m = static_cast<size_t>(t.function->num_residuals()), k = static_cast<size_t>(term_size(t));
    std::vector<double> out(m * k);
    size_t col = 0;
    for (size_t bi = 0; bi < t.blocks.size(); ++bi) {
      const size_t size = static_cast<size_t>(p_.blocks()[static_cast<size_t>(t.blocks[bi])].size);
      for (size_t q = 0; q < m; ++q) {
        for (size_t j = 0; j < size; ++j) out[q * k + col + j] = jac[bi][q * size + j];
      }
      col += size;
    }
    return out;
  }
  // h = sum_q w_q * Hessian(f_q), k x k, by central differences of J^T w.
  bool weighted_hessian(const Term& t, const std::vector<double>& w, std::vector<double>* h) {
    const std::vector<int> vars = term_variables(t);
    const size_t k = vars.size(), m = w.size();
    h->assign(k * k, 0.0);
    std::vector<double> r;
    std::vector<std::vector<double>> jac;
    std::vector<double> gp(k), gm(k);
    for (size_t a = 0; a < k; ++a) {
      double* xa = variable(vars[a]);
      const double x0 = *xa, step = 1e-6 * std::max(1.0, std::abs(x0));
      for (int side = 0; side < 2; ++side) {
        *xa = side == 0 ? x0 + step : x0 - step;
        if (!evaluate(t, &r, &jac)) {
          *xa = x0;
          return false;
        }
        const std::vector<double> j = dense_jacobian(t, jac);
        std::vector<double>& g = side == 0 ? gp : gm;
        for (size_t b = 0; b < k; ++b) {
          g[b] = 0.0;
          for (size_t q = 0; q < m; ++q) g[b] += w[q] * j[q * k + b];
        }
      }
      *xa = x0;
      for (size_t b = 0; b < k; ++b) (*h)[a * k + b] = (gp[b] - gm[b]) / (2.0 * step);
    }
    for (size_t a = 0; a < k; ++a) {
      for (size_t b = 0; b < a; ++b) {
        const double avg = 0.5 * ((*h)[a * k + b] + (*h)[b * k + a]);
        (*h)[a * k + b] = (*h)[b * k + a] = avg;
      }
    }
    return true;
  }
  double* variable(int index) {
    for (const ParameterBlock& b : p_.blocks()) {
      if (index >= b.offset && index < b.offset + b.size) return b.data + (index - b.offset);
    }
    return nullptr;
  }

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
    // A NaN or infinite value reaching MUMPS crashes it; Ipopt handles a
    // failed evaluation (it backtracks, or stops with INVALID_NUMBER_DETECTED).
    for (double v : *r) if (!std::isfinite(v)) return false;
    if (jac) {
      for (const std::vector<double>& j : *jac) {
        for (double v : j) if (!std::isfinite(v)) return false;
      }
    }
    return true;
  }

  ConstrainedLeastSquares& p_;
  int nnz_jac_ = 0;
  int nnz_h_ = 0;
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
  // Debian's Ipopt solves with the sequential MUMPS, which keeps global
  // state: one solve at a time across threads (sweeps run designs in parallel).
  static std::mutex serial;
  const std::lock_guard<std::mutex> lock(serial);
  Ipopt::SmartPtr<TnlpAdapter> nlp = new TnlpAdapter(problem);
  Ipopt::SmartPtr<Ipopt::IpoptApplication> app = IpoptApplicationFactory();
  app->Options()->SetStringValue("sb", "yes");
  app->Options()->SetIntegerValue("print_level", options.print_level);
  app->Options()->SetStringValue("hessian_approximation", options.exact_hessian ? "exact" : "limited-memory");
  app->Options()->SetIntegerValue("max_iter", options.max_iterations);
  app->Options()->SetNumericValue("tol", options.tolerance);
  app->Options()->SetNumericValue("constr_viol_tol", options.feasibility_tolerance);
  app->Options()->SetStringValue("mu_strategy", "adaptive");
  app->Options()->SetNumericValue("bound_relax_factor", options.bound_relax_factor);
  // Least-squares objectives here are often tiny (m^2 scaled); scale the
  // start's objective to about one so the convergence test means something.
  double f0 = 0.0;
  if (options.objective_scaling > 0.0) {
    app->Options()->SetNumericValue("obj_scaling_factor", options.objective_scaling);
  } else if (problem.objective(&f0) && f0 > 0.0) {
    app->Options()->SetNumericValue("obj_scaling_factor", 1.0 / std::max(f0, 1e-12));
  }
  SolveResult result;
  if (app->Initialize() != Ipopt::Solve_Succeeded) {
    result.status = "IPOPT_INITIALIZE_FAILED";
    result.outcome = Outcome::solver_failure("Ipopt did not initialize");
    return result;
  }
  const Ipopt::ApplicationReturnStatus rs = app->OptimizeTNLP(Ipopt::SmartPtr<Ipopt::TNLP>(GetRawPtr(nlp)));
  result.status = status_name(nlp->status());
  result.converged = rs == Ipopt::Solve_Succeeded || rs == Ipopt::Solved_To_Acceptable_Level;
  Ipopt::SmartPtr<Ipopt::SolveStatistics> stats = app->Statistics();
  if (IsValid(stats)) result.iterations = stats->IterationCount();
  double f = 0.0;
  const bool evaluated = problem.objective(&f) && problem.max_violation(&result.max_violation);
  if (!evaluated) {
    result.converged = false;
  }
  result.objective = f;
  const bool answered = result.converged || nlp->status() == Ipopt::LOCAL_INFEASIBILITY;
  result.outcome = solve_outcome(evaluated, answered, result.max_violation, options.feasibility_tolerance, result.status);
  return result;
}

}  // namespace synth::solvers
