// StaircaseLu against Eigen's dense LU with full pivoting on the same matrix assembled
// densely: random blocks of several shapes, blocks that force row interchanges, and
// singular matrices.
#include "core/bvp/StaircaseLu.hpp"

#include <Eigen/LU>
#include <Eigen/SVD>
#include <gtest/gtest.h>

#include <random>
#include <vector>

using namespace payload::bvp;

namespace {

struct Staircase {
  int d, p, intervals;
  Eigen::MatrixXd Ga, Gb;
  std::vector<Eigen::MatrixXd> A, B;

  // Row order [Ga; A_0 B_0; …; Gb], columns y_0 … y_N.
  Eigen::MatrixXd dense() const {
    const int size = d * (intervals + 1);
    Eigen::MatrixXd M = Eigen::MatrixXd::Zero(size, size);
    M.block(0, 0, p, d) = Ga;
    for (int k = 0; k < intervals; ++k) {
      M.block(p + d * k, d * k, d, d) = A[static_cast<size_t>(k)];
      M.block(p + d * k, d * (k + 1), d, d) = B[static_cast<size_t>(k)];
    }
    M.block(p + d * intervals, d * intervals, d - p, d) = Gb;
    return M;
  }
  bool factor(StaircaseLu& lu) const {
    lu.resize(d, p, intervals);
    lu.setBoundary(Ga, Gb);
    for (int k = 0; k < intervals; ++k) lu.setInterval(k, A[static_cast<size_t>(k)], B[static_cast<size_t>(k)]);
    return lu.factor();
  }
};

Staircase randomStaircase(int d, int p, int intervals, std::mt19937& rng, double diagonalScale = 1.0) {
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  auto random = [&](int rows, int cols) {
    Eigen::MatrixXd m(rows, cols);
    for (int c = 0; c < cols; ++c)
      for (int r = 0; r < rows; ++r) m(r, c) = u(rng);
    return m;
  };
  Staircase s{d, p, intervals, random(p, d), random(d - p, d), {}, {}};
  for (int k = 0; k < intervals; ++k) {
    // Collocation-like blocks: −I + small and I + small; diagonalScale = 0 removes the
    // identity so that the largest entries are off the diagonal (row interchanges).
    s.A.push_back(-diagonalScale * Eigen::MatrixXd::Identity(d, d) + 0.3 * random(d, d));
    s.B.push_back(diagonalScale * Eigen::MatrixXd::Identity(d, d) + 0.3 * random(d, d));
  }
  return s;
}

void expectSolvesLikeDenseLu(const Staircase& s, std::mt19937& rng) {
  StaircaseLu lu;
  ASSERT_TRUE(s.factor(lu));
  const Eigen::MatrixXd M = s.dense();
  const Eigen::FullPivLU<Eigen::MatrixXd> reference(M);
  ASSERT_TRUE(reference.isInvertible());
  const Eigen::VectorXd sigma = Eigen::JacobiSVD<Eigen::MatrixXd>(M).singularValues();
  const double condition = sigma(0) / sigma(sigma.size() - 1);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  for (int trial = 0; trial < 3; ++trial) {
    Eigen::VectorXd b(M.rows());
    for (Eigen::Index i = 0; i < b.size(); ++i) b(i) = u(rng);
    Eigen::VectorXd x(M.rows());
    lu.solve(b.data(), x.data());
    const Eigen::VectorXd expected = reference.solve(b);
    // Forward error within the condition number's reach; backward error at round-off.
    EXPECT_LT((x - expected).norm(), 1e-14 * condition * expected.norm()) << "d " << s.d << " p " << s.p;
    EXPECT_LT((M * x - b).norm(), 1e-13 * M.norm() * x.norm()) << "d " << s.d << " p " << s.p;
  }
}

TEST(StaircaseLu, SolvesLikeDenseLuForSeveralShapes) {
  std::mt19937 rng(7);
  for (int d : {1, 2, 4, 8, 12}) {
    for (int p : {0, d / 2, d}) {
      for (int intervals : {1, 2, 9}) expectSolvesLikeDenseLu(randomStaircase(d, p, intervals, rng), rng);
    }
  }
}

TEST(StaircaseLu, PivotsWhenTheDiagonalIsSmall) {
  std::mt19937 rng(11);
  for (int p : {0, 3, 6}) expectSolvesLikeDenseLu(randomStaircase(6, p, 7, rng, 0.0), rng);
  // The compile-time sizes (d = 4n, p = 2n: StaircaseLu.cpp) with interchanges too.
  for (int d : {4, 8, 12, 24}) expectSolvesLikeDenseLu(randomStaircase(d, d / 2, 7, rng, 0.0), rng);
  // A zero on every panel diagonal position: without row interchanges the first pivot is 0.
  Staircase s = randomStaircase(4, 2, 5, rng);
  s.Ga(0, 0) = 0.0;
  s.Ga(1, 0) = 0.0;
  for (auto& A : s.A) A.row(0).setZero();
  expectSolvesLikeDenseLu(s, rng);
}

TEST(StaircaseLu, RefusesSingularAndNonFiniteMatrices) {
  std::mt19937 rng(3);
  Staircase s = randomStaircase(4, 2, 6, rng);
  // A node's unknown that no row involves: column 2 of y_3 zero everywhere.
  s.A[3].col(2).setZero();
  s.B[2].col(2).setZero();
  StaircaseLu lu;
  EXPECT_FALSE(s.factor(lu));
  Staircase t = randomStaircase(4, 2, 6, rng);
  t.B[4](1, 1) = std::nan("");
  EXPECT_FALSE(t.factor(lu));
}

}  // namespace
