// QpFilter against an independent, maintained QP solver: ALGLIB's minqp (BLEIC active-set
// method) solving min 1/2 v^T v - u^T v subject to n_i . v >= 0, which is min |v - u|^2 / 2 up
// to a constant. Seeded random problems in task dims 3 and 6 with 1 to 20 unit normals, plus
// degenerate sets. ALGLIB is linked into this test only.
#include <gtest/gtest.h>
#include <optimization.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <memory>
#include <random>
#include <vector>

#include "controllers/qp_problems.h"
#include "glissade/controllers/qp_filter.h"

namespace glissade {
namespace {

using testing::randomUnit;
using testing::randomVector;
using Result = testing::QpResult;

// Runs QpFilter once.
Result runFilter(int dim, const std::vector<VectorT>& normals, const VectorT& u) {
  return testing::runQp(dim, normals, u);
}

// kBleic: the active-set BLEIC method started at u (from its default start, the origin, where
// every constraint is active, it can stall on large sets and return the suboptimal v = 0).
// kDenseAul: the augmented-Lagrangian dense solver, a second, differently built reference.
enum class Algo { kBleic, kDenseAul };

// ALGLIB's solution, or an empty vector if it reports failure.
VectorT alglibProjection(int dim, const std::vector<VectorT>& normals, const VectorT& u,
                         Algo algo = Algo::kBleic) {
  const int k = static_cast<int>(normals.size());
  alglib::minqpstate state;
  alglib::minqpcreate(dim, state);
  alglib::real_2d_array q;
  q.setlength(dim, dim);
  alglib::real_1d_array lin, scale;
  lin.setlength(dim);
  scale.setlength(dim);
  for (int i = 0; i < dim; ++i) {
    for (int j = 0; j < dim; ++j) q[i][j] = i == j ? 1.0 : 0.0;
    lin[i] = -u[i];
    scale[i] = 1.0;
  }
  alglib::minqpsetquadraticterm(state, q, true);  // the form both ALGLIB 3 and 4 have
  alglib::minqpsetlinearterm(state, lin);
  alglib::minqpsetscale(state, scale);
  if (k > 0) {
    alglib::real_2d_array c;
    c.setlength(k, dim + 1);
    alglib::integer_1d_array ct;
    ct.setlength(k);
    for (int j = 0; j < k; ++j) {
      for (int i = 0; i < dim; ++i) c[j][i] = normals[j][i];
      c[j][dim] = 0.0;  // right-hand side
      ct[j] = 1;        // n_j . v >= 0
    }
    alglib::minqpsetlc(state, c, ct);
  }
  if (algo == Algo::kBleic) {
    alglib::real_1d_array x0;
    x0.setlength(dim);
    for (int i = 0; i < dim; ++i) x0[i] = u[i];
    alglib::minqpsetstartingpoint(state, x0);
    alglib::minqpsetalgobleic(state, 0.0, 0.0, 0.0, 0);  // zeros: ALGLIB's tight defaults
  } else {
    alglib::minqpsetalgodenseaul(state, 1e-12, 1e4, 12);
  }
  alglib::minqpoptimize(state);
  alglib::real_1d_array x;
  alglib::minqpreport report;
  alglib::minqpresults(state, x, report);
  if (report.terminationtype <= 0) return VectorT();
  VectorT v(dim);
  for (int i = 0; i < dim; ++i) v[i] = x[i];
  return v;
}

// Checks one problem against ALGLIB and the projection's own properties.
::testing::AssertionResult matchesAlglib(int dim, const std::vector<VectorT>& normals, const VectorT& u,
                                         double tol, Algo algo = Algo::kBleic) {
  const Result r = runFilter(dim, normals, u);
  const VectorT& v = r.out.v_filtered;
  const VectorT ref = alglibProjection(dim, normals, u, algo);
  if (ref.size() != dim) return ::testing::AssertionFailure() << "ALGLIB failed";
  const double s = u.norm();
  // the reference itself is feasible (else the comparison means nothing)
  for (const VectorT& n : normals) {
    if (n.dot(ref) < -1e-8 * s) return ::testing::AssertionFailure() << "ALGLIB infeasible: " << n.dot(ref);
  }
  for (std::size_t i = 0; i < normals.size(); ++i) {
    if (normals[i].dot(v) < -1e-9 * s) {
      return ::testing::AssertionFailure() << "infeasible: n_" << i << ".v = " << normals[i].dot(v);
    }
  }
  if ((v - ref).norm() > tol * s) {
    return ::testing::AssertionFailure() << "|v - v_alglib| = " << (v - ref).norm() << " (|u| = " << s
                                         << ", |v - u| = " << (v - u).norm() << ", |v_alglib - u| = "
                                         << (ref - u).norm()
                                         << ")\nv      " << v.transpose() << "\nalglib " << ref.transpose();
  }
  if (v.norm() > s * (1 + 1e-12)) return ::testing::AssertionFailure() << "|v| > |u|";
  // at least as close to u as ALGLIB's answer (up to rounding)
  if ((v - u).norm() > (ref - u).norm() + 1e-9 * s) {
    return ::testing::AssertionFailure() << "farther from u than ALGLIB: " << (v - u).norm() << " > "
                                         << (ref - u).norm();
  }
  // optimality of a projection on a cone: v . (u - v) = 0
  if (std::abs(v.dot(u - v)) > 1e-9 * s * s) {
    return ::testing::AssertionFailure() << "v.(u - v) = " << v.dot(u - v);
  }
  return ::testing::AssertionSuccess();
}

TEST(QpAlglib, RandomProblemsMatchAlglib) {
  std::mt19937 rng(20240611);
  int statuses[5] = {};
  for (int trial = 0; trial < 5000; ++trial) {
    const int dim = trial % 2 ? 6 : 3;
    const int count = std::uniform_int_distribution<int>(1, 20)(rng);
    std::vector<VectorT> normals;
    for (int i = 0; i < count; ++i) normals.push_back(randomUnit(rng, dim));
    const VectorT u = randomVector(rng, dim) * std::pow(10.0, std::uniform_int_distribution<int>(-2, 2)(rng));
    ASSERT_TRUE(matchesAlglib(dim, normals, u, 1e-6)) << "trial " << trial << " dim " << dim << " count " << count;
    if (trial % 5 == 0) {
      ASSERT_TRUE(matchesAlglib(dim, normals, u, 1e-6, Algo::kDenseAul)) << "trial " << trial << " (AUL)";
    }
    ++statuses[static_cast<int>(runFilter(dim, normals, u).status)];
  }
  // the sample covers free, sliding and blocked outcomes
  EXPECT_GT(statuses[static_cast<int>(FilterStatus::kFree)], 100);
  EXPECT_GT(statuses[static_cast<int>(FilterStatus::kSliding)], 100);
  EXPECT_GT(statuses[static_cast<int>(FilterStatus::kBlocked)], 100);
}

TEST(QpAlglib, ConesInAHalfSpaceMatchAlglib) {
  // normals all within a half-space (the cone is never {0}): only sliding solutions
  std::mt19937 rng(3);
  for (int trial = 0; trial < 2000; ++trial) {
    const int dim = trial % 2 ? 6 : 3;
    const int count = std::uniform_int_distribution<int>(1, 20)(rng);
    const VectorT e = randomUnit(rng, dim);
    std::vector<VectorT> normals;
    while (static_cast<int>(normals.size()) < count) {
      const VectorT n = randomUnit(rng, dim);
      if (n.dot(e) > 0.2) normals.push_back(n);
    }
    const VectorT u = randomVector(rng, dim);
    ASSERT_TRUE(matchesAlglib(dim, normals, u, 1e-6)) << "trial " << trial;
  }
}

TEST(QpAlglib, DegenerateSetsMatchAlglib) {
  // duplicated and opposite normals, and normals tilted by 1e-3 from others
  std::mt19937 rng(4);
  int compared = 0;
  int matched = 0;
  for (int trial = 0; trial < 1000; ++trial) {
    const int dim = trial % 2 ? 6 : 3;
    const int base = std::uniform_int_distribution<int>(1, dim - 1)(rng);
    std::vector<VectorT> normals;
    for (int i = 0; i < base; ++i) normals.push_back(randomUnit(rng, dim));
    const int extra = std::uniform_int_distribution<int>(1, 10)(rng);
    for (int i = 0; i < extra; ++i) {
      const VectorT src = normals[std::uniform_int_distribution<int>(0, base - 1)(rng)];
      switch (std::uniform_int_distribution<int>(0, 2)(rng)) {
        case 0: normals.push_back(src); break;
        case 1: normals.push_back(-src); break;
        default: {
          const VectorT n = src + 1e-3 * randomVector(rng, dim);
          normals.push_back(n / n.norm());
        }
      }
    }
    std::shuffle(normals.begin(), normals.end(), rng);
    const VectorT u = randomVector(rng, dim);
    // BLEIC's feasibility phase can declare such sets (feasible cones with an empty interior)
    // inconsistent (termination -3): the augmented-Lagrangian solver is the reference here
    // On these sets (cones with an empty interior, nearly parallel faces) neither ALGLIB solver
    // is reliable on its own: BLEIC's feasibility phase may call them inconsistent (termination
    // -3) or stop a little early, the augmented-Lagrangian solver returns slightly infeasible
    // points. The references are those of the two answers that are feasible (to 1e-12); ours must be
    // feasible, at least as close to u as each of them, and equal to the best of them.
    const Result r = runFilter(dim, normals, u);
    const VectorT& v = r.out.v_filtered;
    const double s = u.norm();
    for (const VectorT& n : normals) ASSERT_GE(n.dot(v), -1e-9 * s) << "trial " << trial;
    ASSERT_LE(v.norm(), s * (1 + 1e-12));
    VectorT best;
    for (Algo algo : {Algo::kBleic, Algo::kDenseAul}) {
      const VectorT ref = alglibProjection(dim, normals, u, algo);
      if (ref.size() != dim) continue;
      bool feasible = true;
      // strictly: near faces 1e-3 apart, a violation of 1e-9 can buy a distance of ~1e-6
      for (const VectorT& n : normals) feasible = feasible && n.dot(ref) >= -1e-12 * s;
      if (!feasible) continue;
      ASSERT_LE((v - u).norm(), (ref - u).norm() + 1e-9 * s) << "trial " << trial << " algo " << static_cast<int>(algo);
      if (best.size() == 0 || (ref - u).norm() < (best - u).norm()) best = ref;
    }
    if (best.size() == 0) continue;
    ++compared;
    if ((v - best).norm() <= 1e-6 * s) ++matched;
  }
  // a reference was available for most sets, and the best reference almost always equals ours
  // (where it does not, it was a point farther from u: checked above)
  std::printf("degenerate sets: %d with a feasible ALGLIB reference, %d equal to ours\n", compared, matched);
  EXPECT_GT(compared, 900);
  EXPECT_GT(matched, compared * 98 / 100) << matched << " of " << compared;
}

TEST(QpAlglib, OppositePairsMatchAlglibAndTheClosedForm) {
  std::mt19937 rng(5);
  for (int trial = 0; trial < 500; ++trial) {
    const int dim = trial % 2 ? 6 : 3;
    const VectorT n = randomUnit(rng, dim);
    const VectorT u = randomVector(rng, dim);
    ASSERT_TRUE(matchesAlglib(dim, {n, VectorT(-n)}, u, 1e-6)) << "trial " << trial;
    const VectorT v = runFilter(dim, {n, VectorT(-n)}, u).out.v_filtered;
    ASSERT_LT((v - (u - n.dot(u) * n)).norm(), 1e-12 * u.norm());
  }
}

TEST(QpAlglib, PositivelySpanningSetsBlockLikeAlglib) {
  std::mt19937 rng(6);
  for (int trial = 0; trial < 300; ++trial) {
    const int dim = trial % 2 ? 6 : 3;
    std::vector<VectorT> normals;
    for (int i = 0; i < dim; ++i) {
      VectorT e = VectorT::Zero(dim);
      e[i] = 1.0;
      normals.push_back(e);
      normals.push_back(-e);
    }
    const VectorT u = randomVector(rng, dim);
    ASSERT_TRUE(matchesAlglib(dim, normals, u, 1e-6)) << "trial " << trial;
    const Result r = runFilter(dim, normals, u);
    ASSERT_EQ(r.status, FilterStatus::kBlocked);
    ASSERT_LT(r.out.v_filtered.norm(), 1e-12);
    ASSERT_LT(alglibProjection(dim, normals, u).norm(), 1e-8 * u.norm());
  }
}

TEST(QpAlglib, FeasibleCommandsMatchAlglib) {
  std::mt19937 rng(7);
  for (int trial = 0; trial < 500; ++trial) {
    const int dim = trial % 2 ? 6 : 3;
    const VectorT u = randomVector(rng, dim);
    std::vector<VectorT> normals;
    for (int i = 0; i < 1 + trial % 20; ++i) {
      const VectorT n = randomUnit(rng, dim);
      normals.push_back(n.dot(u) >= 0 ? n : VectorT(-n));
    }
    ASSERT_TRUE(matchesAlglib(dim, normals, u, 1e-6)) << "trial " << trial;
    const Result r = runFilter(dim, normals, u);
    ASSERT_EQ(r.status, FilterStatus::kFree);
    ASSERT_EQ(r.out.v_filtered, u);
  }
}

TEST(QpAlglib, FullCapacityMatchesAlglib) {
  std::mt19937 rng(8);
  for (int trial = 0; trial < 40; ++trial) {
    const int dim = trial % 2 ? 6 : 3;
    const VectorT e = randomUnit(rng, dim);
    std::vector<VectorT> normals;
    while (static_cast<int>(normals.size()) < kMaxLimitations) {
      const VectorT n = randomUnit(rng, dim);
      if (n.dot(e) > 0.3) normals.push_back(n);
    }
    const VectorT u = randomVector(rng, dim);
    ASSERT_TRUE(matchesAlglib(dim, normals, u, 1e-6)) << "trial " << trial;
    ASSERT_TRUE(matchesAlglib(dim, normals, u, 1e-6, Algo::kDenseAul)) << "trial " << trial;
  }
}

}  // namespace
}  // namespace glissade
