// Welding a triangle soup: coincident corners become one vertex, within a tolerance relative to
// the mesh's size, checked against the indexed mesh the soup was made from.
#include "glissade/io/weld_vertices.h"

#include <gtest/gtest.h>

#include <random>

#include "engine/io/mesh_fixtures.h"

namespace glissade {
namespace {

// `mesh` as a soup, every triangle with its own corners, each moved by up to `jitter` [m]
TriangleSoup soupOf(const TriangleSoup& mesh, double jitter, std::uint64_t seed) {
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> offset(-jitter, jitter);
  TriangleSoup soup;
  for (const auto& t : mesh.triangles) {
    const int first = static_cast<int>(soup.vertices.size());
    for (int corner : t) {
      soup.vertices.push_back(mesh.vertices[corner] + Eigen::Vector3d(offset(rng), offset(rng), offset(rng)) / std::sqrt(3.0));
    }
    soup.triangles.push_back({first, first + 1, first + 2});
  }
  return soup;
}

TEST(WeldVertices, ASoupOfATorusWeldsBackToTheIndexedTorus) {
  const TriangleSoup torus = testing::torusMesh(0.3, 0.1, 48, 24);
  const double diagonal = std::sqrt(0.8 * 0.8 * 2.0 + 0.2 * 0.2);  // its 0.8 x 0.8 x 0.2 box
  // corners moved by a tenth of the tolerance: each welds onto its first copy
  const TriangleSoup soup = soupOf(torus, 1e-7 * diagonal, 42);
  ASSERT_EQ(soup.vertices.size(), 3 * torus.triangles.size());
  EXPECT_GT(testing::openEdges(soup), 0);
  int welded = 0;
  const TriangleSoup mesh = weldVertices(soup, kWeldTolerance, &welded);
  EXPECT_EQ(mesh.vertices.size(), torus.vertices.size());
  EXPECT_EQ(welded, static_cast<int>(soup.vertices.size() - torus.vertices.size()));
  ASSERT_EQ(mesh.triangles.size(), torus.triangles.size());
  EXPECT_EQ(testing::openEdges(mesh), 0);
  // each welded triangle's corners are its torus triangle's, to the jitter
  for (std::size_t t = 0; t < mesh.triangles.size(); ++t) {
    for (int k = 0; k < 3; ++k) {
      EXPECT_LE((mesh.vertices[mesh.triangles[t][k]] - torus.vertices[torus.triangles[t][k]]).norm(),
                2e-7 * diagonal);
    }
  }
}

TEST(WeldVertices, TheToleranceIsRelativeToTheMeshSize) {
  // the same soup in millimetres welds the same way, and corners 10 tolerances apart stay apart
  const TriangleSoup torus = testing::torusMesh(0.3, 0.1, 16, 8);
  TriangleSoup soup = soupOf(torus, 0.0, 1);
  TriangleSoup millimetres = soup;
  for (Eigen::Vector3d& v : millimetres.vertices) v *= 1000.0;
  EXPECT_EQ(weldVertices(soup).vertices.size(), torus.vertices.size());
  EXPECT_EQ(weldVertices(millimetres).vertices.size(), torus.vertices.size());
  const TriangleSoup apart = soupOf(torus, 1e-5, 2);  // about 10 tolerances of a 0.8 m mesh
  EXPECT_GT(weldVertices(apart).vertices.size(), 2 * torus.vertices.size());
  EXPECT_EQ(weldVertices(apart, 1e-4).vertices.size(), torus.vertices.size());
}

TEST(WeldVertices, CollapsedTrianglesAreDroppedAndUnusedPointsKept) {
  TriangleSoup soup;
  soup.vertices = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {1e-9, 0, 0}, {0, 0, 1}, {5, 5, 5}};
  soup.triangles = {{0, 1, 2}, {0, 3, 4}, {3, 1, 4}};
  int welded = -1;
  const TriangleSoup mesh = weldVertices(soup, kWeldTolerance, &welded);
  EXPECT_EQ(welded, 1);
  ASSERT_EQ(mesh.vertices.size(), 5u);
  EXPECT_EQ(mesh.vertices[0], Eigen::Vector3d(0, 0, 0));  // the earliest copy is kept
  EXPECT_EQ(mesh.vertices[4], Eigen::Vector3d(5, 5, 5));  // a point no triangle names
  ASSERT_EQ(mesh.triangles.size(), 2u);                   // {0, 3, 4} collapsed
  EXPECT_EQ(mesh.triangles[1], (std::array<int, 3>{0, 1, 3}));
}

TEST(WeldVertices, EmptyAndSinglePointMeshesAreReturnedAsTheyAre) {
  EXPECT_TRUE(weldVertices(TriangleSoup{}).vertices.empty());
  TriangleSoup same;
  same.vertices = {{1, 2, 3}, {1, 2, 3}, {1, 2, 3}};
  same.triangles = {{0, 1, 2}};
  const TriangleSoup point = weldVertices(same);
  EXPECT_EQ(point.vertices.size(), 1u);
  EXPECT_TRUE(point.triangles.empty());
}

}  // namespace
}  // namespace glissade
