#include "glissade/io/triangle_soup.h"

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

}  // namespace
}  // namespace glissade
