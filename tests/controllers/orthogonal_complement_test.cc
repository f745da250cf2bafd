// Modified Gram-Schmidt on [M I]: the thesis's worked example (eq. 3.17-3.21) and properties.
#include "glissade/controllers/orthogonal_complement.h"

#include <gtest/gtest.h>

#include <random>

namespace glissade {
namespace {

TEST(OrthogonalComplement, ThesisExample) {
  // eq. 3.17: three limitations of rank 2 in 6-D
  const double a = 0.5774, b = 0.4082;
  Eigen::Matrix<double, 6, 3> M;
  M << a, 0, b,
       0, a, b,
       a, 0, b,
       0, a, b,
       a, 0, b,
       0, a, b;
  SlidingBasis U;
  const int k = orthogonalComplement(M.data(), 6, 3, &U, 1e-3);
  ASSERT_EQ(k, 4);  // 6-D space minus rank 2
  // eq. 3.21
  Eigen::Matrix<double, 6, 4> expected;
  expected << 0.8165, 0, 0, 0,
              0, 0.8165, 0, 0,
              -0.4082, 0, 0.7071, 0,
              0, -0.4082, 0, 0.7071,
              -0.4082, 0, -0.7071, 0,
              0, -0.4082, 0, -0.7071;
  EXPECT_LT((U - expected).cwiseAbs().maxCoeff(), 1e-4) << U;
}

TEST(OrthogonalComplement, ThirdColumnOfTheExample) {
  // eq. 3.19-3.20: e1 minus its projection on the first limitation, before normalisation
  const double a = 0.5774;
  Eigen::Matrix<double, 6, 1> l1;
  l1 << a, 0, a, 0, a, 0;
  Eigen::Matrix<double, 6, 1> e1 = Eigen::Matrix<double, 6, 1>::Unit(0);
  const Eigen::Matrix<double, 6, 1> u3 = e1 - l1.dot(e1) / l1.squaredNorm() * l1;
  Eigen::Matrix<double, 6, 1> expected;
  expected << 0.6666, 0, -0.3333, 0, -0.3333, 0;
  EXPECT_LT((u3 - expected).cwiseAbs().maxCoeff(), 1e-4);
  SlidingBasis U;
  orthogonalComplement(l1.data(), 6, 1, &U);
  EXPECT_LT((U.col(0) - u3.normalized()).cwiseAbs().maxCoeff(), 1e-12);
}

// A random set of normals for trial `trial`: 3-D or 6-D, 0 to dim + 2 of them, the second a
// multiple of the first in every third trial.
Eigen::MatrixXd randomNormals(int trial, std::mt19937* rng) {
  std::normal_distribution<double> g;
  const int dim = trial % 2 ? 6 : 3;
  const int count = std::uniform_int_distribution<int>(0, dim + 2)(*rng);
  Eigen::MatrixXd M(dim, count);
  for (int j = 0; j < count; ++j) {
    for (int i = 0; i < dim; ++i) M(i, j) = g(*rng);
  }
  if (count >= 2 && trial % 3 == 0) M.col(1) = 2.0 * M.col(0);  // a dependent column
  return M;
}

TEST(OrthogonalComplement, RandomSetsGiveAnOrthonormalComplement) {
  std::mt19937 rng(11);
  for (int trial = 0; trial < 2000; ++trial) {
    const Eigen::MatrixXd M = randomNormals(trial, &rng);
    const int dim = static_cast<int>(M.rows()), count = static_cast<int>(M.cols());
    SlidingBasis U;
    const int k = orthogonalComplement(M.data(), dim, count, &U);
    const int rank = count == 0 ? 0 : static_cast<int>(Eigen::FullPivLU<Eigen::MatrixXd>(M).rank());
    ASSERT_EQ(k, dim - rank);
    if (k == 0) continue;
    EXPECT_LT((U.transpose() * U - Eigen::MatrixXd::Identity(k, k)).norm(), 1e-10);
    if (count > 0) {
      EXPECT_LT((M.transpose() * U).cwiseAbs().maxCoeff(), 1e-10);
    }
  }
}

// The TR-TR step from the normals' basis alone is the thesis's U U^T v, with U from [M I].
TEST(OrthogonalComplement, ProjectionIsUUTransposeOfTheCommand) {
  std::mt19937 rng(12);
  std::normal_distribution<double> g;
  int full = 0, dependent = 0;
  for (int trial = 0; trial < 2000; ++trial) {
    const Eigen::MatrixXd M = randomNormals(trial, &rng);
    const int dim = static_cast<int>(M.rows()), count = static_cast<int>(M.cols());
    dependent += count >= 2 && trial % 3 == 0;
    VectorT v(dim);
    for (int i = 0; i < dim; ++i) v[i] = g(rng);
    SlidingBasis U;
    const int k = orthogonalComplement(M.data(), dim, count, &U);
    const VectorT expected = k == 0 ? VectorT(VectorT::Zero(dim)) : VectorT(U * (U.transpose() * v));
    const VectorT projected = projectOnComplement(M.data(), dim, count, v);
    ASSERT_EQ(projected.size(), dim);
    EXPECT_LT((projected - expected).norm(), 1e-12 * v.norm()) << "trial " << trial;
    if (k == 0) {
      EXPECT_TRUE((projected.array() == 0.0).all()) << "trial " << trial;  // exactly: the arm stops
      ++full;
    }
    if (count == 0) {
      EXPECT_TRUE((projected.array() == v.array()).all());
    }
  }
  EXPECT_GT(full, 100);
  EXPECT_GT(dependent, 300);
}

}  // namespace
}  // namespace glissade
