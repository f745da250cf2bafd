// The near-planar regions the convex decomposition clusters apart: checked on meshes whose
// planes are known (a box, folded sheets, a noisy floor) and, over seeded random height fields,
// against the definition itself (every triangle near its region's plane, regions joined across
// shared edges only).
#include "planar_regions.h"

#include <cmath>
#include <map>
#include <random>
#include <set>
#include <utility>
#include <vector>

#include <gtest/gtest.h>

namespace glissade {
namespace {

using Eigen::Vector3d;

// A grid of (n + 1) x (n + 1) vertices over [0, size]^2 at heights z(x, y), two triangles per cell.
template <typename Height>
TriangleSoup heightField(int n, double size, Height z) {
  TriangleSoup soup;
  for (int j = 0; j <= n; ++j) {
    for (int i = 0; i <= n; ++i) {
      const double x = size * i / n, y = size * j / n;
      soup.vertices.emplace_back(x, y, z(x, y));
    }
  }
  for (int j = 0; j < n; ++j) {
    for (int i = 0; i < n; ++i) {
      const int a = j * (n + 1) + i, b = a + 1, c = a + n + 1, d = c + 1;
      soup.triangles.push_back({a, b, d});
      soup.triangles.push_back({a, d, c});
    }
  }
  return soup;
}

Vector3d unitNormal(const TriangleSoup& soup, const std::array<int, 3>& t) {
  return (soup.vertices[t[1]] - soup.vertices[t[0]]).cross(soup.vertices[t[2]] - soup.vertices[t[0]]).normalized();
}

// Every triangle within the tolerances of its region's plane, and each region connected through
// shared edges (checked by a union-find of its own).
void expectRegionsHold(const TriangleSoup& soup, const PlanarRegions& regions, double max_distance,
                       double max_angle) {
  ASSERT_EQ(regions.of_triangle.size(), soup.triangles.size());
  const std::size_t count = regions.normals.size();
  ASSERT_EQ(regions.offsets.size(), count);
  ASSERT_EQ(regions.sizes.size(), count);
  std::vector<int> sizes(count, 0);
  for (std::size_t t = 0; t < soup.triangles.size(); ++t) {
    const int r = regions.of_triangle[t];
    ASSERT_GE(r, 0);
    ASSERT_LT(r, static_cast<int>(count));
    ++sizes[r];
    EXPECT_GE(std::abs(unitNormal(soup, soup.triangles[t]).dot(regions.normals[r])), std::cos(max_angle) - 1e-12);
    for (int v : soup.triangles[t]) {
      EXPECT_LE(std::abs(regions.normals[r].dot(soup.vertices[v]) - regions.offsets[r]), max_distance + 1e-12);
    }
  }
  for (std::size_t r = 0; r < count; ++r) EXPECT_EQ(sizes[r], regions.sizes[r]) << "region " << r;
  // connected: triangles of one region sharing an edge, merged, give one set per region
  std::vector<int> parent(soup.triangles.size());
  for (std::size_t t = 0; t < parent.size(); ++t) parent[t] = static_cast<int>(t);
  auto find = [&](int t) {
    while (parent[t] != t) t = parent[t] = parent[parent[t]];
    return t;
  };
  std::map<std::pair<int, int>, std::vector<int>> by_edge;
  for (std::size_t t = 0; t < soup.triangles.size(); ++t) {
    for (int k = 0; k < 3; ++k) {
      const int a = soup.triangles[t][k], b = soup.triangles[t][(k + 1) % 3];
      by_edge[{std::min(a, b), std::max(a, b)}].push_back(static_cast<int>(t));
    }
  }
  for (const auto& [edge, beside] : by_edge) {
    for (int u : beside) {
      if (regions.of_triangle[u] == regions.of_triangle[beside[0]]) parent[find(u)] = find(beside[0]);
    }
  }
  std::map<int, std::set<int>> roots;
  for (std::size_t t = 0; t < soup.triangles.size(); ++t) roots[regions.of_triangle[t]].insert(find(static_cast<int>(t)));
  for (const auto& [r, sets] : roots) EXPECT_EQ(sets.size(), 1u) << "region " << r << " is not connected";
}

TEST(PlanarRegions, ABoxHasOneRegionPerFace) {
  TriangleSoup box;
  for (int i = 0; i < 8; ++i) box.vertices.emplace_back(i & 1 ? 2.0 : 0.0, i & 2 ? 1.0 : 0.0, i & 4 ? 3.0 : 0.0);
  const int quads[6][4] = {{0, 2, 3, 1}, {4, 5, 7, 6}, {0, 1, 5, 4}, {2, 6, 7, 3}, {0, 4, 6, 2}, {1, 3, 7, 5}};
  for (const auto& q : quads) {
    box.triangles.push_back({q[0], q[1], q[2]});
    box.triangles.push_back({q[0], q[2], q[3]});
  }
  const PlanarRegions regions = findPlanarRegions(box, 1e-3, 5.0 * M_PI / 180.0);
  ASSERT_EQ(regions.normals.size(), 6u);
  for (int face = 0; face < 6; ++face) {
    EXPECT_EQ(regions.of_triangle[2 * face], regions.of_triangle[2 * face + 1]);
    EXPECT_EQ(regions.sizes[regions.of_triangle[2 * face]], 2);
  }
  // the planes are the box's: each normal an axis, each offset a face's coordinate
  for (std::size_t r = 0; r < 6; ++r) {
    EXPECT_NEAR(regions.normals[r].cwiseAbs().maxCoeff(), 1.0, 1e-12);
    const int axis = [&] { int k; regions.normals[r].cwiseAbs().maxCoeff(&k); return k; }();
    const double face = std::abs(regions.offsets[r]);
    EXPECT_TRUE(face < 1e-12 || std::abs(face - Vector3d(2, 1, 3)[axis]) < 1e-12) << r;
  }
  expectRegionsHold(box, regions, 1e-3, 5.0 * M_PI / 180.0);
}

TEST(PlanarRegions, AFoldSharperThanTheAngleSeparatesTwoHalves) {
  // a 1 x 1 m sheet folded along x = 0.5 by `degrees`
  for (const double degrees : {10.0, 30.0, 60.0}) {
    SCOPED_TRACE(degrees);
    const double slope = std::tan(degrees * M_PI / 180.0);
    const TriangleSoup sheet = heightField(10, 1.0, [&](double x, double) { return x > 0.5 ? slope * (x - 0.5) : 0.0; });
    const PlanarRegions regions = findPlanarRegions(sheet, 0.01, 5.0 * M_PI / 180.0);
    ASSERT_EQ(regions.normals.size(), 2u);
    EXPECT_EQ(regions.sizes[0], 100);
    EXPECT_EQ(regions.sizes[1], 100);
    for (std::size_t t = 0; t < sheet.triangles.size(); ++t) {
      const bool right = sheet.vertices[sheet.triangles[t][0]].x() + sheet.vertices[sheet.triangles[t][1]].x() +
                             sheet.vertices[sheet.triangles[t][2]].x() > 1.5;
      EXPECT_EQ(regions.of_triangle[t], regions.of_triangle[right ? sheet.triangles.size() - 1 : 0]);
    }
    expectRegionsHold(sheet, regions, 0.01, 5.0 * M_PI / 180.0);
  }
}

TEST(PlanarRegions, AGentleFoldIsOneRegionWithinTheDistanceAndSplitBeyondIt) {
  // a 2 degree fold: within 5 degrees; its far edge 0.5 sin(2 deg) = 17 mm off the other half's plane
  const double slope = std::tan(2.0 * M_PI / 180.0);
  const TriangleSoup sheet = heightField(10, 1.0, [&](double x, double) { return x > 0.5 ? slope * (x - 0.5) : 0.0; });
  EXPECT_EQ(findPlanarRegions(sheet, 0.05, 5.0 * M_PI / 180.0).normals.size(), 1u);
  const PlanarRegions tight = findPlanarRegions(sheet, 0.005, 5.0 * M_PI / 180.0);
  EXPECT_GT(tight.normals.size(), 1u);
  expectRegionsHold(sheet, tight, 0.005, 5.0 * M_PI / 180.0);
}

TEST(PlanarRegions, CoplanarPiecesWithoutASharedEdgeAreRegionsOfTheirOwn) {
  TriangleSoup soup = heightField(4, 1.0, [](double, double) { return 0.0; });
  const TriangleSoup other = heightField(4, 1.0, [](double, double) { return 0.0; });
  const int base = static_cast<int>(soup.vertices.size());
  for (const Vector3d& v : other.vertices) soup.vertices.push_back(v + Vector3d(2, 0, 0));
  for (const auto& t : other.triangles) soup.triangles.push_back({t[0] + base, t[1] + base, t[2] + base});
  soup.triangles.push_back({0, 0, 1});  // degenerate: a region of its own
  const PlanarRegions regions = findPlanarRegions(soup, 1e-3, 5.0 * M_PI / 180.0);
  ASSERT_EQ(regions.normals.size(), 3u);
  EXPECT_EQ(regions.sizes[regions.of_triangle[0]], 32);
  EXPECT_EQ(regions.sizes[regions.of_triangle[32]], 32);
  EXPECT_EQ(regions.sizes[regions.of_triangle[64]], 1);
  EXPECT_NE(regions.of_triangle[0], regions.of_triangle[32]);
}

TEST(PlanarRegions, RandomHeightFieldsKeepEveryTriangleNearItsRegionsPlane) {
  // seeded bumpy floors, noisy floors and terraces: the definition holds whatever the shape
  for (unsigned seed = 1; seed <= 40; ++seed) {
    SCOPED_TRACE(seed);
    std::mt19937 rng(seed);
    std::uniform_real_distribution<double> u(-1.0, 1.0);
    const double bump = 0.2 * std::abs(u(rng)), noise = 0.004 * std::abs(u(rng)), step = 0.3 * u(rng);
    const double fx = 3.0 + 3.0 * std::abs(u(rng)), fy = 3.0 + 3.0 * std::abs(u(rng));
    std::vector<double> jitter(21 * 21);
    for (double& j : jitter) j = noise * u(rng);
    int k = 0;
    const TriangleSoup floor = heightField(20, 2.0, [&](double x, double y) {
      return bump * std::sin(fx * x) * std::cos(fy * y) + (x > 1.0 ? step : 0.0) + jitter[k++];
    });
    const double max_distance = 0.002 + 0.01 * std::abs(u(rng));
    const double max_angle = (2.0 + 10.0 * std::abs(u(rng))) * M_PI / 180.0;
    expectRegionsHold(floor, findPlanarRegions(floor, max_distance, max_angle), max_distance, max_angle);
  }
}

}  // namespace
}  // namespace glissade
