// Flat regions split so that no piece's convex hull reaches far from the region (over free space
// beside it): checked on a square (nothing to split), an L and a floor with a hole, against a
// finer grid of its own over each piece's hull (distances to the triangles by brute force).
#include "flat_region_split.h"

#include <algorithm>
#include <cmath>
#include <functional>
#include <set>
#include <vector>

#include <gtest/gtest.h>

namespace glissade {
namespace {

using Eigen::Vector2d;
using Eigen::Vector3d;

// A grid of `cell` squares over [0, w] x [0, h] on z = 0, two triangles each, without the cells
// `skip` drops; only the vertices the triangles use are kept.
TriangleSoup floorGrid(double w, double h, double cell, const std::function<bool(double, double)>& skip) {
  TriangleSoup grid;
  const int nx = static_cast<int>(std::lround(w / cell)), ny = static_cast<int>(std::lround(h / cell));
  for (int j = 0; j <= ny; ++j) {
    for (int i = 0; i <= nx; ++i) grid.vertices.emplace_back(cell * i, cell * j, 0.0);
  }
  for (int j = 0; j < ny; ++j) {
    for (int i = 0; i < nx; ++i) {
      if (skip(cell * (i + 0.5), cell * (j + 0.5))) continue;
      const int a = j * (nx + 1) + i;
      grid.triangles.push_back({a, a + 1, a + nx + 2});
      grid.triangles.push_back({a, a + nx + 2, a + nx + 1});
    }
  }
  return keepTriangles(grid, std::vector<bool>(grid.triangles.size(), true));
}

// The largest distance from a point of the piece's convex hull (on a 1 cm grid, the hull found by
// brute force over its vertices' pairs) to the region's triangles [m].
double farthestHullPoint(const TriangleSoup& region, const std::vector<int>& piece) {
  std::vector<std::array<Vector2d, 3>> triangles;
  for (const auto& t : region.triangles) {
    triangles.push_back({region.vertices[t[0]].head<2>(), region.vertices[t[1]].head<2>(), region.vertices[t[2]].head<2>()});
  }
  // the hull's edges: pairs with every vertex on one side
  std::vector<std::pair<Vector2d, Vector2d>> edges;
  for (int a : piece) {
    for (int b : piece) {
      const Vector2d p = region.vertices[a].head<2>(), q = region.vertices[b].head<2>();
      if ((q - p).norm() < 1e-12) continue;
      bool left = true;
      for (int c : piece) {
        const Vector2d r = region.vertices[c].head<2>() - p;
        left = left && (q - p).x() * r.y() - (q - p).y() * r.x() >= -1e-12;
      }
      if (left) edges.push_back({p, q});
    }
  }
  auto inside = [&](const Vector2d& x) {
    return std::all_of(edges.begin(), edges.end(), [&](const auto& e) {
      const Vector2d d = e.second - e.first, r = x - e.first;
      return d.x() * r.y() - d.y() * r.x() >= 0.0;
    });
  };
  auto toSegment = [](const Vector2d& x, const Vector2d& s, const Vector2d& t) {
    const double u = std::clamp((x - s).dot(t - s) / (t - s).squaredNorm(), 0.0, 1.0);
    return (x - s - u * (t - s)).norm();
  };
  double farthest = 0.0;
  for (double x = 0.005; x < 6.0; x += 0.01) {
    for (double y = 0.005; y < 5.0; y += 0.01) {
      const Vector2d p(x, y);
      if (!inside(p)) continue;
      double nearest = 1e300;
      for (const auto& t : triangles) {
        // inside the triangle, or the distance to its edges
        double s[3];
        for (int k = 0; k < 3; ++k) {
          const Vector2d d = t[(k + 1) % 3] - t[k], r = p - t[k];
          s[k] = d.x() * r.y() - d.y() * r.x();
        }
        if ((s[0] >= 0 && s[1] >= 0 && s[2] >= 0) || (s[0] <= 0 && s[1] <= 0 && s[2] <= 0)) {
          nearest = 0.0;
          break;
        }
        nearest = std::min({nearest, toSegment(p, t[0], t[1]), toSegment(p, t[1], t[2]), toSegment(p, t[2], t[0])});
      }
      farthest = std::max(farthest, nearest);
    }
  }
  return farthest;
}

TEST(FlatRegionSplit, AConvexRegionIsOnePiece) {
  const TriangleSoup square = floorGrid(2.0, 1.0, 0.25, [](double, double) { return false; });
  const auto pieces = splitFlatRegion(square, Vector3d::UnitZ(), 0.05, 32);
  ASSERT_EQ(pieces.size(), 1u);
  EXPECT_EQ(pieces[0].size(), square.vertices.size());
}

TEST(FlatRegionSplit, AnLAndAFloorWithAHoleAreSplitUntilNoHullReachesFarFromTheRegion) {
  const double concavity = 0.08;
  const TriangleSoup l_floor = floorGrid(6.0, 5.0, 0.25, [](double x, double y) { return x > 3.0 && y > 2.5; });
  const TriangleSoup holed = floorGrid(6.0, 5.0, 0.25, [](double x, double y) {
    return x > 2.5 && x < 3.5 && y > 2.0 && y < 3.0;  // a cabinet's footprint
  });
  for (const TriangleSoup* region : {&l_floor, &holed}) {
    const auto pieces = splitFlatRegion(*region, Vector3d::UnitZ(), concavity, 64);
    EXPECT_GE(pieces.size(), 2u);
    EXPECT_LT(pieces.size(), 64u);  // the bound was not what stopped it
    std::set<int> covered;
    for (const std::vector<int>& piece : pieces) {
      covered.insert(piece.begin(), piece.end());
      // the split's own grid is half the concavity apart: allow that much more
      EXPECT_LE(farthestHullPoint(*region, piece), concavity + 0.5 * concavity);
    }
    EXPECT_EQ(covered.size(), region->vertices.size());  // every vertex in some piece
  }
}

TEST(FlatRegionSplit, StopsAtTheMostPieces) {
  const TriangleSoup l_floor = floorGrid(6.0, 5.0, 0.25, [](double x, double y) { return x > 3.0 && y > 2.5; });
  EXPECT_LE(splitFlatRegion(l_floor, Vector3d::UnitZ(), 0.01, 5).size(), 5u);
  EXPECT_EQ(splitFlatRegion(l_floor, Vector3d::UnitZ(), 0.01, 1).size(), 1u);
}

}  // namespace
}  // namespace glissade
