// Lawson-Hanson NNLS: hand problems with known solutions, KKT conditions on seeded random
// problems (well-posed, rank-deficient, degenerate), and a brute-force active-set reference.
#include "glissade/controllers/nnls.h"

#include <gtest/gtest.h>

#include <Eigen/QR>
#include <algorithm>
#include <cmath>
#include <random>

#include "controllers/qp_problems.h"

namespace glissade {
namespace {

using Dense = Eigen::MatrixXd;
using DenseVec = Eigen::VectorXd;

NnlsMatrix matrix(int m, int n, std::initializer_list<double> col_major) {
  NnlsMatrix A(m, n);
  auto it = col_major.begin();
  for (int j = 0; j < n; ++j) {
    for (int i = 0; i < m; ++i) A(i, j) = *it++;
  }
  return A;
}

using testing::vec;

double objective(const NnlsMatrix& A, const VectorT& b, const NnlsVector& x) {
  return (A * x - b).squaredNorm();
}

// Checks x >= 0, w = A^T (b - A x) <= tol everywhere and |w_j| <= tol where x_j > 0.
::testing::AssertionResult satisfiesKkt(const NnlsMatrix& A, const VectorT& b, const NnlsVector& x,
                                        double rel_tol = 1e-9) {
  if (x.size() != A.cols()) return ::testing::AssertionFailure() << "x has the wrong size";
  const double scale = std::max(1.0, A.cwiseAbs().maxCoeff()) * std::max(1.0, b.norm()) *
                       std::max(1.0, A.cwiseAbs().maxCoeff() * (x.size() ? x.cwiseAbs().maxCoeff() : 0.0));
  const double tol = rel_tol * scale;
  const NnlsVector w = A.transpose() * (b - A * x);
  for (int j = 0; j < x.size(); ++j) {
    if (!(x[j] >= 0.0)) return ::testing::AssertionFailure() << "x[" << j << "] = " << x[j] << " < 0";
    if (w[j] > tol) {
      return ::testing::AssertionFailure() << "gradient w[" << j << "] = " << w[j] << " > " << tol
                                           << " (x[j] = " << x[j] << ")";
    }
    if (x[j] > 0.0 && std::abs(w[j]) > tol) {
      return ::testing::AssertionFailure() << "x[" << j << "] = " << x[j] << " > 0 but w[j] = " << w[j];
    }
  }
  return ::testing::AssertionSuccess();
}

// The optimal value by enumerating every passive set of independent columns (small n only):
// the optimum is the least-squares solution on some passive set, with that solution >= 0.
double bruteForceOptimum(const NnlsMatrix& A, const VectorT& b) {
  const int m = static_cast<int>(A.rows());
  const int n = static_cast<int>(A.cols());
  double best = b.squaredNorm();  // x = 0
  for (unsigned mask = 1; mask < (1u << n); ++mask) {
    const int k = __builtin_popcount(mask);
    if (k > m) continue;
    Dense Ap(m, k);
    int c = 0;
    for (int j = 0; j < n; ++j) {
      if (mask & (1u << j)) Ap.col(c++) = A.col(j);
    }
    Eigen::ColPivHouseholderQR<Dense> qr(Ap);
    if (qr.rank() < k) continue;
    const DenseVec z = qr.solve(DenseVec(b));
    if (z.minCoeff() < 0.0) continue;
    best = std::min(best, (Ap * z - DenseVec(b)).squaredNorm());
  }
  return best;
}

TEST(Nnls, IdentityClampsNegativeComponents) {
  const NnlsMatrix A = NnlsMatrix::Identity(3, 3);
  NnlsVector x;
  const int iterations = solveNnls(A, vec({1.0, -2.0, 3.0}), &x);
  ASSERT_GE(iterations, 0);
  ASSERT_EQ(x.size(), 3);
  EXPECT_NEAR(x[0], 1.0, 1e-14);
  EXPECT_EQ(x[1], 0.0);
  EXPECT_NEAR(x[2], 3.0, 1e-14);
  EXPECT_EQ(iterations, 2);  // one column enters per outer iteration
}

TEST(Nnls, AllNegativeCorrelationGivesZero) {
  const NnlsMatrix A = NnlsMatrix::Identity(3, 3);
  NnlsVector x;
  EXPECT_EQ(solveNnls(A, vec({-1.0, -1.0, -0.5}), &x), 0);
  ASSERT_EQ(x.size(), 3);
  EXPECT_EQ(x.cwiseAbs().maxCoeff(), 0.0);
}

TEST(Nnls, HandProblemWithBindingConstraint) {
  // unconstrained least squares gives (2, -1); the NNLS solution is (3/2, 0)
  const NnlsMatrix A = matrix(3, 2, {1, 1, 0, 0, 1, 1});
  const VectorT b = vec({2.0, 1.0, -1.0});
  NnlsVector x;
  ASSERT_GE(solveNnls(A, b, &x), 0);
  EXPECT_NEAR(x[0], 1.5, 1e-12);
  EXPECT_EQ(x[1], 0.0);
  EXPECT_TRUE(satisfiesKkt(A, b, x));
}

TEST(Nnls, HandProblemInteriorSolution) {
  // b = A (1, 2): the unconstrained solution is feasible and exact
  const NnlsMatrix A = matrix(3, 2, {1, 2, 0, -1, 1, 3});
  const VectorT b = A * vec({1.0, 2.0});
  NnlsVector x;
  ASSERT_GE(solveNnls(A, b, &x), 0);
  EXPECT_NEAR(x[0], 1.0, 1e-12);
  EXPECT_NEAR(x[1], 2.0, 1e-12);
  EXPECT_LT(objective(A, b, x), 1e-20);
}

TEST(Nnls, HandProblemOnlySecondColumn) {
  // a1 = (1, 0.1), a2 = (0.9, 1), b = (-0.2, 1): w = A^T b = (-0.1, 0.82), so only a2 enters and
  // x = (0, a2.b / |a2|^2); then a1.r < 0 and it stays out.
  const NnlsMatrix A = matrix(2, 2, {1.0, 0.1, 0.9, 1.0});
  const VectorT b = vec({-0.2, 1.0});
  NnlsVector x;
  ASSERT_GE(solveNnls(A, b, &x), 0);
  EXPECT_TRUE(satisfiesKkt(A, b, x));
  EXPECT_NEAR(objective(A, b, x), bruteForceOptimum(A, b), 1e-12);
  // reference: x2 = a2.b / |a2|^2, x1 = 0
  EXPECT_EQ(x[0], 0.0);
  EXPECT_NEAR(x[1], (0.9 * -0.2 + 1.0) / (0.81 + 1.0), 1e-12);
}

TEST(Nnls, HandProblemColumnEntersThenLeaves) {
  // a1 = (10, 0), a2 = (0.6, 0.8), b = (0.5, 1). w = (5, 1.1): a1 enters (x1 = 0.05); then
  // r = (0, 1), w2 = 0.8: a2 enters, the passive solution (-0.025, 1.25) is infeasible, the step
  // stops where x1 hits 0 and a1 leaves; the least squares on a2 alone gives x = (0, 1.1).
  const NnlsMatrix A = matrix(2, 2, {10.0, 0.0, 0.6, 0.8});
  const VectorT b = vec({0.5, 1.0});
  NnlsVector x;
  EXPECT_EQ(solveNnls(A, b, &x), 2);
  EXPECT_EQ(x[0], 0.0);
  EXPECT_NEAR(x[1], 1.1, 1e-12);
  EXPECT_TRUE(satisfiesKkt(A, b, x));
}

TEST(Nnls, DuplicateAndOppositeColumns) {
  // a1 = a2 = e1, a3 = -e1, a4 = e2: b = (2, 3) needs only a positive multiple of e1 and e2
  const NnlsMatrix A = matrix(2, 4, {1, 0, 1, 0, -1, 0, 0, 1});
  const VectorT b = vec({2.0, 3.0});
  NnlsVector x;
  ASSERT_GE(solveNnls(A, b, &x), 0);
  EXPECT_TRUE(satisfiesKkt(A, b, x));
  EXPECT_NEAR((A * x - b).norm(), 0.0, 1e-12);
  EXPECT_NEAR(x[0] + x[1] - x[2], 2.0, 1e-12);
  EXPECT_NEAR(x[3], 3.0, 1e-12);
}

TEST(Nnls, NoColumns) {
  const NnlsMatrix A(3, 0);
  NnlsVector x;
  EXPECT_EQ(solveNnls(A, vec({1.0, 2.0, 3.0}), &x), 0);
  EXPECT_EQ(x.size(), 0);
}

TEST(Nnls, ZeroRightHandSide) {
  std::mt19937 rng(7);
  std::normal_distribution<double> g;
  NnlsMatrix A(6, 10);
  for (int j = 0; j < 10; ++j)
    for (int i = 0; i < 6; ++i) A(i, j) = g(rng);
  NnlsVector x;
  EXPECT_EQ(solveNnls(A, VectorT::Zero(6), &x), 0);
  EXPECT_EQ(x.cwiseAbs().maxCoeff(), 0.0);
}

TEST(Nnls, IterationCapReturnsMinusOneWithFeasibleX) {
  // needs three columns to enter: one outer iteration cannot finish
  const NnlsMatrix A = NnlsMatrix::Identity(3, 3);
  NnlsVector x;
  EXPECT_EQ(solveNnls(A, vec({1.0, 2.0, 3.0}), &x, 1), -1);
  ASSERT_EQ(x.size(), 3);
  EXPECT_GE(x.minCoeff(), 0.0);
  // three columns enter in three outer iterations; a fourth verifies the KKT conditions
  EXPECT_EQ(solveNnls(A, vec({1.0, 2.0, 3.0}), &x, 3), -1);
  EXPECT_EQ(solveNnls(A, vec({1.0, 2.0, 3.0}), &x, 4), 3);
  EXPECT_NEAR((x - vec({1.0, 2.0, 3.0})).norm(), 0.0, 1e-14);
}

TEST(Nnls, MaximumCapacity) {
  // kMaxTaskDim rows, kMaxLimitations columns
  std::mt19937 rng(11);
  std::normal_distribution<double> g;
  NnlsMatrix A(kMaxTaskDim, kMaxLimitations);
  for (int j = 0; j < A.cols(); ++j)
    for (int i = 0; i < A.rows(); ++i) A(i, j) = g(rng);
  VectorT b(kMaxTaskDim);
  for (int i = 0; i < b.size(); ++i) b[i] = g(rng);
  NnlsVector x;
  ASSERT_GE(solveNnls(A, b, &x), 0);
  EXPECT_TRUE(satisfiesKkt(A, b, x));
  // with 96 random columns in 6-D the cone is the whole space: the fit is exact
  EXPECT_LT((A * x - b).norm(), 1e-10);
}

enum class Kind { kGaussian, kUnitColumns, kRankDeficient, kDuplicated, kScaled };

NnlsMatrix randomMatrix(std::mt19937& rng, int m, int n, Kind kind) {
  std::normal_distribution<double> g;
  NnlsMatrix A(m, n);
  for (int j = 0; j < n; ++j)
    for (int i = 0; i < m; ++i) A(i, j) = g(rng);
  switch (kind) {
    case Kind::kGaussian:
      break;
    case Kind::kUnitColumns:
      for (int j = 0; j < n; ++j) A.col(j).normalize();
      break;
    case Kind::kRankDeficient: {
      // columns in a random subspace of dimension r < m
      const int r = std::uniform_int_distribution<int>(1, m - 1)(rng);
      Dense basis(m, r);
      for (int c = 0; c < r; ++c)
        for (int i = 0; i < m; ++i) basis(i, c) = g(rng);
      for (int j = 0; j < n; ++j) {
        DenseVec coeff(r);
        for (int c = 0; c < r; ++c) coeff[c] = g(rng);
        A.col(j) = basis * coeff;
      }
      break;
    }
    case Kind::kDuplicated: {
      for (int j = 1; j < n; ++j) {
        const int src = std::uniform_int_distribution<int>(0, j - 1)(rng);
        const int what = std::uniform_int_distribution<int>(0, 3)(rng);
        if (what == 0) A.col(j) = A.col(src);
        if (what == 1) A.col(j) = -A.col(src);
        if (what == 2) A.col(j) = 2.5 * A.col(src);
      }
      break;
    }
    case Kind::kScaled:
      for (int j = 0; j < n; ++j) A.col(j) *= std::pow(10.0, std::uniform_real_distribution<double>(-3, 3)(rng));
      break;
  }
  return A;
}

TEST(Nnls, RandomProblemsSatisfyKkt) {
  std::mt19937 rng(20240611);
  std::normal_distribution<double> g;
  int checked = 0;
  int with_leaving = 0;
  for (Kind kind : {Kind::kGaussian, Kind::kUnitColumns, Kind::kRankDeficient, Kind::kDuplicated,
                    Kind::kScaled}) {
    for (int trial = 0; trial < 1000; ++trial) {
      const int m = trial % 2 == 0 ? 3 : 6;
      const int n = std::uniform_int_distribution<int>(1, 20)(rng);
      const NnlsMatrix A = randomMatrix(rng, m, n, kind);
      VectorT b(m);
      for (int i = 0; i < m; ++i) b[i] = g(rng);
      NnlsVector x;
      const int iterations = solveNnls(A, b, &x);
      ASSERT_GE(iterations, 0) << "kind " << static_cast<int>(kind) << " trial " << trial;
      // a scaled problem needs a tolerance relative to its column norms
      const double rel_tol = kind == Kind::kScaled ? 1e-7 : 1e-9;
      ASSERT_TRUE(satisfiesKkt(A, b, x, rel_tol))
          << "kind " << static_cast<int>(kind) << " trial " << trial << " m " << m << " n " << n;
      // never worse than x = 0
      ASSERT_LE(objective(A, b, x), b.squaredNorm() * (1 + 1e-12));
      ++checked;
      if (iterations > (x.array() > 0.0).count()) ++with_leaving;
    }
  }
  EXPECT_EQ(checked, 5000);
  // the inner loop (a passive column leaving again) was exercised
  EXPECT_GT(with_leaving, 50);
}

TEST(Nnls, RandomProblemsMatchBruteForceOptimum) {
  std::mt19937 rng(99);
  std::normal_distribution<double> g;
  for (int trial = 0; trial < 1500; ++trial) {
    const int m = trial % 2 == 0 ? 3 : 6;
    const int n = std::uniform_int_distribution<int>(1, 10)(rng);
    const Kind kind = static_cast<Kind>(trial % 4);  // not kScaled: brute force rank tests
    const NnlsMatrix A = randomMatrix(rng, m, n, kind);
    VectorT b(m);
    for (int i = 0; i < m; ++i) b[i] = g(rng);
    NnlsVector x;
    ASSERT_GE(solveNnls(A, b, &x), 0);
    const double ref = bruteForceOptimum(A, b);
    ASSERT_NEAR(objective(A, b, x), ref, 1e-9 * std::max(1.0, b.squaredNorm()))
        << "trial " << trial << " m " << m << " n " << n;
  }
}

TEST(Nnls, NearlyParallelColumns) {
  // columns that differ by tiny angles: the passive least squares is badly conditioned
  std::mt19937 rng(5);
  std::normal_distribution<double> g;
  for (int trial = 0; trial < 500; ++trial) {
    const int m = trial % 2 == 0 ? 3 : 6;
    const int n = std::uniform_int_distribution<int>(2, 12)(rng);
    NnlsMatrix A(m, n);
    VectorT base(m);
    for (int i = 0; i < m; ++i) base[i] = g(rng);
    for (int j = 0; j < n; ++j) {
      const double eps = std::pow(10.0, -std::uniform_int_distribution<int>(3, 10)(rng));
      for (int i = 0; i < m; ++i) A(i, j) = base[i] + eps * g(rng);
      A.col(j).normalize();
    }
    VectorT b(m);
    for (int i = 0; i < m; ++i) b[i] = g(rng);
    NnlsVector x;
    const int iterations = solveNnls(A, b, &x);
    ASSERT_GE(iterations, 0) << "trial " << trial;
    ASSERT_GE(x.minCoeff(), 0.0);
    // the optimal residual is unique even when x is not: compare it with the fit on the best
    // single column and with x = 0 (the optimum can only be better)
    double single = b.squaredNorm();
    for (int j = 0; j < n; ++j) {
      const double c = std::max(0.0, A.col(j).dot(b));
      single = std::min(single, (b - c * A.col(j)).squaredNorm());
    }
    ASSERT_LE(objective(A, b, x), single + 1e-9) << "trial " << trial;
    const NnlsVector w = A.transpose() * (b - A * x);
    ASSERT_LE(w.maxCoeff(), 1e-7) << "trial " << trial;
  }
}

TEST(Nnls, NearlyDependentColumnsDoNotCycle) {
  // the QP filter's structure: unit columns p, -p and copies of +-p tilted by tiny angles. A
  // column that is numerically in the span of the passive ones must be rejected, not taken
  // with a zero step and dropped again until the iteration cap.
  std::mt19937 rng(21);
  std::normal_distribution<double> g;
  for (int trial = 0; trial < 2000; ++trial) {
    const int m = trial % 2 == 0 ? 3 : 6;
    const int n = std::uniform_int_distribution<int>(2, 20)(rng);
    const double eps = std::pow(10.0, -std::uniform_int_distribution<int>(5, 10)(rng));
    VectorT p(m);
    for (int i = 0; i < m; ++i) p[i] = g(rng);
    p.normalize();
    NnlsMatrix A(m, n);
    for (int j = 0; j < n; ++j) {
      const int what = std::uniform_int_distribution<int>(0, 3)(rng);
      VectorT c = what % 2 == 0 ? p : VectorT(-p);
      if (what >= 2) {
        for (int i = 0; i < m; ++i) c[i] += eps * g(rng);
      }
      A.col(j) = c / c.norm();
    }
    VectorT b(m);
    for (int i = 0; i < m; ++i) b[i] = g(rng);
    NnlsVector x;
    const int iterations = solveNnls(A, b, &x);
    ASSERT_GE(iterations, 0) << "trial " << trial << " eps " << eps;
    ASSERT_LE(iterations, 2 * n) << "trial " << trial;
    ASSERT_GE(x.minCoeff(), 0.0);
    // the gradient is at most the solver's stopping tolerance (1e-12 |A| |b|) plus the rounding
    // noise of forming b - A x here (x reaches ~1/eps)
    const NnlsVector w = A.transpose() * (b - A * x);
    ASSERT_LE(w.maxCoeff(), 1e-11 * b.norm() + 1e-14 * x.lpNorm<1>()) << "trial " << trial;
  }
}

TEST(Nnls, SolutionScalesWithTheRightHandSide) {
  // NNLS is positively homogeneous in b: x(s b) = s x(b), for tiny and large s alike
  std::mt19937 rng(31);
  std::normal_distribution<double> g;
  for (int trial = 0; trial < 500; ++trial) {
    const int m = trial % 2 == 0 ? 3 : 6;
    const int n = std::uniform_int_distribution<int>(1, 20)(rng);
    const NnlsMatrix A = randomMatrix(rng, m, n, Kind::kUnitColumns);
    VectorT b(m);
    for (int i = 0; i < m; ++i) b[i] = g(rng);
    NnlsVector x;
    ASSERT_GE(solveNnls(A, b, &x), 0);
    for (double s : {1e-15, 1e-9, 1e-3, 1e4, 1e8}) {
      NnlsVector xs;
      ASSERT_GE(solveNnls(A, VectorT(s * b), &xs), 0);
      ASSERT_LT((xs - s * x).norm(), 1e-9 * s * std::max(1.0, x.norm()))
          << "trial " << trial << " scale " << s;
    }
  }
}

}  // namespace
}  // namespace glissade
