// The capsule around a convex part: it encloses every point (with the margin), and is tight on
// points taken from a capsule.
#include "glissade/geometry/enclosing_capsule.h"

#include <algorithm>
#include <array>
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

// A triangle soup (each triangle its own vertices, as binary STL) of an L-shaped bar: every
// point of every triangle (its corners and random points inside it) lies in the capsules, the
// L gets more than one capsule and less volume than one capsule around it all.
TEST(EnclosingCapsuleTest, CapsulesAroundAMeshContainEveryTriangleWhole) {
  std::mt19937 rng(11);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  std::vector<Vector3d> vertices;
  std::vector<std::array<int, 3>> triangles;
  auto box = [&](const Vector3d& lo, const Vector3d& hi, int n) {
    // random triangles with corners on the box's surface
    for (int t = 0; t < n; ++t) {
      for (int k = 0; k < 3; ++k) {
        Vector3d p(lo.x() + u(rng) * (hi.x() - lo.x()), lo.y() + u(rng) * (hi.y() - lo.y()),
                   lo.z() + u(rng) * (hi.z() - lo.z()));
        const int axis = t % 3;
        p[axis] = (k + t) % 2 ? lo[axis] : hi[axis];
        vertices.push_back(p);
      }
      const int base = static_cast<int>(vertices.size()) - 3;
      triangles.push_back({base, base + 1, base + 2});
    }
  };
  box(Vector3d(0, 0, 0), Vector3d(0.4, 0.05, 0.05), 600);
  box(Vector3d(0.35, 0, 0), Vector3d(0.4, 0.05, 0.3), 600);
  for (int max_capsules : {1, 3, 6}) {
    const std::vector<CapsuleModel> capsules = enclosingCapsules(vertices, triangles, max_capsules);
    ASSERT_GE(capsules.size(), 1u);
    ASSERT_LE(static_cast<int>(capsules.size()), max_capsules);
    auto outside = [&](const Vector3d& p) {
      double best = 1e9;
      for (const CapsuleModel& c : capsules) best = std::min(best, segmentDistance(p, c.p_L_a, c.p_L_b) - c.radius);
      return best;
    };
    for (const std::array<int, 3>& t : triangles) {
      for (int k = 0; k < 4; ++k) {
        double a = u(rng), b = u(rng);
        if (a + b > 1) a = 1 - a, b = 1 - b;
        const Vector3d p = k < 3 ? vertices[t[k]]
                                 : vertices[t[0]] + a * (vertices[t[1]] - vertices[t[0]]) +
                                       b * (vertices[t[2]] - vertices[t[0]]);
        ASSERT_LE(outside(p), 1e-12) << max_capsules;
      }
    }
    // the check can fail: a point half a metre off the bar's far end
    EXPECT_GT(outside(Vector3d(-0.5, 0.025, 0.025)), 0.0);
    if (max_capsules > 1) {
      EXPECT_GT(capsules.size(), 1u);
      double volume = 0.0;
      for (const CapsuleModel& c : capsules) volume += capsuleVolume(c);
      const std::vector<CapsuleModel> one = enclosingCapsules(vertices, triangles, 1);
      EXPECT_LT(volume, 0.7 * capsuleVolume(one[0]));
    }
  }
}

}  // namespace
}  // namespace glissade
