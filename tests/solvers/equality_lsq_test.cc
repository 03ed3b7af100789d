#include "solvers/equality_lsq.h"

#include <random>

#include <gtest/gtest.h>

namespace synth::solvers {
namespace {

Eigen::MatrixXd random_matrix(std::mt19937& rng, int r, int c) {
  std::normal_distribution<double> n(0.0, 1.0);
  Eigen::MatrixXd m(r, c);
  for (int i = 0; i < r; ++i)
    for (int j = 0; j < c; ++j) m(i, j) = n(rng);
  return m;
}

// Brute force: the KKT system [2 A^T W A, C^T; C, 0] [x; l] = [2 A^T W b; d], full-pivot LU.
Eigen::VectorXd kkt_solution(const Eigen::MatrixXd& A, const Eigen::VectorXd& b, const Eigen::MatrixXd& C,
                             const Eigen::VectorXd& d, const Eigen::VectorXd& w) {
  const int n = static_cast<int>(A.cols()), m = static_cast<int>(C.rows());
  Eigen::MatrixXd K = Eigen::MatrixXd::Zero(n + m, n + m);
  K.topLeftCorner(n, n) = 2.0 * A.transpose() * w.asDiagonal() * A;
  K.topRightCorner(n, m) = C.transpose();
  K.bottomLeftCorner(m, n) = C;
  Eigen::VectorXd rhs(n + m);
  rhs << 2.0 * A.transpose() * w.asDiagonal() * b, d;
  return K.fullPivLu().solve(rhs).head(n);
}

TEST(EqualityLsq, MatchesBruteForceKktOnRandomProblems) {
  std::mt19937 rng(7);
  std::uniform_int_distribution<int> cols(2, 12);
  std::uniform_real_distribution<double> weight(0.1, 5.0);
  for (int trial = 0; trial < 200; ++trial) {
    const int n = cols(rng);
    const int m = std::uniform_int_distribution<int>(0, n - 1)(rng);
    const int rows = n + std::uniform_int_distribution<int>(0, 20)(rng);
    const Eigen::MatrixXd A = random_matrix(rng, rows, n), C = random_matrix(rng, m, n);
    const Eigen::VectorXd b = random_matrix(rng, rows, 1), d = random_matrix(rng, m, 1);
    Eigen::VectorXd w(rows);
    for (int i = 0; i < rows; ++i) w(i) = weight(rng);
    const EqualityLsqResult r = solve_equality_lsq(A, b, C, d, trial % 2 ? w : Eigen::VectorXd());
    ASSERT_TRUE(r.ok) << r.message;
    const Eigen::VectorXd ref = kkt_solution(A, b, C, d, trial % 2 ? w : Eigen::VectorXd::Ones(rows));
    EXPECT_LT((r.x - ref).norm(), 1e-8 * (1.0 + ref.norm())) << "trial " << trial;
    EXPECT_LT(r.constraint_residual, 1e-10);
    EXPECT_EQ(r.free_dimension, n - m);
  }
}

TEST(EqualityLsq, OptimumIsNotImprovedByFeasibleSteps) {
  std::mt19937 rng(3);
  const Eigen::MatrixXd A = random_matrix(rng, 30, 6), C = random_matrix(rng, 2, 6);
  const Eigen::VectorXd b = random_matrix(rng, 30, 1), d = random_matrix(rng, 2, 1);
  const EqualityLsqResult r = solve_equality_lsq(A, b, C, d);
  ASSERT_TRUE(r.ok);
  const Eigen::MatrixXd Z = C.fullPivLu().kernel();
  for (int k = 0; k < Z.cols(); ++k) {
    for (double s : {-1e-3, 1e-3}) {
      const Eigen::VectorXd x = r.x + s * Z.col(k);
      EXPECT_GT((A * x - b).squaredNorm(), r.objective);
    }
  }
}

TEST(EqualityLsq, ReportsDependentConstraintsAndUnderdeterminedData) {
  Eigen::MatrixXd C(2, 3);
  C << 1, 2, 3, 2, 4, 6;
  const Eigen::MatrixXd A = Eigen::MatrixXd::Identity(3, 3);
  const EqualityLsqResult dep = solve_equality_lsq(A, Eigen::VectorXd::Ones(3), C, Eigen::VectorXd::Ones(2));
  EXPECT_FALSE(dep.ok);
  EXPECT_NE(dep.message.find("dependent"), std::string::npos);
  Eigen::MatrixXd A2(1, 3);
  A2 << 1, 1, 1;
  const EqualityLsqResult under =
      solve_equality_lsq(A2, Eigen::VectorXd::Ones(1), C.topRows(1), Eigen::VectorXd::Ones(1));
  EXPECT_FALSE(under.ok);
  EXPECT_NE(under.message.find("do not determine"), std::string::npos);
}

}  // namespace
}  // namespace synth::solvers
