#include "solvers/equality_lsq.h"

#include <cmath>

namespace synth::solvers {
namespace {

// Relative threshold below which a pivot of R counts as zero.
constexpr double kRankTolerance = 1e-12;

}  // namespace

EqualityLsqResult solve_equality_lsq(const Eigen::MatrixXd& A, const Eigen::VectorXd& b, const Eigen::MatrixXd& C,
                                     const Eigen::VectorXd& d, const Eigen::VectorXd& weights) {
  EqualityLsqResult r;
  const Eigen::Index n = A.cols(), m = C.rows();
  if (b.size() != A.rows() || C.cols() != n || d.size() != m || (weights.size() != 0 && weights.size() != A.rows())) {
    r.message = "dimension mismatch";
    return r;
  }
  if ((weights.array() < 0.0).any() || !weights.allFinite() || !A.allFinite() || !b.allFinite() ||
      !C.allFinite() || !d.allFinite()) {
    r.message = "non-finite data or negative weight";
    return r;
  }
  Eigen::VectorXd sw = weights.size() ? Eigen::VectorXd(weights.array().sqrt()) : Eigen::VectorXd::Ones(A.rows());

  // C^T P = Q R: Q = [Q1 Q2], Q1 spans the row space of C, Q2 its null space.
  Eigen::VectorXd xp = Eigen::VectorXd::Zero(n);
  Eigen::MatrixXd Z = Eigen::MatrixXd::Identity(n, n);
  if (m > 0) {
    Eigen::ColPivHouseholderQR<Eigen::MatrixXd> qc(C.transpose());
    qc.setThreshold(kRankTolerance);
    if (qc.rank() < m) {
      r.message = "the " + std::to_string(m) + " constraints are linearly dependent (rank " +
                  std::to_string(qc.rank()) + ")";
      return r;
    }
    const Eigen::MatrixXd Q = qc.householderQ() * Eigen::MatrixXd::Identity(n, n);
    // C x = d with x = Q1 y: (P R^T) y = d, i.e. R^T y = P^T d.
    const Eigen::MatrixXd R = qc.matrixR().topLeftCorner(m, m).template triangularView<Eigen::Upper>();
    const Eigen::VectorXd pd = qc.colsPermutation().transpose() * d;
    const Eigen::VectorXd y = R.transpose().triangularView<Eigen::Lower>().solve(pd);
    xp = Q.leftCols(m) * y;
    Z = Q.rightCols(n - m);
  }
  r.free_dimension = static_cast<int>(Z.cols());
  Eigen::VectorXd z = Eigen::VectorXd::Zero(Z.cols());
  if (Z.cols() > 0) {
    const Eigen::MatrixXd AZ = sw.asDiagonal() * (A * Z);
    const Eigen::VectorXd rhs = sw.asDiagonal() * (b - A * xp);
    Eigen::ColPivHouseholderQR<Eigen::MatrixXd> qa(AZ);
    qa.setThreshold(kRankTolerance);
    if (qa.rank() < Z.cols()) {
      r.message = "the data do not determine the fit: " + std::to_string(Z.cols()) +
                  " free coefficients but rank " + std::to_string(qa.rank());
      return r;
    }
    z = qa.solve(rhs);
    const Eigen::VectorXd diag = qa.matrixR().diagonal().cwiseAbs();
    r.condition = diag.maxCoeff() / diag.minCoeff();
  }
  r.x = xp + Z * z;
  r.objective = (sw.asDiagonal() * (A * r.x - b)).squaredNorm();
  r.constraint_residual = m > 0 ? (C * r.x - d).cwiseAbs().maxCoeff() : 0.0;
  r.ok = std::isfinite(r.objective);
  if (!r.ok) r.message = "non-finite solution";
  return r;
}

}  // namespace synth::solvers
