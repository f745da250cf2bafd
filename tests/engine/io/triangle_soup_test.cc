#include "glissade/io/triangle_soup.h"

#include <algorithm>
#include <limits>
#include <random>

#include <gtest/gtest.h>

namespace glissade {
namespace {

using Eigen::Vector3d;

TEST(TriangleSoup, KeepTrianglesKeepsTheMarkedOnesAndOnlyTheirVertices) {
  // a fan of four triangles about vertex 0, and a vertex no triangle uses
  const TriangleSoup fan{{{0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {0, 1, 0}, {-1, 1, 0}, {-1, 0, 0}, {9, 9, 9}},
                         {{0, 1, 2}, {0, 2, 3}, {0, 3, 4}, {0, 4, 5}}};
  const TriangleSoup kept = keepTriangles(fan, {false, true, false, true});
  ASSERT_EQ(kept.triangles.size(), 2u);
  ASSERT_EQ(kept.vertices.size(), 5u);  // 0, 2, 3, 4, 5: in the order of first use
  for (int k = 0; k < 2; ++k) {
    const auto& before = fan.triangles[k == 0 ? 1 : 3];
    for (int c = 0; c < 3; ++c) EXPECT_EQ(kept.vertices[kept.triangles[k][c]], fan.vertices[before[c]]);
  }
  EXPECT_EQ(kept.vertices[0], fan.vertices[0]);
  EXPECT_EQ(kept.vertices[1], fan.vertices[2]);
  EXPECT_TRUE(keepTriangles(fan, {false, false, false, false}).vertices.empty());
  const TriangleSoup all = keepTriangles(fan, {true, true, true, true});
  EXPECT_EQ(all.triangles, fan.triangles);  // the used vertices were already first, in order
  EXPECT_EQ(all.vertices.size(), 6u);
}

// Barycentric coordinates of p's projection on the plane of (a, b, c).
Eigen::Vector3d barycentric(const Vector3d& p, const Vector3d& a, const Vector3d& b, const Vector3d& c) {
  const Vector3d e0 = b - a, e1 = c - a, d = p - a;
  const double d00 = e0.dot(e0), d01 = e0.dot(e1), d11 = e1.dot(e1);
  const double d20 = d.dot(e0), d21 = d.dot(e1);
  const double det = d00 * d11 - d01 * d01;
  const double v = (d11 * d20 - d01 * d21) / det, w = (d00 * d21 - d01 * d20) / det;
  return {1.0 - v - w, v, w};
}

TEST(TriangleSoup, SurfaceSamplesCoverEveryTriangleWithinTheSpacing) {
  // random triangles of every shape (slivers, obtuse, near-right), each checked alone: every
  // point drawn on it lies within the spacing of one of its samples or corners, and every
  // sample lies on the triangle
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> unit(-1.0, 1.0);
  const double spacing = 0.05;
  int sampled = 0;
  for (int trial = 0; trial < 300; ++trial) {
    const double scale = trial % 3 == 0 ? 0.04 : (trial % 3 == 1 ? 0.3 : 1.5);
    Vector3d a(unit(rng), unit(rng), unit(rng)), b(unit(rng), unit(rng), unit(rng));
    a *= scale;
    b *= scale;
    Vector3d c = trial % 5 == 0 ? Vector3d(a + 0.5 * (b - a) + 1e-3 * Vector3d(unit(rng), unit(rng), unit(rng)))
                                : Vector3d(scale * Vector3d(unit(rng), unit(rng), unit(rng)));
    const TriangleSoup mesh{{a, b, c}, {{0, 1, 2}}};
    const std::vector<Vector3d> samples = surfaceSamples(mesh, spacing);
    ASSERT_EQ(samples.size(), surfaceSampleCount(mesh, spacing));
    sampled += samples.empty() ? 0 : 1;
    const Vector3d normal = (b - a).cross(c - a).normalized();
    for (const Vector3d& s : samples) {
      EXPECT_NEAR(normal.dot(s - a), 0.0, 1e-12);
      const Vector3d w = barycentric(s, a, b, c);
      EXPECT_GE(w.minCoeff(), -1e-6);  // rounding of the slivers' coordinates
      EXPECT_NE(s, a);
      EXPECT_NE(s, b);
      EXPECT_NE(s, c);
    }
    std::uniform_real_distribution<double> coordinate(0.0, 1.0);
    for (int k = 0; k < 200; ++k) {
      double u = coordinate(rng), v = coordinate(rng);
      if (u + v > 1.0) u = 1.0 - u, v = 1.0 - v;
      const Vector3d p = a + u * (b - a) + v * (c - a);
      double nearest = std::min({(p - a).norm(), (p - b).norm(), (p - c).norm()});
      for (const Vector3d& s : samples) nearest = std::min(nearest, (p - s).norm());
      EXPECT_LE(nearest, spacing) << "trial " << trial;
    }
  }
  EXPECT_GT(sampled, 150);  // most triangles are larger than the spacing
}

TEST(TriangleSoup, SurfaceSamplesOfASquareMetreGoAsItsAreaOverTheStepSquared) {
  // two triangles of a 1 m square: about 1 / (0.8 * 0.05)^2 = 625 samples, and none on a
  // triangle smaller than the step
  const TriangleSoup square{{{0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {0, 1, 0}}, {{0, 1, 2}, {0, 2, 3}}};
  const std::size_t count = surfaceSampleCount(square, 0.05);
  EXPECT_GT(count, 625u);
  EXPECT_LT(count, 2 * 625u);
  const TriangleSoup small{{{0, 0, 0}, {0.025, 0, 0}, {0, 0.025, 0}}, {{0, 1, 2}}};  // 3.5 cm across
  EXPECT_TRUE(surfaceSamples(small, 0.05).empty());
  const TriangleSoup degenerate{{{0, 0, 0}, {1, 0, 0}, {0.5, 0, 0}}, {{0, 1, 2}}};
  const std::vector<Vector3d> line = surfaceSamples(degenerate, 0.05);
  EXPECT_EQ(line.size(), 24u);  // along its longest edge, 0.04 apart, the ends left out
  for (const Vector3d& p : line) EXPECT_EQ(p.y(), 0.0);
}

}  // namespace
}  // namespace glissade
