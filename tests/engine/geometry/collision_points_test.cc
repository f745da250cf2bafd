// The collision-point model: spheres cover each capsule's axis, ends included, at most a step
// apart, and a capsule too long for 10,000 gaps is refused rather than filled.
#include "glissade/geometry/collision_points.h"

#include <gtest/gtest.h>

#include <cmath>

namespace glissade {
namespace {

CapsuleModel capsule(const Eigen::Vector3d& p_L_a, const Eigen::Vector3d& p_L_b, double radius) {
  CapsuleModel c;
  c.p_L_a = p_L_a;
  c.p_L_b = p_L_b;
  c.radius = radius;
  return c;
}

TEST(CollisionPoints, SpheresRunEndToEndAtMostAStepApart) {
  const CapsuleModel c = capsule({0.1, -0.2, 0.0}, {0.4, 0.2, 0.0}, 0.05);  // 0.5 m long
  for (const double step : {0.5, 0.3, 0.07, 0.05, 0.049, 0.001}) {
    std::vector<CollisionPointModel> points = {{7, Eigen::Vector3d(9, 9, 9), 1.0}};  // kept
    ASSERT_TRUE(placeSpheresAlongCapsule(2, c, step, &points)) << step;
    ASSERT_GE(points.size(), 3u);
    EXPECT_EQ(points.front().link, 7);
    // the fewest spheres that keep the gaps within the step: ceil(length / step) gaps
    EXPECT_EQ(points.size() - 1, static_cast<std::size_t>(std::ceil(0.5 / step - 1e-9)) + 1) << step;
    EXPECT_TRUE(points[1].p_L.isApprox(c.p_L_a, 1e-15));
    EXPECT_TRUE(points.back().p_L.isApprox(c.p_L_b, 1e-15));
    for (std::size_t k = 1; k < points.size(); ++k) {
      EXPECT_EQ(points[k].link, 2);
      EXPECT_EQ(points[k].radius, 0.05);
      // on the axis: the distance to both ends sums to the length
      EXPECT_NEAR((points[k].p_L - c.p_L_a).norm() + (c.p_L_b - points[k].p_L).norm(), 0.5, 1e-12);
      if (k > 1) {
        EXPECT_LE((points[k].p_L - points[k - 1].p_L).norm(), step + 1e-12) << step;
      }
    }
  }
}

TEST(CollisionPoints, ACapsuleOfNoLengthIsOneSphere) {
  std::vector<CollisionPointModel> points;
  ASSERT_TRUE(placeSpheresAlongCapsule(0, capsule({0, 0, 0.3}, {0, 0, 0.3}, 0.04), 0.01, &points));
  ASSERT_EQ(points.size(), 1u);
  EXPECT_EQ(points[0].p_L, Eigen::Vector3d(0, 0, 0.3));
  EXPECT_EQ(points[0].radius, 0.04);
}

TEST(CollisionPoints, MoreThanTenThousandGapsAreRefusedAndNothingIsAdded) {
  std::vector<CollisionPointModel> points;
  // exactly 10,000 gaps of 1 mm: accepted
  ASSERT_TRUE(placeSpheresAlongCapsule(0, capsule({0, 0, 0}, {10.0, 0, 0}, 0.01), 1e-3, &points));
  EXPECT_EQ(points.size(), 10001u);
  points.clear();
  EXPECT_FALSE(placeSpheresAlongCapsule(0, capsule({0, 0, 0}, {10.1, 0, 0}, 0.01), 1e-3, &points));
  EXPECT_FALSE(placeSpheresAlongCapsule(0, capsule({0, 0, 0}, {1e98, 0, 0}, 0.01), 1e-3, &points));
  EXPECT_FALSE(placeSpheresAlongCapsule(0, capsule({0, 0, 0}, {1, 0, 0}, 0.01), 0.0, &points));
  EXPECT_TRUE(points.empty());
}

}  // namespace
}  // namespace glissade
