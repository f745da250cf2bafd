// DampedInverse: the damped pseudo-inverse against its closed form J^T (J J^T + lambda^2 I)^-1,
// and the warm-started SVD against a cold one along trajectories built from known singular
// values (through a singularity, across a change of dimensions, after a jump).
#include "glissade/controllers/damped_inverse.h"

#include <cmath>
#include <random>

#include <Eigen/QR>
#include <gtest/gtest.h>

namespace glissade {
namespace {

// An orthogonal matrix from a seeded Gaussian matrix's QR.
Eigen::MatrixXd randomOrthogonal(int n, std::mt19937_64* rng) {
  std::normal_distribution<double> normal;
  Eigen::MatrixXd A(n, n);
  for (int i = 0; i < A.size(); ++i) A.data()[i] = normal(*rng);
  Eigen::HouseholderQR<Eigen::MatrixXd> qr(A);
  return qr.householderQ() * Eigen::MatrixXd::Identity(n, n);
}

// A skew-symmetric matrix with Gaussian entries.
Eigen::MatrixXd randomSkew(int n, std::mt19937_64* rng) {
  std::normal_distribution<double> normal;
  Eigen::MatrixXd A(n, n);
  for (int i = 0; i < A.size(); ++i) A.data()[i] = normal(*rng);
  return 0.5 * (A - A.transpose());
}

// J = U diag(s) V^T (rows x cols, s of length min(rows, cols)).
MatrixTQ withSingularValues(const Eigen::MatrixXd& U, const Eigen::VectorXd& s,
                            const Eigen::MatrixXd& V) {
  Eigen::MatrixXd S = Eigen::MatrixXd::Zero(U.cols(), V.cols());
  for (int i = 0; i < s.size(); ++i) S(i, i) = s[i];
  return U * S * V.transpose();
}

// The damped pseudo-inverse in closed form, independent of any SVD: J^T (J J^T + lambda^2 I)^-1,
// or (J^T J + lambda^2 I)^-1 J^T for a J with more rows than columns (the same matrix, where
// J J^T is singular).
Eigen::MatrixXd closedFormInverse(const MatrixTQ& J, double lambda) {
  const Eigen::MatrixXd Jd = J;
  if (J.rows() > J.cols()) {
    const Eigen::MatrixXd A =
        Jd.transpose() * Jd + lambda * lambda * Eigen::MatrixXd::Identity(J.cols(), J.cols());
    return A.inverse() * Jd.transpose();
  }
  const Eigen::MatrixXd A =
      Jd * Jd.transpose() + lambda * lambda * Eigen::MatrixXd::Identity(J.rows(), J.rows());
  return Jd.transpose() * A.inverse();
}

// Checks `inverse` (after compute(J)) against the closed form and the known singular values.
void expectFactorisationOf(const MatrixTQ& J, const DampedInverse& inverse, double sigma_min,
                           double sigma_max) {
  ASSERT_EQ(inverse.inverse().rows(), J.cols());
  ASSERT_EQ(inverse.inverse().cols(), J.rows());
  EXPECT_NEAR(inverse.sigmaMin(), sigma_min, 1e-12);
  if (sigma_min > 1e-6) {
    EXPECT_NEAR(inverse.conditionNumber(), sigma_max / sigma_min,
                1e-9 * sigma_max / sigma_min);
  }
  const Eigen::MatrixXd expected = closedFormInverse(J, inverse.lambda());
  const double scale = std::max(1.0, expected.norm());
  EXPECT_LT((Eigen::MatrixXd(inverse.inverse()) - expected).norm(), 1e-10 * scale);
  // J v_min = sigma_min u_min, both unit
  EXPECT_NEAR(inverse.uMin().norm(), 1.0, 1e-12);
  EXPECT_NEAR(inverse.vMin().norm(), 1.0, 1e-12);
  EXPECT_LT((J * inverse.vMin() - inverse.sigmaMin() * inverse.uMin()).norm(), 1e-12);
  // and u_min a left singular vector: J^T u_min = sigma_min v_min (a zero singular value's u_min
  // is orthogonal to J's range)
  EXPECT_LT((J.transpose() * inverse.uMin() - inverse.sigmaMin() * inverse.vMin()).norm(), 1e-12);
}

TEST(DampedInverse, MatchesTheClosedFormWithAndWithoutDamping) {
  std::mt19937_64 rng(7);
  DampingParameters params;
  for (const auto& [rows, cols] : {std::pair{6, 6}, {3, 3}, {6, 7}, {3, 6}, {6, 8}, {6, 3}, {6, 4}}) {
    const int r = std::min(rows, cols);
    for (const double smallest : {0.5, params.sigma_threshold * 0.5, 0.0}) {
      Eigen::VectorXd s = Eigen::VectorXd::LinSpaced(r, 2.0, 0.7);
      s[r - 1] = smallest;
      const MatrixTQ J = withSingularValues(randomOrthogonal(rows, &rng), s,
                                            randomOrthogonal(cols, &rng));
      DampedInverse inverse(params);
      inverse.compute(J);
      SCOPED_TRACE(testing::Message() << rows << "x" << cols << ", sigma_min " << smallest);
      expectFactorisationOf(J, inverse, smallest, 2.0);
      if (smallest >= params.sigma_threshold) {
        EXPECT_EQ(inverse.lambda(), 0.0);
      }
      if (smallest == 0.0) {
        EXPECT_NEAR(inverse.lambda(), params.lambda_max, 1e-15);
      }
    }
  }
}

// J(t) = U(t) diag(s(t)) V(t)^T with bases turning a little every tick and the smallest
// singular value |t - 1| passing through zero at t = 1 (and crossing the others on the way): the warm-started inverse, computed
// tick after tick, agrees with a cold one computed afresh at every tick, past the periodic
// cold start and through the singularity.
TEST(DampedInverse, WarmStartAgreesWithAColdStartAlongATrajectory) {
  std::mt19937_64 rng(11);
  for (const auto& [rows, cols] : {std::pair{6, 6}, {3, 3}, {6, 7}}) {
    const int r = std::min(rows, cols);
    const Eigen::MatrixXd U0 = randomOrthogonal(rows, &rng);
    const Eigen::MatrixXd V0 = randomOrthogonal(cols, &rng);
    // small rotations per tick: exp of fixed skew-symmetric generators
    const Eigen::MatrixXd Gu = randomSkew(rows, &rng), Gv = randomSkew(cols, &rng);
    DampedInverse warm;
    const int ticks = 2 * DampedInverse::kColdStartEvery + 300;
    const double dt = 2.0 / ticks;
    for (int k = 0; k <= ticks; ++k) {
      const double t = k * dt;
      // Cayley transforms: orthogonal to rounding for any generator
      auto cayley = [](const Eigen::MatrixXd& G) {
        const Eigen::MatrixXd I = Eigen::MatrixXd::Identity(G.rows(), G.cols());
        return Eigen::MatrixXd((I - G).inverse() * (I + G));
      };
      Eigen::VectorXd s = Eigen::VectorXd::LinSpaced(r, 1.5 + 0.2 * std::sin(t), 0.4);
      s[r - 1] = std::abs(t - 1.0);
      const MatrixTQ J = withSingularValues(U0 * cayley(0.3 * t * Gu), s, V0 * cayley(0.2 * t * Gv));
      warm.compute(J);
      DampedInverse cold;
      cold.compute(J);
      SCOPED_TRACE(testing::Message() << rows << "x" << cols << ", tick " << k);
      expectFactorisationOf(J, warm, s.minCoeff(), s.maxCoeff());
      EXPECT_NEAR(warm.lambda(), cold.lambda(), 1e-12);
      EXPECT_LT((warm.inverse() - cold.inverse()).norm(), 1e-10 * std::max(1.0, cold.inverse().norm()));
      if (HasFailure()) return;
    }
  }
}

TEST(DampedInverse, AChangeOfDimensionsOrAJumpIsFactorisedCorrectly) {
  std::mt19937_64 rng(13);
  DampedInverse inverse;
  for (int round = 0; round < 3; ++round) {
    for (const auto& [rows, cols] : {std::pair{6, 6}, {3, 3}, {6, 7}, {6, 7}, {3, 6}, {6, 6}}) {
      const int r = std::min(rows, cols);
      const Eigen::VectorXd s = Eigen::VectorXd::LinSpaced(r, 3.0, 0.2);
      const MatrixTQ J = withSingularValues(randomOrthogonal(rows, &rng), s,
                                            randomOrthogonal(cols, &rng));
      inverse.compute(J);
      SCOPED_TRACE(testing::Message() << rows << "x" << cols << ", round " << round);
      expectFactorisationOf(J, inverse, 0.2, 3.0);
    }
    inverse.reset();
  }
}

}  // namespace
}  // namespace glissade
