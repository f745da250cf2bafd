#include "flat_region_split.h"

#include "median_split.h"

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <deque>
#include <iterator>
#include <unordered_map>

#include <CGAL/Simple_cartesian.h>
#include <CGAL/convex_hull_2.h>
#include <Eigen/Geometry>

namespace glissade {
namespace {

using Eigen::Vector2d;
using Point2 = CGAL::Simple_cartesian<double>::Point_2;

// The distance from p to the triangle abc in the plane (0 inside).
double distanceToTriangle(const Vector2d& p, const Vector2d& a, const Vector2d& b, const Vector2d& c) {
  auto cross = [](const Vector2d& u, const Vector2d& w) { return u.x() * w.y() - u.y() * w.x(); };
  const double s1 = cross(b - a, p - a), s2 = cross(c - b, p - b), s3 = cross(a - c, p - c);
  if ((s1 >= 0 && s2 >= 0 && s3 >= 0) || (s1 <= 0 && s2 <= 0 && s3 <= 0)) return 0.0;
  auto toSegment = [](const Vector2d& q, const Vector2d& s, const Vector2d& t) {
    const Vector2d st = t - s;
    const double len2 = st.squaredNorm();
    const double u = len2 > 0.0 ? std::clamp((q - s).dot(st) / len2, 0.0, 1.0) : 0.0;
    return (q - s - u * st).norm();
  };
  return std::min({toSegment(p, a, b), toSegment(p, b, c), toSegment(p, c, a)});
}

// The region's triangles in square buckets of side `cell`: a bucket holds every triangle within
// `cell` of it.
struct Buckets {
  double cell = 1.0;
  Vector2d origin = Vector2d::Zero();
  std::unordered_map<std::uint64_t, std::vector<int>> triangles;

  long index(double x, double o) const { return static_cast<long>(std::floor((x - o) / cell)); }
  static std::uint64_t key(long i, long j) {
    return static_cast<std::uint64_t>(i) << 32 ^ static_cast<std::uint32_t>(j);
  }
  const std::vector<int>* near(const Vector2d& p) const {
    const auto it = triangles.find(key(index(p.x(), origin.x()), index(p.y(), origin.y())));
    return it == triangles.end() ? nullptr : &it->second;
  }
};

Buckets bucketTriangles(const std::vector<Vector2d>& uv, const TriangleSoup& region, double cell) {
  Buckets buckets;
  buckets.cell = cell;
  Eigen::AlignedBox2d box;
  for (const Vector2d& p : uv) box.extend(p);
  buckets.origin = box.min();
  for (std::size_t t = 0; t < region.triangles.size(); ++t) {
    Eigen::AlignedBox2d reach;
    for (int v : region.triangles[t]) reach.extend(uv[v]);
    const long i0 = buckets.index(reach.min().x() - cell, box.min().x());
    const long i1 = buckets.index(reach.max().x() + cell, box.min().x());
    const long j0 = buckets.index(reach.min().y() - cell, box.min().y());
    const long j1 = buckets.index(reach.max().y() + cell, box.min().y());
    for (long i = i0; i <= i1; ++i) {
      for (long j = j0; j <= j1; ++j) {
        buckets.triangles[Buckets::key(i, j)].push_back(static_cast<int>(t));
      }
    }
  }
  return buckets;
}

// Whether the convex hull of the piece's triangles holds a grid point farther than `concavity`
// (at most the buckets' cell) from every triangle of the region: free space the hull would cover.
bool coversFarFromTheRegion(const std::vector<Vector2d>& uv, const TriangleSoup& region,
                            const std::vector<int>& piece, const Buckets& buckets, double concavity) {
  std::vector<Point2> points, hull;
  for (int t : piece) {
    for (int v : region.triangles[t]) points.emplace_back(uv[v].x(), uv[v].y());
  }
  CGAL::convex_hull_2(points.begin(), points.end(), std::back_inserter(hull));
  if (hull.size() < 3) return false;
  Eigen::AlignedBox2d box;
  for (const Point2& h : hull) box.extend(Vector2d(h.x(), h.y()));
  // the grid: half the concavity apart, coarser where that would be over 200,000 points
  double spacing = 0.5 * concavity;
  const Vector2d size = box.sizes();
  if (size.x() * size.y() / (spacing * spacing) > 2e5) spacing = std::sqrt(size.x() * size.y() / 2e5);
  // counter-clockwise hull: inside when left of every edge
  auto insideHull = [&](const Vector2d& p) {
    for (std::size_t k = 0; k < hull.size(); ++k) {
      const Point2& a = hull[k];
      const Point2& b = hull[(k + 1) % hull.size()];
      if ((b.x() - a.x()) * (p.y() - a.y()) - (b.y() - a.y()) * (p.x() - a.x()) < 0.0) return false;
    }
    return true;
  };
  for (double x = box.min().x() + 0.5 * spacing; x < box.max().x(); x += spacing) {
    for (double y = box.min().y() + 0.5 * spacing; y < box.max().y(); y += spacing) {
      const Vector2d p(x, y);
      if (!insideHull(p)) continue;
      const std::vector<int>* candidates = buckets.near(p);
      const bool near = candidates != nullptr && std::any_of(candidates->begin(), candidates->end(), [&](int t) {
        const auto& tri = region.triangles[t];
        return distanceToTriangle(p, uv[tri[0]], uv[tri[1]], uv[tri[2]]) <= concavity;
      });
      if (!near) return true;
    }
  }
  return false;
}

}  // namespace

std::vector<std::vector<int>> splitFlatRegion(const TriangleSoup& region, const Eigen::Vector3d& normal,
                                              double concavity, int most_pieces) {
  // the plane's coordinates
  const Eigen::Vector3d u = normal.unitOrthogonal(), v = normal.cross(u);
  std::vector<Vector2d> uv;
  uv.reserve(region.vertices.size());
  for (const Eigen::Vector3d& p : region.vertices) uv.emplace_back(u.dot(p), v.dot(p));
  std::vector<Vector2d> centroids;
  for (const auto& t : region.triangles) centroids.push_back((uv[t[0]] + uv[t[1]] + uv[t[2]]) / 3.0);

  // buckets of the concavity's size, but at most 512 across the region (a bucket then holds more
  // triangles than it must, never fewer)
  Eigen::AlignedBox2d extent;
  for (const Vector2d& p : uv) extent.extend(p);
  const Buckets buckets = bucketTriangles(uv, region, std::max(concavity, extent.sizes().maxCoeff() / 512.0));
  std::vector<std::vector<int>> done;
  std::deque<std::vector<int>> pending(1);
  for (std::size_t t = 0; t < region.triangles.size(); ++t) pending[0].push_back(static_cast<int>(t));
  while (!pending.empty()) {
    std::vector<int> piece = std::move(pending.front());
    pending.pop_front();
    const bool room_to_split = static_cast<int>(done.size() + pending.size()) + 2 <= most_pieces;
    const bool holds = piece.size() < 2 || !room_to_split || !(concavity > 0.0) ||
                       !coversFarFromTheRegion(uv, region, piece, buckets, concavity);
    if (holds) {
      done.push_back(std::move(piece));
      continue;
    }
    // cut at the median across the longest principal axis of the centroids
    pending.push_back(splitAtMedian<2>(&piece, [&](int t) -> const Vector2d& { return centroids[t]; }));
    pending.push_back(std::move(piece));
  }
  // each piece's vertices, each once
  std::vector<std::vector<int>> pieces;
  for (const std::vector<int>& piece : done) {
    std::vector<int> vertices;
    for (int t : piece) vertices.insert(vertices.end(), region.triangles[t].begin(), region.triangles[t].end());
    std::sort(vertices.begin(), vertices.end());
    vertices.erase(std::unique(vertices.begin(), vertices.end()), vertices.end());
    pieces.push_back(std::move(vertices));
  }
  return pieces;
}

}  // namespace glissade
