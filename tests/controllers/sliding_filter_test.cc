// The sliding filter: chapter 1's two planes, chapter 3's TR-TR vs T-T/R-R, and its guarantees.
#include "glissade/controllers/sliding_filter.h"
#include "glissade/controllers/orthogonal_complement.h"

#include <gtest/gtest.h>

#include <random>

#include "controllers/qp_problems.h"

namespace glissade {
namespace {

using testing::vec;

Limitation limitation(const VectorT& n, double distance = 0.01) {
  Limitation l;
  l.normal = n.normalized();
  l.distance = distance;
  l.activation_distance = 0.05;
  return l;
}

FilterOutput run(const SlidingFilter& f, const VectorT& v, const LimitationSet& set) {
  FilterOutput out;
  f.update(FilterInput{v, &set}, &out);
  return out;
}

TEST(SlidingFilter, FreeWhenNothingIsNear) {
  SlidingFilter f(3, SlidingVariant::kTrTr);
  LimitationSet set;
  const FilterOutput out = run(f, vec({0.1, 0.2, 0.3}), set);
  EXPECT_EQ(out.status, FilterStatus::kFree);
  EXPECT_EQ(out.v_filtered, vec({0.1, 0.2, 0.3}));
}

TEST(SlidingFilter, RetreatingPassesUnchanged) {
  SlidingFilter f(3, SlidingVariant::kTrTr);
  LimitationSet set;
  set.add(limitation(vec({0, 0, 1})));  // a floor below
  const VectorT up = vec({0.05, -0.02, 0.1});
  const FilterOutput out = run(f, up, set);
  EXPECT_EQ(out.status, FilterStatus::kFree);
  EXPECT_EQ(out.v_filtered, up);
}

TEST(SlidingFilter, OnePlaneRemovesTheNormalComponent) {
  SlidingFilter f(3, SlidingVariant::kTrTr);
  LimitationSet set;
  set.add(limitation(vec({0, 0, 1})));
  const FilterOutput out = run(f, vec({0.1, 0.2, -0.3}), set);
  EXPECT_EQ(out.status, FilterStatus::kSliding);
  EXPECT_LT((out.v_filtered - vec({0.1, 0.2, 0})).norm(), 1e-15);
}

TEST(SlidingFilter, Fig13TwoPlanesSlideAlongTheirIntersection) {
  // two walls meeting along the line of direction d; the command goes into both
  SlidingFilter f(3, SlidingVariant::kTrTr);
  const VectorT n1 = vec({-1, 0, 0}), n2 = vec({0, -1, 1});
  LimitationSet set;
  set.add(limitation(n1));
  set.add(limitation(n2));
  const Eigen::Vector3d d = Eigen::Vector3d(n1).cross(Eigen::Vector3d(n2)).normalized();
  const VectorT v = vec({0.3, 0.2, 0.1});
  const FilterOutput out = run(f, v, set);
  EXPECT_EQ(out.status, FilterStatus::kSliding);
  EXPECT_EQ(out.active_count, 2);
  const Eigen::Vector3d expected = d.dot(Eigen::Vector3d(v)) * d;
  EXPECT_LT((Eigen::Vector3d(out.v_filtered) - expected).norm(), 1e-12);
}

TEST(SlidingFilter, ReprojectsIntoLimitationsTheFirstProjectionCreates) {
  // only n1 is active at first; projecting on it moves the command into n2
  SlidingFilter f(3, SlidingVariant::kTrTr);
  LimitationSet set;
  set.add(limitation(vec({-1, 0, 0})));
  set.add(limitation(vec({0.3, -1, 0})));
  const VectorT v = vec({1, 0.1, 0});  // n2 . v = 0.3 - 0.1 > 0: not active before projection
  ASSERT_GT(set[1].normal.dot(v), 0);
  const FilterOutput out = run(f, v, set);
  EXPECT_GE(out.iterations, 2);
  for (int i = 0; i < set.count; ++i) EXPECT_GE(set[i].normal.dot(out.v_filtered), -1e-12);
}

TEST(SlidingFilter, ThreeIndependentPlanesBlockIn3d) {
  SlidingFilter f(3, SlidingVariant::kTrTr);
  LimitationSet set;
  set.add(limitation(vec({-1, 0, 0})));
  set.add(limitation(vec({0, -1, 0})));
  set.add(limitation(vec({0, 0, -1})));
  const FilterOutput out = run(f, vec({1, 1, 1}), set);
  EXPECT_EQ(out.status, FilterStatus::kBlocked);
  EXPECT_EQ(out.v_filtered.norm(), 0.0);
}

TEST(SlidingFilter, TrTrUsesRotationToFollowATranslationCommand) {
  // Fig. 3.5: a limitation at a point P behind the end effector has rotational components
  const VectorT l = vec({-0.8, 0, 0, 0, -0.6, 0});
  LimitationSet set;
  set.add(limitation(l));
  const VectorT command = vec({1, 0, 0, 0, 0, 0});
  const FilterOutput tr = run(SlidingFilter(6, SlidingVariant::kTrTr), command, set);
  EXPECT_EQ(tr.status, FilterStatus::kSliding);
  EXPECT_GT(tr.v_filtered.tail<3>().norm(), 0.1);  // it rotates
  EXPECT_NEAR(tr.v_filtered.dot(set[0].normal), 0.0, 1e-12);
}

TEST(SlidingFilter, TtRrKeepsTheOrientationForATranslationCommand) {
  // Fig. 3.6: the same limitation and command; T-T/R-R slides in translation only
  const VectorT l = vec({-0.6, 0.3, 0.2, 0.5, -0.4, 0.1});
  LimitationSet set;
  set.add(limitation(l));
  const VectorT command = vec({1, 0, 0, 0, 0, 0});
  const FilterOutput tt = run(SlidingFilter(6, SlidingVariant::kTtRr), command, set);
  EXPECT_EQ(tt.status, FilterStatus::kSliding);
  EXPECT_EQ(tt.v_filtered.tail<3>().norm(), 0.0);  // no rotation
  // the translation is the command projected off the limitation's translational part
  const Eigen::Vector3d nT = Eigen::Vector3d(set[0].normal.head<3>()).normalized();
  const Eigen::Vector3d c(1, 0, 0);
  EXPECT_LT((Eigen::Vector3d(tt.v_filtered.head<3>()) - (c - nT.dot(c) * nT)).norm(), 1e-12);
  EXPECT_GE(tt.v_filtered.dot(set[0].normal), -1e-12);
}

TEST(SlidingFilter, TtRrRotationSlidesOnRotationalParts) {
  const VectorT l = vec({0, 0, 0, -1, 0, 0});
  LimitationSet set;
  set.add(limitation(l));
  const FilterOutput out =
      run(SlidingFilter(6, SlidingVariant::kTtRr), vec({0.1, 0, 0, 0.5, 0.5, 0}), set);
  EXPECT_LT((out.v_filtered - vec({0.1, 0, 0, 0, 0.5, 0})).norm(), 1e-12);
}

// Property: for random limitation sets and commands, in both variants and both dimensions, the
// output moves into no limitation and is never faster than the command.
TEST(SlidingFilter, RandomSetsNeverMoveInAndNeverSpeedUp) {
  std::mt19937 rng(2019);
  std::normal_distribution<double> g;
  for (int trial = 0; trial < 20000; ++trial) {
    const int dim = trial % 2 ? 6 : 3;
    const SlidingVariant variant = (trial / 2) % 2 ? SlidingVariant::kTtRr : SlidingVariant::kTrTr;
    LimitationSet set;
    const int count = std::uniform_int_distribution<int>(1, 12)(rng);
    for (int i = 0; i < count; ++i) {
      VectorT n(dim);
      for (int k = 0; k < dim; ++k) n[k] = g(rng);
      set.add(limitation(n));
    }
    VectorT v(dim);
    for (int k = 0; k < dim; ++k) v[k] = g(rng);
    const FilterOutput out = run(SlidingFilter(dim, variant), v, set);
    ASSERT_TRUE(out.v_filtered.allFinite());
    for (int i = 0; i < set.count; ++i) {
      ASSERT_GE(set[i].normal.dot(out.v_filtered), -1e-9) << "trial " << trial;
    }
    ASSERT_LE(out.v_filtered.norm(), v.norm() * (1 + 1e-12)) << "trial " << trial;
    if (variant == SlidingVariant::kTrTr) {
      // the output is exactly the command projected off the limitations it reports active
      // (the safety guard, which zeroes the output, never had to step in)
      double stacked[kMaxTaskDim * kMaxLimitations];
      for (int a = 0; a < out.active_count; ++a) {
        for (int k = 0; k < dim; ++k) stacked[a * dim + k] = set[out.active[a]].normal[k];
      }
      const VectorT expected = projectOnComplement(stacked, dim, out.active_count, v);
      ASSERT_LT((out.v_filtered - expected).norm(), 1e-9 * v.norm()) << "trial " << trial;
    }
  }
}

}  // namespace
}  // namespace glissade

namespace glissade {
namespace {

TEST(SlidingFilter, MovingLimitationsAreMetAtTheirRate) {
  // an obstacle approaching at 0.05 m/s along -x: the end effector must give way at least that
  // fast, even when the user commands nothing or pushes towards it
  LimitationSet set;
  Limitation l = limitation(vec({1, 0, 0, 0, 0, 0}));
  l.rate = 0.05;
  set.add(l);
  for (SlidingVariant variant : {SlidingVariant::kTrTr, SlidingVariant::kTtRr}) {
    for (const VectorT& v : {vec({0, 0, 0, 0, 0, 0}), vec({-0.1, 0.1, 0, 0, 0, 0.2}),
                             vec({0.2, 0, 0, 0, 0, 0})}) {
      const FilterOutput out = run(SlidingFilter(6, variant), v, set);
      EXPECT_GE(out.v_filtered.dot(set[0].normal), 0.05 - 1e-12);
      if (v[0] < 0.05) {
        EXPECT_NEAR(out.v_filtered[0], 0.05, 1e-12);  // the least motion that gives way
        EXPECT_NEAR(out.v_filtered[1], v[1], 1e-12);  // the rest of the command is kept
      } else {
        EXPECT_EQ(out.v_filtered, v);  // already faster away than the obstacle
      }
    }
  }
}

}  // namespace
}  // namespace glissade
