// QpFilter: the exact projection of the command on the admissible cone {v : n_i . v >= 0}.
// Closed-form cases, degenerate normal sets, statuses, a brute-force active-set reference and
// a KKT certificate on seeded random problems. (The cross-check against ALGLIB's QP solver is
// tests/extra/qp_alglib_test.cc.)
#include "controllers/qp_problems.h"
#include "glissade/controllers/qp_filter.h"

#include <gtest/gtest.h>

#include <Eigen/QR>
#include <algorithm>
#include <cmath>
#include <memory>
#include <random>
#include <vector>

namespace glissade {
namespace {

using testing::makeSet;
using testing::randomUnit;
using testing::randomVector;
using Result = testing::QpResult;

// Runs QpFilter once.
Result runFilter(int dim, const std::vector<VectorT>& normals, const VectorT& u) {
  return testing::runQp(dim, normals, u);
}

using Dense = Eigen::MatrixXd;
using DenseVec = Eigen::VectorXd;

VectorT unit(int dim, int axis, double sign = 1.0) {
  VectorT v = VectorT::Zero(dim);
  v[axis] = sign;
  return v;
}

// Projection on a polyhedral cone, by enumeration: the projection is the projection of u on the
// subspace {n_i . v = 0, i in S} of its active set S; every such candidate that is feasible is
// in the cone, so the nearest feasible candidate is the projection. S ranges over subsets of at
// most `dim` normals (a larger set spans the same subspace as one of its subsets).
VectorT bruteForceProjection(int dim, const std::vector<VectorT>& normals, const VectorT& u) {
  const int n = static_cast<int>(normals.size());
  auto feasible = [&](const VectorT& v) {
    for (const VectorT& nrm : normals) {
      if (nrm.dot(v) < -1e-12 * u.norm()) return false;
    }
    return true;
  };
  VectorT best = VectorT::Zero(dim);  // always feasible
  double best_dist = u.squaredNorm();
  if (feasible(u)) return u;
  for (unsigned mask = 1; mask < (1u << n); ++mask) {
    const int k = __builtin_popcount(mask);
    if (k > dim) continue;
    Dense B(dim, k);
    int c = 0;
    for (int j = 0; j < n; ++j) {
      if (mask & (1u << j)) B.col(c++) = normals[j];
    }
    // u minus its orthogonal projection on span(B), through an orthonormal basis of the span:
    // accurate even for nearly parallel normals (no large cancelling coefficients)
    Eigen::ColPivHouseholderQR<Dense> qr(B);
    qr.setThreshold(1e-13);
    const Dense Q = Dense(qr.householderQ()).leftCols(qr.rank());
    const VectorT v = u - Q * (Q.transpose() * DenseVec(u));
    const double d = (v - u).squaredNorm();
    if (d < best_dist && feasible(v)) {
      best_dist = d;
      best = v;
    }
  }
  return best;
}

// A KKT certificate for v = argmin |v - u| s.t. N^T v >= 0, using the filter's active list:
// primal feasibility, complementarity (n_i . v = 0 on the active set), stationarity
// (v - u = N_A lambda) and dual feasibility (lambda >= 0, checked where N_A has full rank).
::testing::AssertionResult kktHolds(const std::vector<VectorT>& normals, const VectorT& u,
                                    const FilterOutput& out, double tol) {
  const VectorT& v = out.v_filtered;
  const double s = std::max(1.0, u.norm());
  for (std::size_t i = 0; i < normals.size(); ++i) {
    if (normals[i].dot(v) < -tol * s) {
      return ::testing::AssertionFailure() << "infeasible: n_" << i << ".v = " << normals[i].dot(v);
    }
  }
  const int k = out.active_count;
  if (k == 0) {
    if ((v - u).norm() > tol * s) return ::testing::AssertionFailure() << "no active set but v != u";
    return ::testing::AssertionSuccess();
  }
  Dense B(u.size(), k);
  for (int j = 0; j < k; ++j) {
    const int i = out.active[j];
    if (i < 0 || i >= static_cast<int>(normals.size())) {
      return ::testing::AssertionFailure() << "active index " << i << " out of range";
    }
    if (std::abs(normals[i].dot(v)) > tol * s) {
      return ::testing::AssertionFailure() << "active n_" << i << ".v = " << normals[i].dot(v) << " != 0";
    }
    B.col(j) = normals[i];
  }
  Eigen::ColPivHouseholderQR<Dense> qr(B);
  const DenseVec lambda = qr.solve(DenseVec(v - u));
  const double residual = (B * lambda - DenseVec(v - u)).norm();
  if (residual > tol * s) {
    return ::testing::AssertionFailure() << "v - u is not in the span of the active normals: " << residual;
  }
  if (qr.rank() == k && lambda.minCoeff() < -tol * s) {
    return ::testing::AssertionFailure() << "negative multiplier " << lambda.minCoeff();
  }
  if (std::abs(v.dot(u - v)) > tol * s * s) {
    return ::testing::AssertionFailure() << "v.(u - v) = " << v.dot(u - v) << " != 0";
  }
  return ::testing::AssertionSuccess();
}

TEST(QpFilter, EmptySetPassesCommand) {
  for (int dim : {3, 6}) {
    const VectorT u = VectorT::Constant(dim, 0.3);
    const Result r = runFilter(dim, {}, u);
    EXPECT_EQ(r.status, FilterStatus::kFree);
    EXPECT_EQ(r.out.v_filtered, u);
    EXPECT_EQ(r.out.active_count, 0);
    EXPECT_EQ(r.out.iterations, 0);
  }
}

TEST(QpFilter, FeasibleCommandUnchanged) {
  std::mt19937 rng(1);
  for (int trial = 0; trial < 500; ++trial) {
    const int dim = trial % 2 ? 6 : 3;
    const VectorT u = randomVector(rng, dim);
    std::vector<VectorT> normals;
    const int count = 1 + trial % 20;
    while (static_cast<int>(normals.size()) < count) {
      const VectorT n = randomUnit(rng, dim);
      normals.push_back(n.dot(u) >= 0 ? n : VectorT(-n));
    }
    normals.push_back(randomUnit(rng, dim));  // plus one orthogonal to u: on the boundary
    normals.back() -= normals.back().dot(u) / u.squaredNorm() * u;
    normals.back().normalize();
    const Result r = runFilter(dim, normals, u);
    ASSERT_EQ(r.status, FilterStatus::kFree) << "trial " << trial;
    ASSERT_EQ(r.out.v_filtered, u);
    ASSERT_EQ(r.out.active_count, 0);
  }
}

TEST(QpFilter, ZeroCommand) {
  const Result r = runFilter(3, {unit(3, 0), unit(3, 0, -1.0)}, VectorT::Zero(3));
  EXPECT_EQ(r.status, FilterStatus::kFree);
  EXPECT_EQ(r.out.v_filtered.norm(), 0.0);
}

TEST(QpFilter, SingleLimitationRemovesTheNormalComponent) {
  std::mt19937 rng(2);
  for (int trial = 0; trial < 500; ++trial) {
    const int dim = trial % 2 ? 6 : 3;
    const VectorT n = randomUnit(rng, dim);
    VectorT u = randomVector(rng, dim);
    if (n.dot(u) > 0) u -= 2 * n.dot(u) * n;  // make it move into the limitation
    const Result r = runFilter(dim, {n}, u);
    const VectorT expected = u - n.dot(u) * n;
    ASSERT_LT((r.out.v_filtered - expected).norm(), 1e-12 * u.norm()) << "trial " << trial;
    ASSERT_EQ(r.status, expected.norm() < 0.05 * u.norm() ? FilterStatus::kStuck : FilterStatus::kSliding);
    ASSERT_EQ(r.out.active_count, 1);
    ASSERT_EQ(r.out.active[0], 0);
    ASSERT_GE(r.out.iterations, 1);
  }
}

// A solve that reaches the iteration cap is not reported as the optimum: the filter answers with
// the TR-TR projection, admissible, and its status is that output's.
TEST(QpFilter, ACappedSolveAnswersWithTheSlidingProjection) {
  std::mt19937 rng(12);
  int capped = 0;
  for (int trial = 0; trial < 300; ++trial) {
    const int dim = trial % 2 ? 6 : 3;
    std::vector<VectorT> normals;
    for (int i = 0; i < 4 + trial % 8; ++i) normals.push_back(randomUnit(rng, dim));
    const VectorT u = randomVector(rng, dim);
    const auto set = makeSet(normals);
    const FilterInput in{u, set.get()};
    FilterOutput exact, capped_output, sliding;
    QpFilter(dim).update(in, &exact);
    QpFilter(dim, 0.05, 1e-9, 2).update(in, &capped_output);  // two rounds of Lawson-Hanson
    const FilterStatus status = SlidingFilter(dim, SlidingVariant::kTrTr).update(in, &sliding);
    if (exact.iterations < 2) {
      // converged within the cap: the same answer as without it
      ASSERT_EQ(capped_output.v_filtered, exact.v_filtered) << "trial " << trial;
      continue;
    }
    ++capped;
    ASSERT_EQ(capped_output.v_filtered, sliding.v_filtered) << "trial " << trial;
    ASSERT_EQ(capped_output.status, status);
    for (const VectorT& n : normals) ASSERT_GE(n.dot(capped_output.v_filtered), -1e-9 * u.norm());
  }
  EXPECT_GT(capped, 50);  // the cap was reached often enough to mean something
}

TEST(QpFilter, OrthantIsClampedComponentwise) {
  // normals e_1 .. e_d: the cone is the positive orthant, the projection max(u, 0)
  std::mt19937 rng(3);
  for (int dim : {3, 6}) {
    std::vector<VectorT> normals;
    for (int i = 0; i < dim; ++i) normals.push_back(unit(dim, i));
    for (int trial = 0; trial < 200; ++trial) {
      const VectorT u = randomVector(rng, dim);
      const Result r = runFilter(dim, normals, u);
      const VectorT expected = u.cwiseMax(0.0);
      ASSERT_LT((r.out.v_filtered - expected).norm(), 1e-14) << "dim " << dim << " trial " << trial;
      ASSERT_EQ(r.out.active_count, (u.array() < 0.0).count());
      if (u.minCoeff() >= 0) {
        ASSERT_EQ(r.status, FilterStatus::kFree);
      }
    }
  }
}

TEST(QpFilter, DuplicateNormalsActLikeOne) {
  std::mt19937 rng(4);
  for (int trial = 0; trial < 300; ++trial) {
    const int dim = trial % 2 ? 6 : 3;
    const VectorT n = randomUnit(rng, dim);
    const VectorT m = randomUnit(rng, dim);
    const VectorT u = randomVector(rng, dim);
    const Result once = runFilter(dim, {n, m}, u);
    const Result many = runFilter(dim, {n, n, m, n, m, m, n}, u);
    ASSERT_LT((once.out.v_filtered - many.out.v_filtered).norm(), 1e-12 * u.norm()) << "trial " << trial;
    ASSERT_EQ(once.status, many.status);
    ASSERT_LT((many.out.v_filtered - bruteForceProjection(dim, {n, m}, u)).norm(), 1e-10 * u.norm());
  }
}

TEST(QpFilter, OppositeNormalsForceTheCommandIntoThePlane) {
  std::mt19937 rng(5);
  for (int trial = 0; trial < 300; ++trial) {
    const int dim = trial % 2 ? 6 : 3;
    const VectorT n = randomUnit(rng, dim);
    const VectorT u = randomVector(rng, dim);
    const Result r = runFilter(dim, {n, -n}, u);
    const VectorT expected = u - n.dot(u) * n;
    ASSERT_LT((r.out.v_filtered - expected).norm(), 1e-12 * u.norm()) << "trial " << trial;
    ASSERT_LT(std::abs(n.dot(r.out.v_filtered)), 1e-12 * u.norm());
    ASSERT_NE(r.status, FilterStatus::kFree);
    // with a second opposite pair the command is confined to a (dim - 2)-dimensional subspace
    const VectorT m = randomUnit(rng, dim);
    const Result r2 = runFilter(dim, {n, m, -n, -m}, u);
    ASSERT_LT(std::abs(n.dot(r2.out.v_filtered)), 1e-12 * u.norm());
    ASSERT_LT(std::abs(m.dot(r2.out.v_filtered)), 1e-12 * u.norm());
    ASSERT_LT((r2.out.v_filtered - bruteForceProjection(dim, {n, m, -n, -m}, u)).norm(), 1e-10 * u.norm());
  }
}

TEST(QpFilter, PositivelySpanningNormalsBlock) {
  std::mt19937 rng(6);
  for (int dim : {3, 6}) {
    // +-e_i
    std::vector<VectorT> box;
    for (int i = 0; i < dim; ++i) {
      box.push_back(unit(dim, i));
      box.push_back(unit(dim, i, -1.0));
    }
    const Dense Q = Dense::NullaryExpr(dim, dim, [&]() { return std::normal_distribution<double>()(rng); })
                        .householderQr()
                        .householderQ();
    // a regular simplex: the centred vertices e_i - c of the standard simplex in R^{dim+1},
    // written in an orthonormal basis H of the hyperplane sum x = 0, then randomly rotated
    std::vector<VectorT> simplex(dim + 1);
    const DenseVec centroid = DenseVec::Constant(dim + 1, 1.0 / (dim + 1));
    Dense basis = Dense::Identity(dim + 1, dim + 1) - Dense::Constant(dim + 1, dim + 1, 1.0 / (dim + 1));
    Eigen::HouseholderQR<Dense> qr(basis);
    const Dense H = Dense(qr.householderQ()).leftCols(dim);  // spans the hyperplane
    for (int i = 0; i <= dim; ++i) {
      DenseVec e = -centroid;
      e[i] += 1.0;
      const DenseVec y = Q * (H.transpose() * e);
      simplex[i] = VectorT(y / y.norm());
    }
    VectorT sum = VectorT::Zero(dim);
    for (const VectorT& s : simplex) sum += s;
    ASSERT_LT(sum.norm(), 1e-12);
    for (int trial = 0; trial < 200; ++trial) {
      const VectorT u = randomVector(rng, dim) * std::pow(10.0, trial % 5 - 2);
      for (const auto* normals : {&box, &simplex}) {
        const Result r = runFilter(dim, *normals, u);
        ASSERT_EQ(r.status, FilterStatus::kBlocked) << "dim " << dim << " trial " << trial;
        ASSERT_LT(r.out.v_filtered.norm(), 1e-12 * u.norm());
      }
    }
  }
}

TEST(QpFilter, NearlyOpposedCommandIsStuck) {
  const VectorT n = unit(3, 2);
  VectorT u(3);
  u << 0.01, 0.0, -1.0;
  const Result r = runFilter(3, {n}, u);
  EXPECT_EQ(r.status, FilterStatus::kStuck);
  EXPECT_NEAR(r.out.v_filtered[0], 0.01, 1e-15);
  EXPECT_NEAR(r.out.v_filtered[2], 0.0, 1e-15);
  u << 0.2, 0.0, -1.0;
  EXPECT_EQ(runFilter(3, {n}, u).status, FilterStatus::kSliding);
}

TEST(QpFilter, KeepsMoreThanTheSlidingFilterWouldAtAnObtuseCorner) {
  // two limitations at an obtuse angle: the command moves into the first only; the projection
  // removes just that component (the second is then not active)
  VectorT n1(3), n2(3), u(3);
  n1 << 1, 0, 0;
  n2 << -1, 1, 0;
  n2.normalize();
  u << -1, 2, 0.5;
  const Result r = runFilter(3, {n1, n2}, u);
  VectorT expected(3);
  expected << 0, 2, 0.5;
  EXPECT_LT((r.out.v_filtered - expected).norm(), 1e-14);
  EXPECT_EQ(r.status, FilterStatus::kSliding);
  ASSERT_EQ(r.out.active_count, 1);
  EXPECT_EQ(r.out.active[0], 0);
}

TEST(QpFilter, AcuteCornerProjectsOnTheEdge) {
  // u moves into both half-spaces of an acute wedge: the result lies on their edge (e3 axis)
  VectorT n1(3), n2(3), u(3);
  n1 << 1, 0.2, 0;
  n2 << -1, 0.2, 0;
  n1.normalize();
  n2.normalize();
  u << 0.1, -1, 0.7;
  const Result r = runFilter(3, {n1, n2}, u);
  EXPECT_LT(std::abs(r.out.v_filtered[0]), 1e-14);
  EXPECT_LT(std::abs(r.out.v_filtered[1]), 1e-14);
  EXPECT_NEAR(r.out.v_filtered[2], 0.7, 1e-14);
  EXPECT_EQ(r.out.active_count, 2);
}

TEST(QpFilter, RandomProblemsMatchBruteForce) {
  std::mt19937 rng(20240611);
  for (int trial = 0; trial < 2000; ++trial) {
    const int dim = trial % 2 ? 6 : 3;
    const int count = std::uniform_int_distribution<int>(1, dim == 3 ? 10 : 9)(rng);
    std::vector<VectorT> normals;
    for (int i = 0; i < count; ++i) normals.push_back(randomUnit(rng, dim));
    const VectorT u = randomVector(rng, dim);
    const Result r = runFilter(dim, normals, u);
    const VectorT ref = bruteForceProjection(dim, normals, u);
    ASSERT_LT((r.out.v_filtered - ref).norm(), 1e-9 * std::max(1.0, u.norm()))
        << "trial " << trial << " dim " << dim << " count " << count;
  }
}

TEST(QpFilter, RandomProblemsSatisfyKktAndNormBound) {
  std::mt19937 rng(77);
  int counts[5] = {};
  for (int trial = 0; trial < 5000; ++trial) {
    const int dim = trial % 2 ? 6 : 3;
    const int count = std::uniform_int_distribution<int>(1, 20)(rng);
    std::vector<VectorT> normals;
    for (int i = 0; i < count; ++i) normals.push_back(randomUnit(rng, dim));
    // commands of varied magnitude
    const VectorT u = randomVector(rng, dim) * std::pow(10.0, std::uniform_int_distribution<int>(-3, 2)(rng));
    const Result r = runFilter(dim, normals, u);
    const VectorT& v = r.out.v_filtered;
    ASSERT_EQ(r.status, r.out.status);
    ASSERT_LE(v.norm(), u.norm() * (1 + 1e-12)) << "trial " << trial;
    ASSERT_TRUE(kktHolds(normals, u, r.out, 1e-9)) << "trial " << trial << " dim " << dim << " count " << count;
    // the status is consistent with the output
    bool feasible_u = true;
    for (const VectorT& n : normals) feasible_u = feasible_u && n.dot(u) >= -1e-9 * u.norm();
    if (feasible_u) {
      ASSERT_EQ(r.status, FilterStatus::kFree);
    } else if (v.norm() <= 1e-12 * std::max(1.0, u.norm())) {
      ASSERT_EQ(r.status, FilterStatus::kBlocked);
    } else if (v.norm() < 0.05 * u.norm()) {
      ASSERT_EQ(r.status, FilterStatus::kStuck);
    } else {
      ASSERT_EQ(r.status, FilterStatus::kSliding);
    }
    ++counts[static_cast<int>(r.status)];
  }
  // every outcome occurred
  EXPECT_GT(counts[static_cast<int>(FilterStatus::kFree)], 0);
  EXPECT_GT(counts[static_cast<int>(FilterStatus::kSliding)], 0);
  EXPECT_GT(counts[static_cast<int>(FilterStatus::kBlocked)], 0);
  EXPECT_GT(counts[static_cast<int>(FilterStatus::kStuck)], 0);
}

TEST(QpFilter, ScaleInvariance) {
  std::mt19937 rng(8);
  for (int trial = 0; trial < 500; ++trial) {
    const int dim = trial % 2 ? 6 : 3;
    const int count = std::uniform_int_distribution<int>(1, 12)(rng);
    std::vector<VectorT> normals;
    for (int i = 0; i < count; ++i) normals.push_back(randomUnit(rng, dim));
    const VectorT u = randomVector(rng, dim);
    const VectorT v = runFilter(dim, normals, u).out.v_filtered;
    for (double s : {1e-14, 1e-6, 1e3}) {
      const VectorT vs = runFilter(dim, normals, VectorT(s * u)).out.v_filtered;
      ASSERT_LT((vs - s * v).norm(), 1e-9 * s * u.norm()) << "trial " << trial << " scale " << s;
    }
  }
}

TEST(QpFilter, FullCapacityInAHemisphere) {
  // kMaxLimitations normals, all within 60 degrees of e: the cone contains e
  std::mt19937 rng(9);
  for (int dim : {3, 6}) {
    const VectorT e = unit(dim, 0);
    std::vector<VectorT> normals;
    while (static_cast<int>(normals.size()) < kMaxLimitations) {
      const VectorT n = randomUnit(rng, dim);
      if (n.dot(e) > 0.5) normals.push_back(n);
    }
    for (int trial = 0; trial < 50; ++trial) {
      const VectorT u = randomVector(rng, dim);
      const Result r = runFilter(dim, normals, u);
      ASSERT_TRUE(kktHolds(normals, u, r.out, 1e-9)) << "dim " << dim << " trial " << trial;
      ASSERT_LE(r.out.v_filtered.norm(), u.norm() * (1 + 1e-12));
    }
    // a command along e is free, against e blocked
    EXPECT_EQ(runFilter(dim, normals, e).status, FilterStatus::kFree);
    EXPECT_EQ(runFilter(dim, normals, VectorT(-e)).status, FilterStatus::kBlocked);
  }
}

// A random set with duplicated, opposite and nearly parallel (angle ~ `perturbation`) normals.
std::vector<VectorT> degenerateSet(std::mt19937& rng, int dim, double perturbation, int max_size) {
  const int base = std::uniform_int_distribution<int>(1, dim == 3 ? 4 : 5)(rng);
  std::vector<VectorT> normals;
  for (int i = 0; i < base; ++i) normals.push_back(randomUnit(rng, dim));
  std::vector<VectorT> all = normals;
  const int extra = std::uniform_int_distribution<int>(1, 8)(rng);
  for (int i = 0; i < extra; ++i) {
    const VectorT& src = normals[std::uniform_int_distribution<int>(0, base - 1)(rng)];
    switch (std::uniform_int_distribution<int>(0, 3)(rng)) {
      case 0: all.push_back(src); break;
      case 1: all.push_back(-src); break;
      case 2: {
        VectorT n = src + perturbation * randomVector(rng, dim);
        all.push_back(n / n.norm());
        break;
      }
      default: {
        VectorT n = -src + perturbation * randomVector(rng, dim);
        all.push_back(n / n.norm());
      }
    }
  }
  std::shuffle(all.begin(), all.end(), rng);
  if (static_cast<int>(all.size()) > max_size) all.resize(max_size);
  return all;
}

TEST(QpFilter, RandomDegenerateSetsMatchBruteForce) {
  std::mt19937 rng(10);
  for (int trial = 0; trial < 2000; ++trial) {
    const int dim = trial % 2 ? 6 : 3;
    const double perturbation = std::pow(10.0, -std::uniform_int_distribution<int>(2, 4)(rng));
    const std::vector<VectorT> normals = degenerateSet(rng, dim, perturbation, 10);
    const VectorT u = randomVector(rng, dim);
    const Result r = runFilter(dim, normals, u);
    const VectorT& v = r.out.v_filtered;
    ASSERT_LE(v.norm(), u.norm() * (1 + 1e-12));
    for (const VectorT& n : normals) ASSERT_GE(n.dot(v), -1e-9 * u.norm()) << "trial " << trial;
    const VectorT ref = bruteForceProjection(dim, normals, u);
    ASSERT_LT((v - ref).norm(), 1e-6 * u.norm()) << "trial " << trial << " perturbation " << perturbation;
  }
}

TEST(QpFilter, NearlyParallelNormalsStayFeasible) {
  // angles down to 1e-10 rad between normals: the multipliers reach ~1e10 and cancel; the output
  // must still never move into a limitation (beyond the filter's own 1e-9 relative tolerance)
  std::mt19937 rng(12);
  int blocked = 0;
  for (int trial = 0; trial < 3000; ++trial) {
    const int dim = trial % 2 ? 6 : 3;
    const double perturbation = std::pow(10.0, -std::uniform_int_distribution<int>(5, 10)(rng));
    const std::vector<VectorT> normals = degenerateSet(rng, dim, perturbation, 20);
    const VectorT u = randomVector(rng, dim);
    const Result r = runFilter(dim, normals, u);
    const VectorT& v = r.out.v_filtered;
    ASSERT_LE(v.norm(), u.norm() * (1 + 1e-12)) << "trial " << trial;
    for (std::size_t i = 0; i < normals.size(); ++i) {
      ASSERT_GE(normals[i].dot(v), -1e-9 * u.norm())
          << "trial " << trial << " normal " << i << " perturbation " << perturbation;
    }
    // the output is orthogonal to the limitations it reports active
    for (int j = 0; j < r.out.active_count; ++j) {
      ASSERT_LT(std::abs(normals[r.out.active[j]].dot(v)), 1e-9 * u.norm()) << "trial " << trial;
    }
    // the projection converges: no cycling up to the iteration cap
    ASSERT_LT(r.out.iterations, 200) << "trial " << trial;
    if (r.status == FilterStatus::kBlocked) ++blocked;
  }
  // the guard (zero output when rounding would move into a limitation) must stay the exception,
  // not the answer to every ill-conditioned set
  EXPECT_LT(blocked, 3000 / 2);
}

}  // namespace
}  // namespace glissade
