// The capsule around a convex part: it encloses every point (with the margin), and is tight on
// points taken from a capsule.
#include "glissade/geometry/enclosing_capsule.h"

#include <algorithm>
#include <cmath>
#include <random>

#include <gtest/gtest.h>

namespace glissade {
namespace {

using Eigen::Vector3d;

double segmentDistance(const Vector3d& p, const Vector3d& a, const Vector3d& b) {
  const Vector3d ab = b - a;
  const double t = ab.squaredNorm() > 0 ? std::clamp((p - a).dot(ab) / ab.squaredNorm(), 0.0, 1.0) : 0.0;
  return (p - (a + t * ab)).norm();
}

TEST(EnclosingCapsuleTest, EnclosesRandomPointSetsWithTheirMargin) {
  std::mt19937 rng(3);
  std::normal_distribution<double> g(0.0, 1.0);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  for (int trial = 0; trial < 200; ++trial) {
    const Vector3d stretch(0.01 + 0.3 * u(rng), 0.01 + 0.1 * u(rng), 0.01 + 0.05 * u(rng));
    const Eigen::Matrix3d R = Eigen::Quaterniond(g(rng), g(rng), g(rng), g(rng)).normalized().toRotationMatrix();
    std::vector<Vector3d> points;
    const int n = 1 + trial % 60;
    for (int i = 0; i < n; ++i) points.push_back(R * Vector3d(g(rng), g(rng), g(rng)).cwiseProduct(stretch));
    const double margin = 0.002 * (trial % 3);
    const CapsuleModel c = enclosingCapsule(points, margin);
    for (const Vector3d& p : points) {
      ASSERT_LE(segmentDistance(p, c.p_L_a, c.p_L_b), c.radius - margin + 1e-9) << trial;
      // with the margin: the ball of radius `margin` around each point is inside too
      const Vector3d away = R * Vector3d(g(rng), g(rng), g(rng)).normalized() * margin;
      ASSERT_LE(segmentDistance(p + away, c.p_L_a, c.p_L_b), c.radius + 1e-9) << trial;
    }
  }
}

TEST(EnclosingCapsuleTest, IsTightOnPointsOfACapsule) {
  // the two end caps' poles and a ring of the cylinder: the capsule they came from
  const Vector3d a(0.1, 0.2, 0.3), b(0.1, 0.2, 0.7);
  const double r = 0.05;
  std::vector<Vector3d> points = {a - Vector3d(0, 0, r), b + Vector3d(0, 0, r)};
  for (int k = 0; k < 16; ++k) {
    const double phi = 2 * M_PI * k / 16;
    for (double z : {0.3, 0.5, 0.7}) points.emplace_back(0.1 + r * std::cos(phi), 0.2 + r * std::sin(phi), z);
  }
  const CapsuleModel c = enclosingCapsule(points, 0.0);
  EXPECT_NEAR(c.radius, r, 1e-9);
  EXPECT_NEAR((c.p_L_b - c.p_L_a).norm(), 0.4, 1e-6);
  EXPECT_NEAR(std::min((c.p_L_a - a).norm(), (c.p_L_a - b).norm()), 0.0, 1e-6);
  // one point is a sphere of the margin's radius
  const CapsuleModel one = enclosingCapsule({Vector3d(1, 2, 3)}, 0.01);
  EXPECT_EQ(one.p_L_a, one.p_L_b);
  EXPECT_NEAR(one.radius, 0.01, 1e-11);
}

}  // namespace
}  // namespace glissade
