#pragma once
// Equality-constrained linear least squares:
//   minimize ||W^(1/2) (A c - b)||^2  subject to  C c = d,
// solved by the null-space method with orthogonal factorizations only (no
// normal equations): a rank-revealing QR of C^T gives a particular solution
// and an orthonormal basis Z of the null space of C, then a rank-revealing
// QR of W^(1/2) A Z gives the free part.
#include <string>

#include <Eigen/Dense>

namespace synth::solvers {

struct EqualityLsqResult {
  bool ok = false;
  std::string message;          // why not, when !ok
  Eigen::VectorXd x;            // the minimizer
  double objective = 0.0;       // ||W^(1/2) (A x - b)||^2
  double constraint_residual = 0.0;  // max |C x - d|
  int free_dimension = 0;       // columns of Z
  double condition = 0.0;       // of the reduced matrix W^(1/2) A Z (2-norm estimate from R)
};

// `weights` may be empty (all ones); otherwise one non-negative weight per row of A.
EqualityLsqResult solve_equality_lsq(const Eigen::MatrixXd& A, const Eigen::VectorXd& b,
                                     const Eigen::MatrixXd& C, const Eigen::VectorXd& d,
                                     const Eigen::VectorXd& weights = Eigen::VectorXd());

}  // namespace synth::solvers
