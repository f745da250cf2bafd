#include "glissade/geometry/convex_decomposition.h"

#include "bullet_hull.h"
#include "flat_region_split.h"
#include "median_split.h"
#include "planar_regions.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <limits>
#include <numeric>
#include <optional>
#include <string>
#include <unordered_map>
#include <utility>

#include <CGAL/Polygon_mesh_processing/polygon_soup_to_polygon_mesh.h>
#include <CGAL/Simple_cartesian.h>
#include <CGAL/Surface_mesh.h>
// CGAL 6 renamed the edge-count stop predicate (the old name is deprecated there)
#if __has_include(<CGAL/Surface_mesh_simplification/Policies/Edge_collapse/Edge_count_stop_predicate.h>)
#include <CGAL/Surface_mesh_simplification/Policies/Edge_collapse/Edge_count_stop_predicate.h>
#define GLISSADE_CGAL_EDGE_COUNT_STOP Edge_count_stop_predicate
#else
#include <CGAL/Surface_mesh_simplification/Policies/Edge_collapse/Count_stop_predicate.h>
#define GLISSADE_CGAL_EDGE_COUNT_STOP Count_stop_predicate
#endif
#include <CGAL/Surface_mesh_simplification/edge_collapse.h>
#include <Eigen/Eigenvalues>
#include <Eigen/Geometry>
#include <HACD/hacdHACD.h>

#include "glissade/io/input_error.h"

namespace glissade {
namespace {

using Eigen::Vector3d;
using Clock = std::chrono::steady_clock;

double secondsSince(Clock::time_point start) {
  return std::chrono::duration<double>(Clock::now() - start).count();
}

// A convex polytope as triangles (fans of Bullet's hull facets) with their outward planes.
struct Polytope {
  std::vector<Vector3d> vertices;             // the exact input points on the hull
  std::vector<std::array<int, 3>> triangles;  // indices into `vertices`
  std::vector<Vector3d> normals;              // outward unit normal of each triangle
  std::vector<double> offsets;                // normal . x = offset on each triangle's plane
  Vector3d centre = Vector3d::Zero();         // mean of the vertices
  double radius = 0.0;                        // bounding sphere about `centre` [m]
  double volume = 0.0;                        // [m^3]
};

// The convex hull of `points` with Bullet; its vertices are the exact input points.
Polytope computeHull(const std::vector<Vector3d>& points) {
  Polytope hull;
  if (points.empty()) return hull;
  const BulletHull bullet = bulletHull(points);
  for (int i : bullet.input_index) hull.vertices.push_back(points[i]);
  if (hull.vertices.empty()) hull.vertices = points;  // Bullet gives nothing for 1-2 points
  for (const std::vector<int>& loop : bullet.faces) {
    // fan the facet into triangles
    for (std::size_t i = 1; i + 1 < loop.size(); ++i) {
      hull.triangles.push_back({loop[0], loop[i], loop[i + 1]});
    }
  }
  for (const Vector3d& p : hull.vertices) hull.centre += p;
  hull.centre /= static_cast<double>(hull.vertices.size());
  for (auto& t : hull.triangles) {
    // outward: the centre (inside the hull) behind every facet; Bullet's facet loops are not
    // all wound the same way
    if ((hull.vertices[t[1]] - hull.vertices[t[0]]).cross(hull.vertices[t[2]] - hull.vertices[t[0]]).dot(
            hull.vertices[t[0]] - hull.centre) < 0.0) {
      std::swap(t[1], t[2]);
    }
    const Vector3d& a = hull.vertices[t[0]];
    const Vector3d& b = hull.vertices[t[1]];
    const Vector3d& c = hull.vertices[t[2]];
    const Vector3d n = (b - a).cross(c - a);
    hull.volume += a.dot(b.cross(c)) / 6.0;
    const Vector3d unit = n.norm() > 0.0 ? Vector3d(n.normalized()) : Vector3d::Zero();
    hull.normals.push_back(unit);
    hull.offsets.push_back(unit.dot(a));
  }
  hull.volume = std::max(0.0, hull.volume);
  for (const Vector3d& p : hull.vertices) hull.radius = std::max(hull.radius, (p - hull.centre).norm());
  return hull;
}

// The closest point to p on the triangle abc (Ericson, Real-Time Collision Detection 5.1.5).
Vector3d closestOnTriangle(const Vector3d& p, const Vector3d& a, const Vector3d& b,
                           const Vector3d& c) {
  const Vector3d ab = b - a, ac = c - a, ap = p - a;
  const double d1 = ab.dot(ap), d2 = ac.dot(ap);
  if (d1 <= 0.0 && d2 <= 0.0) return a;
  const Vector3d bp = p - b;
  const double d3 = ab.dot(bp), d4 = ac.dot(bp);
  if (d3 >= 0.0 && d4 <= d3) return b;
  const double vc = d1 * d4 - d3 * d2;
  if (vc <= 0.0 && d1 >= 0.0 && d3 <= 0.0) return a + d1 / (d1 - d3) * ab;
  const Vector3d cp = p - c;
  const double d5 = ab.dot(cp), d6 = ac.dot(cp);
  if (d6 >= 0.0 && d5 <= d6) return c;
  const double vb = d5 * d2 - d1 * d6;
  if (vb <= 0.0 && d2 >= 0.0 && d6 <= 0.0) return a + d2 / (d2 - d6) * ac;
  const double va = d3 * d6 - d5 * d4;
  if (va <= 0.0 && d4 - d3 >= 0.0 && d5 - d6 >= 0.0) {
    return b + (d4 - d3) / ((d4 - d3) + (d5 - d6)) * (c - b);
  }
  const double denom = va + vb + vc;
  if (denom <= 0.0) {
    // a degenerate triangle: the nearest of its edges
    Vector3d best = a;
    for (const auto& [s, t] : {std::pair{a, b}, std::pair{b, c}, std::pair{c, a}}) {
      const Vector3d st = t - s;
      const double len2 = st.squaredNorm();
      const double u = len2 > 0.0 ? std::clamp((p - s).dot(st) / len2, 0.0, 1.0) : 0.0;
      const Vector3d q = s + u * st;
      if ((p - q).squaredNorm() < (p - best).squaredNorm()) best = q;
    }
    return best;
  }
  return a + ab * (vb / denom) + ac * (vc / denom);
}

// The closest point to p on the segment st.
Vector3d closestOnSegment(const Vector3d& p, const Vector3d& s, const Vector3d& t) {
  const Vector3d st = t - s;
  const double len2 = st.squaredNorm();
  const double u = len2 > 0.0 ? std::clamp((p - s).dot(st) / len2, 0.0, 1.0) : 0.0;
  return s + u * st;
}

// The exact Euclidean distance from p to the polytope: 0 inside all facet planes, else the
// distance to its nearest boundary triangle (segments for a hull without facets) [m].
double distanceToPolytope(const Vector3d& p, const Polytope& hull) {
  bool inside = hull.volume > 0.0;
  for (std::size_t t = 0; t < hull.triangles.size() && inside; ++t) {
    if (hull.normals[t].dot(p) > hull.offsets[t]) inside = false;
  }
  if (inside) return 0.0;
  double best2 = std::numeric_limits<double>::infinity();
  for (const auto& t : hull.triangles) {
    const Vector3d q =
        closestOnTriangle(p, hull.vertices[t[0]], hull.vertices[t[1]], hull.vertices[t[2]]);
    best2 = std::min(best2, (p - q).squaredNorm());
  }
  if (hull.triangles.empty()) {
    for (std::size_t i = 0; i < hull.vertices.size(); ++i) {
      for (std::size_t j = i; j < hull.vertices.size(); ++j) {
        const Vector3d q = closestOnSegment(p, hull.vertices[i], hull.vertices[j]);
        best2 = std::min(best2, (p - q).squaredNorm());
      }
    }
  }
  return std::sqrt(best2);
}

// The largest signed distance of p outside the polytope's facet planes [m].
double planeExcess(const Vector3d& p, const Polytope& hull) {
  double excess = -std::numeric_limits<double>::infinity();
  for (std::size_t t = 0; t < hull.triangles.size(); ++t) {
    excess = std::max(excess, hull.normals[t].dot(p) - hull.offsets[t]);
  }
  return excess;
}

// Reduces the hull of `points` to at most `max_vertices` of its vertices, greedily: from a
// spanning tetrahedron, repeatedly add the vertex farthest outside the current hull.
Polytope reduceHull(const std::vector<Vector3d>& points, int max_vertices) {
  Polytope full = computeHull(points);
  if (static_cast<int>(full.vertices.size()) <= max_vertices || full.volume <= 0.0) return full;
  const std::vector<Vector3d>& candidates = full.vertices;
  const int n = static_cast<int>(candidates.size());
  std::vector<bool> chosen(n, false);
  std::vector<Vector3d> subset;
  auto choose = [&](int i) {
    chosen[i] = true;
    subset.push_back(candidates[i]);
  };
  // the spanning tetrahedron: the extreme pair along x, then the farthest from their line,
  // then the farthest from their plane
  auto argmax = [&](const std::function<double(const Vector3d&)>& score) {
    int best = -1;
    double best_score = -1.0;
    for (int i = 0; i < n; ++i) {
      if (chosen[i]) continue;
      const double s = score(candidates[i]);
      if (s > best_score) best_score = s, best = i;
    }
    return best;
  };
  choose(argmax([&](const Vector3d& p) { return (p - full.centre).norm(); }));
  choose(argmax([&](const Vector3d& p) { return (p - subset[0]).norm(); }));
  const Vector3d axis = (subset[1] - subset[0]).normalized();
  choose(argmax([&](const Vector3d& p) { return (p - subset[0]).cross(axis).norm(); }));
  const Vector3d normal = (subset[1] - subset[0]).cross(subset[2] - subset[0]).normalized();
  choose(argmax([&](const Vector3d& p) { return std::abs((p - subset[0]).dot(normal)); }));
  Polytope reduced = computeHull(subset);
  while (static_cast<int>(subset.size()) < max_vertices) {
    // the candidate farthest outside the current hull's planes
    int best = -1;
    double best_excess = 0.0;
    for (int i = 0; i < n; ++i) {
      if (chosen[i]) continue;
      const double excess = planeExcess(candidates[i], reduced);
      if (excess > best_excess) best_excess = excess, best = i;
    }
    if (best < 0) break;
    choose(best);
    reduced = computeHull(subset);
  }
  return reduced;
}

// The hull of a part's points, reduced to options.max_hull_vertices, as a slab where the part is
// thin: along each of its two thinnest principal axes (and the third, for a single point), a
// part thinner than
// options.slab_thickness (or flat: thinner than 1e-6 of its extent, or than `least`) has its
// points pushed onto the two faces of a slab that thick (at least 1e-3 of its extent and
// `least`) about its mid-plane. The slab contains every point (each lies between its two
// pushed copies), and the hull spans a volume. `slab` is set when it is one.
Polytope partHull(const std::vector<Vector3d>& points, const DecompositionOptions& options,
                  double least, bool* slab) {
  *slab = false;
  if (points.empty()) return Polytope{};
  // the principal axes, thinnest first
  Vector3d mean = Vector3d::Zero();
  for (const Vector3d& p : points) mean += p;
  mean /= static_cast<double>(points.size());
  Eigen::Matrix3d scatter = Eigen::Matrix3d::Zero();
  for (const Vector3d& p : points) scatter += (p - mean) * (p - mean).transpose();
  const Eigen::Matrix3d axes = Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d>(scatter).eigenvectors();
  Vector3d lo = Vector3d::Constant(std::numeric_limits<double>::infinity());
  Vector3d hi = -lo;
  for (const Vector3d& p : points) {
    const Vector3d s = axes.transpose() * p;
    lo = lo.cwiseMin(s);
    hi = hi.cwiseMax(s);
  }
  const double extent = hi[2] - lo[2];
  // pushed onto slab faces along each thin axis
  std::vector<Vector3d> thick;
  const std::vector<Vector3d>* hull_points = &points;
  for (int k = 0; k < 3; ++k) {
    // (the longest axis only when the part is a point)
    const double range = hi[k] - lo[k];
    double wanted = k < 2 ? options.slab_thickness : 0.0;
    if (range <= 1e-6 * extent || range <= least) wanted = std::max({wanted, 1e-3 * extent, least});
    if (range >= wanted) continue;
    *slab = true;
    const Vector3d n = axes.col(k);
    const double mid = 0.5 * (lo[k] + hi[k]);
    std::vector<Vector3d> pushed;
    pushed.reserve(2 * hull_points->size());
    for (const Vector3d& p : *hull_points) {
      const Vector3d q = p - (n.dot(p) - mid) * n;
      pushed.push_back(q + 0.5 * wanted * n);
      pushed.push_back(q - 0.5 * wanted * n);
    }
    thick = std::move(pushed);
    hull_points = &thick;
  }
  return reduceHull(*hull_points, options.max_hull_vertices);
}

// The largest distance of the points `members` of `points` to `hull` [m].
double marginOf(const Polytope& hull, const std::vector<Vector3d>& points, const std::vector<int>& members) {
  double margin = 0.0;
  for (int i : members) margin = std::max(margin, distanceToPolytope(points[i], hull));
  return margin;
}

// Decimates `mesh` with CGAL's edge collapses down to about `target` triangles. Returns false,
// leaving `out` alone, when the soup is not a polygon mesh CGAL accepts.
bool decimateWithCgal(const TriangleSoup& mesh, int target, TriangleSoup* out) {
  using Kernel = CGAL::Simple_cartesian<double>;
  using SurfaceMesh = CGAL::Surface_mesh<Kernel::Point_3>;
  namespace PMP = CGAL::Polygon_mesh_processing;
  namespace SMS = CGAL::Surface_mesh_simplification;

  std::vector<Kernel::Point_3> points;
  points.reserve(mesh.vertices.size());
  for (const Vector3d& v : mesh.vertices) points.emplace_back(v.x(), v.y(), v.z());
  std::vector<std::array<std::size_t, 3>> polygons;
  polygons.reserve(mesh.triangles.size());
  for (const auto& t : mesh.triangles) {
    if (t[0] == t[1] || t[1] == t[2] || t[2] == t[0]) continue;
    polygons.push_back({static_cast<std::size_t>(t[0]), static_cast<std::size_t>(t[1]),
                        static_cast<std::size_t>(t[2])});
  }
  if (!PMP::is_polygon_soup_a_polygon_mesh(polygons)) return false;
  SurfaceMesh surface;
  PMP::polygon_soup_to_polygon_mesh(points, polygons, surface);
  if (!CGAL::is_triangle_mesh(surface)) return false;

  // the stop predicate counts edges: a closed triangle mesh has 3/2 edges per triangle
  SMS::GLISSADE_CGAL_EDGE_COUNT_STOP<SurfaceMesh> stop(static_cast<std::size_t>(target) * 3 / 2);
  SMS::edge_collapse(surface, stop);
  surface.collect_garbage();

  TriangleSoup result;
  for (const auto v : surface.vertices()) {
    const Kernel::Point_3& p = surface.point(v);
    result.vertices.emplace_back(p.x(), p.y(), p.z());
  }
  for (const auto f : surface.faces()) {
    std::array<int, 3> t{};
    int k = 0;
    for (const auto v : CGAL::vertices_around_face(surface.halfedge(f), surface)) {
      if (k < 3) t[k] = static_cast<int>(v.idx());
      ++k;
    }
    if (k == 3) result.triangles.push_back(t);
  }
  *out = std::move(result);
  return true;
}

// Decimates `mesh` by vertex clustering: vertices in one cell of a grid sized for about
// `target` triangles merge into their mean, and triangles that collapse are dropped.
TriangleSoup decimateByClustering(const TriangleSoup& mesh, int target) {
  double area = 0.0;
  Eigen::AlignedBox3d box;
  for (const Vector3d& v : mesh.vertices) box.extend(v);
  for (const auto& t : mesh.triangles) {
    const Vector3d& a = mesh.vertices[t[0]];
    area += 0.5 * (mesh.vertices[t[1]] - a).cross(mesh.vertices[t[2]] - a).norm();
  }
  // a surface meshed at spacing h has about 2 area / h^2 triangles
  double cell = std::sqrt(2.0 * area / std::max(1, target));
  if (!(cell > 0.0)) cell = std::max(box.diagonal().norm(), 1e-9);
  // the cell of every vertex, and one merged vertex per cell
  std::unordered_map<long long, int> cell_vertex;
  std::vector<Vector3d> sums;
  std::vector<int> counts;
  std::vector<int> remap(mesh.vertices.size());
  for (std::size_t i = 0; i < mesh.vertices.size(); ++i) {
    const Eigen::Vector3d g = ((mesh.vertices[i] - box.min()) / cell).array().floor();
    const long long key = (static_cast<long long>(g.x()) * 2097152LL + static_cast<long long>(g.y())) *
                              2097152LL + static_cast<long long>(g.z());
    auto [it, inserted] = cell_vertex.try_emplace(key, static_cast<int>(sums.size()));
    if (inserted) {
      sums.push_back(Vector3d::Zero());
      counts.push_back(0);
    }
    sums[it->second] += mesh.vertices[i];
    ++counts[it->second];
    remap[i] = it->second;
  }
  TriangleSoup result;
  for (std::size_t c = 0; c < sums.size(); ++c) result.vertices.push_back(sums[c] / counts[c]);
  for (const auto& t : mesh.triangles) {
    const std::array<int, 3> r{remap[t[0]], remap[t[1]], remap[t[2]]};
    if (r[0] != r[1] && r[1] != r[2] && r[2] != r[0]) result.triangles.push_back(r);
  }
  return result;
}

// HACD reports its progress through a plain function pointer, without user data: the running
// decomposition's reporter is kept per thread.
thread_local const std::function<void(double)>* hacd_progress = nullptr;

bool reportHacdProgress(const char* /*message*/, double percent, double /*concavity*/,
                        std::size_t /*clusters*/) {
  if (hacd_progress != nullptr && *hacd_progress) (*hacd_progress)(std::clamp(percent / 100.0, 0.0, 1.0));
  return true;
}

// HACD's connection distance, of the mesh's bounding diagonal: separate components nearer than
// 1.5 % are joined (HACD's default, 30 of its 2,000)
constexpr double kConnectDistance = 0.015;
// clusters are merged past max_parts only within this many times the concavity asked for
constexpr double kMostMergeConcavity = 8.0;

// Runs HACD once on `mesh`, down to at least `min_clusters` clusters, and returns for every
// cluster the indices of its triangles' vertices (a vertex on the border of clusters is in each
// of them). `concavity` is the concavity allowed [m] (infinity: any), `connect_distance` the
// distance within which separate components are joined, of the mesh's bounding diagonal.
// `progress` is told the fraction of HACD's simplification done.
std::vector<std::vector<int>> runHacd(const TriangleSoup& mesh, std::size_t min_clusters,
                                      double concavity, double connect_distance,
                                      int max_hull_vertices,
                                      const std::function<void(double)>& progress) {
  // HACD rescales a copy of the points to a bounding diagonal of 2 * kScale, in place
  constexpr double kScale = 1000.0;  // HACD's default scale factor
  Eigen::AlignedBox3d box;
  std::vector<HACD::Vec3<HACD::Real>> points;
  points.reserve(mesh.vertices.size());
  for (const Vector3d& v : mesh.vertices) {
    points.emplace_back(v.x(), v.y(), v.z());
    box.extend(v);
  }
  std::vector<HACD::Vec3<long>> triangles;
  triangles.reserve(mesh.triangles.size());
  for (const auto& t : mesh.triangles) triangles.emplace_back(t[0], t[1], t[2]);
  const double diagonal = box.diagonal().norm();
  const double normalised_concavity =
      std::isfinite(concavity) && diagonal > 0.0 ? concavity / diagonal * 2.0 * kScale
                                                 : std::numeric_limits<double>::max();
  HACD::HACD hacd;
  hacd.SetPoints(points.data());
  hacd.SetNPoints(points.size());
  hacd.SetTriangles(triangles.data());
  hacd.SetNTriangles(triangles.size());
  hacd.SetNClusters(min_clusters);
  hacd.SetConcavity(normalised_concavity);
  hacd.SetConnectDist(connect_distance * 2.0 * kScale);
  hacd.SetAddExtraDistPoints(true);
  hacd.SetAddFacesPoints(false);
  hacd.SetNVerticesPerCH(static_cast<std::size_t>(max_hull_vertices));
  hacd.SetCallBack(&reportHacdProgress);
  std::vector<std::vector<int>> clusters;
  hacd_progress = &progress;
  const bool computed = hacd.Compute(false, false);
  hacd_progress = nullptr;
  if (!computed) return clusters;
  clusters.resize(hacd.GetNClusters());
  const long* partition = hacd.GetPartition();
  for (std::size_t t = 0; t < mesh.triangles.size(); ++t) {
    const long c = partition[t];
    if (c < 0 || c >= static_cast<long>(clusters.size())) continue;
    for (int v : mesh.triangles[t]) clusters[c].push_back(v);
  }
  for (std::vector<int>& c : clusters) {
    std::sort(c.begin(), c.end());
    c.erase(std::unique(c.begin(), c.end()), c.end());
  }
  clusters.erase(std::remove_if(clusters.begin(), clusters.end(), [](const auto& c) { return c.empty(); }),
                 clusters.end());
  return clusters;
}

// The convex clusters of `mesh`: for every cluster, the mesh vertices of its triangles. With
// options.planar_regions_apart, large near-planar regions (a floor, a wall, a table top) are
// split apart by splitFlatRegion, and HACD clusters the rest of the mesh. HACD measures no
// concavity in a flat cluster (an L-shaped floor became one convex slab), and a large flat
// cluster beside others in one graph had every merge with them measured by ray casts from all
// its points, which took up to 37 s on noise-free room clouds (docs/performance.md).
// `progress` is told the fraction done.
std::vector<std::vector<Vector3d>> clusterWithHacd(const TriangleSoup& mesh,
                                                   const DecompositionOptions& options,
                                                   const std::function<void(double)>& progress) {
  Eigen::AlignedBox3d box;
  for (const Vector3d& v : mesh.vertices) box.extend(v);
  const double diagonal = box.diagonal().norm();
  const double concavity = options.concavity * diagonal;
  // with planar_regions_apart, the large near-planar regions: within 1e-3 of the diagonal of a
  // plane and 5 degrees of its normal, at least 5 % of the triangles (and 32)
  PlanarRegions planar;
  std::vector<int> large;
  std::vector<bool> in_rest(mesh.triangles.size(), true);
  if (options.planar_regions_apart) {
    planar = findPlanarRegions(mesh, 1e-3 * diagonal, 5.0 * M_PI / 180.0);
    const int least = std::max(32, static_cast<int>(mesh.triangles.size() / 20));
    for (std::size_t r = 0; r < planar.sizes.size(); ++r) {
      if (planar.sizes[r] >= least) large.push_back(static_cast<int>(r));
    }
    for (std::size_t t = 0; t < mesh.triangles.size(); ++t) in_rest[t] = planar.sizes[planar.of_triangle[t]] < least;
  }
  const TriangleSoup rest = large.empty() ? mesh : keepTriangles(mesh, in_rest);

  // progress in proportion to the triangles clustered
  double done = 0.0;
  auto part_progress = [&](const TriangleSoup& part) {
    const double share = static_cast<double>(part.triangles.size()) / mesh.triangles.size();
    return [&progress, done, share](double f) {
      if (progress) progress(std::min(1.0, done + share * f));
    };
  };
  auto verticesOf = [](const TriangleSoup& part, const std::vector<std::vector<int>>& members) {
    std::vector<std::vector<Vector3d>> clusters(members.size());
    for (std::size_t c = 0; c < members.size(); ++c) {
      for (int v : members[c]) clusters[c].push_back(part.vertices[v]);
    }
    return clusters;
  };
  std::vector<std::vector<Vector3d>> planar_clusters;
  for (std::size_t k = 0; k < large.size(); ++k) {
    const int r = large[k];
    // what max_parts leaves this region: one part for each region after it and for the rest
    const int budget = std::max(1, options.max_parts - static_cast<int>(planar_clusters.size()) -
                                       static_cast<int>(large.size() - k - 1) - (rest.triangles.empty() ? 0 : 1));
    std::vector<bool> in_region(mesh.triangles.size());
    for (std::size_t t = 0; t < mesh.triangles.size(); ++t) in_region[t] = planar.of_triangle[t] == r;
    const TriangleSoup region = keepTriangles(mesh, in_region);
    std::vector<std::vector<Vector3d>> clusters =
        verticesOf(region, splitFlatRegion(region, planar.normals[r], concavity, budget));
    if (clusters.empty()) clusters.push_back(region.vertices);
    for (auto& c : clusters) planar_clusters.push_back(std::move(c));
    done += static_cast<double>(region.triangles.size()) / mesh.triangles.size();
  }
  std::vector<std::vector<Vector3d>> rest_clusters;
  if (!rest.triangles.empty()) {
    rest_clusters = verticesOf(rest, runHacd(rest, 1, concavity, kConnectDistance, options.max_hull_vertices,
                                             part_progress(rest)));
    if (rest_clusters.empty()) rest_clusters.push_back(rest.vertices);
  }
  // too many: the rest merged down to what max_parts leaves it, the concavity allowed doubled
  // until it fits or reaches kMostMergeConcavity times the concavity asked for. Never across
  // more than HACD's connection distance: clusters of things far apart (the seams of a room's
  // far walls) merged into one hull would fill the room's air with an obstacle
  const int wanted = std::max(1, options.max_parts - static_cast<int>(planar_clusters.size()));
  for (double allowed = 2.0 * concavity;
       static_cast<int>(rest_clusters.size()) > wanted && allowed <= kMostMergeConcavity * concavity;
       allowed *= 2.0) {
    done = 0.0;
    std::vector<std::vector<Vector3d>> merged =
        verticesOf(rest, runHacd(rest, static_cast<std::size_t>(wanted), allowed, kConnectDistance,
                                 options.max_hull_vertices, part_progress(rest)));
    if (!merged.empty()) rest_clusters = std::move(merged);
  }
  for (auto& c : rest_clusters) planar_clusters.push_back(std::move(c));
  return planar_clusters;
}

// The enclosed points in cubic cells of side `cell`, for nearness queries.
class PointGrid {
 public:
  PointGrid(const std::vector<Vector3d>& points, double cell) : points_(points), cell_(cell) {
    for (std::size_t i = 0; i < points.size(); ++i) cells_[key(points[i])].push_back(static_cast<int>(i));
  }
  // Whether some point lies within `cell` of p.
  bool anyNear(const Vector3d& p) const {
    const Eigen::Vector3d c = (p / cell_).array().floor();
    for (int dx = -1; dx <= 1; ++dx) {
      for (int dy = -1; dy <= 1; ++dy) {
        for (int dz = -1; dz <= 1; ++dz) {
          const auto it = cells_.find(key(c.x() + dx, c.y() + dy, c.z() + dz));
          if (it == cells_.end()) continue;
          for (int i : it->second) {
            if ((points_[i] - p).squaredNorm() <= cell_ * cell_) return true;
          }
        }
      }
    }
    return false;
  }

 private:
  static std::uint64_t key(double x, double y, double z) {
    auto bits = [](double v) { return static_cast<std::uint64_t>(static_cast<std::int64_t>(v)) & 0x1FFFFF; };
    return bits(x) << 42 | bits(y) << 21 | bits(z);
  }
  std::uint64_t key(const Vector3d& p) const {
    const Eigen::Vector3d c = (p / cell_).array().floor();
    return key(c.x(), c.y(), c.z());
  }
  const std::vector<Vector3d>& points_;
  double cell_;
  std::unordered_map<std::uint64_t, std::vector<int>> cells_;
};

// Whether the hull holds a point of a grid (spaced half the grid's cell, or coarser to keep to
// 20,000 points) farther than the grid's cell from every enclosed point: free space it covers.
bool coversFreeSpace(const Polytope& hull, const PointGrid& grid, double free_distance) {
  if (hull.triangles.empty() || hull.volume <= 0.0) return false;
  Eigen::AlignedBox3d box;
  for (const Vector3d& v : hull.vertices) box.extend(v);
  const Vector3d size = box.sizes();
  const double spacing = std::max(0.5 * free_distance, std::cbrt(size.prod() / 20000.0));
  for (double x = box.min().x() + 0.5 * spacing; x < box.max().x(); x += spacing) {
    for (double y = box.min().y() + 0.5 * spacing; y < box.max().y(); y += spacing) {
      for (double z = box.min().z() + 0.5 * spacing; z < box.max().z(); z += spacing) {
        const Vector3d p(x, y, z);
        if (planeExcess(p, hull) <= 0.0 && !grid.anyNear(p)) return true;
      }
    }
  }
  return false;
}

// Where to cut a part that covers free space: across one of its principal axes, at 1/8, 2/8,
// ..., 7/8 of its points, whichever leaves the least hull volume in its two halves (estimated on
// at most 2,000 of its points). A wedge of a room's floor and wall, cut at its median along its
// length, stays two wedges; cut across at the corner, it becomes two slabs.
struct FreeSpaceCut {
  Vector3d axis;
  double fraction = 0.5;
};
FreeSpaceCut leastVolumeCut(const std::vector<int>& members, const std::vector<Vector3d>& enclosed,
                            const DecompositionOptions& options, double least_thickness) {
  auto position = [&](int i) -> const Vector3d& { return enclosed[i]; };
  const Eigen::Matrix3d axes = principalAxes<3>(members, position);
  FreeSpaceCut best{axes.col(2), 0.5};
  constexpr std::size_t kMostSampled = 2000;
  const std::size_t stride = (members.size() + kMostSampled - 1) / kMostSampled;
  std::vector<int> sample;
  for (std::size_t k = 0; k < members.size(); k += stride) sample.push_back(members[k]);
  if (sample.size() < 16) return best;
  double least = std::numeric_limits<double>::infinity();
  std::vector<Vector3d> lower, upper;
  for (int a = 2; a >= 0; --a) {
    const Vector3d axis = axes.col(a);
    std::vector<int> sorted = sample;
    std::sort(sorted.begin(), sorted.end(),
              [&](int i, int j) { return axis.dot(enclosed[i]) < axis.dot(enclosed[j]); });
    for (int eighth = 1; eighth < 8; ++eighth) {
      const std::size_t cut = sorted.size() * eighth / 8;
      lower.clear();
      upper.clear();
      for (std::size_t k = 0; k < sorted.size(); ++k) (k < cut ? lower : upper).push_back(enclosed[sorted[k]]);
      bool slab = false;
      const double volume = partHull(lower, options, least_thickness, &slab).volume +
                            partHull(upper, options, least_thickness, &slab).volume;
      if (volume < least) least = volume, best = {axis, eighth / 8.0};
    }
  }
  return best;
}

void validate(const TriangleSoup& mesh, const std::vector<Vector3d>& enclosed,
              bool points_alone, const DecompositionOptions& options) {
  if ((mesh.vertices.empty() || mesh.triangles.empty()) && !(points_alone && !enclosed.empty())) {
    throw InputError("convex decomposition: the mesh has no triangles");
  }
  for (std::size_t i = 0; i < enclosed.size(); ++i) {
    if (!enclosed[i].allFinite()) {
      throw InputError("convex decomposition: point " + std::to_string(i) +
                       " is not finite; expected finite coordinates");
    }
  }
  for (std::size_t i = 0; i < mesh.vertices.size(); ++i) {
    if (!mesh.vertices[i].allFinite()) {
      throw InputError("convex decomposition: vertex " + std::to_string(i) +
                       " is not finite; expected finite coordinates");
    }
  }
  const int n = static_cast<int>(mesh.vertices.size());
  for (std::size_t t = 0; t < mesh.triangles.size(); ++t) {
    for (int v : mesh.triangles[t]) {
      if (v < 0 || v >= n) {
        throw InputError("convex decomposition: triangle " + std::to_string(t) + ": index " +
                         std::to_string(v) + ": expected an index in [0, " +
                         std::to_string(n) + ")");
      }
    }
  }
  if (options.max_parts < 1 || options.max_hull_vertices < 4 || !(options.concavity >= 0.0) ||
      !(options.max_margin >= 0.0) || options.part_budget < 1 || !(options.slab_thickness >= 0.0) ||
      !(options.max_free_distance > 0.0)) {
    throw InputError("convex decomposition: options: max_parts " +
                     std::to_string(options.max_parts) + ", max_hull_vertices " +
                     std::to_string(options.max_hull_vertices) + ", concavity " +
                     std::to_string(options.concavity) + ", max_margin " +
                     std::to_string(options.max_margin) + ", part_budget " +
                     std::to_string(options.part_budget) + ", slab_thickness " +
                     std::to_string(options.slab_thickness) + ", max_free_distance " +
                     std::to_string(options.max_free_distance) +
                     ": expected max_parts >= 1, max_hull_vertices >= 4, concavity >= 0, "
                     "max_margin >= 0, part_budget >= 1, slab_thickness >= 0, max_free_distance > 0");
  }
}

}  // namespace

double meshVolume(const TriangleSoup& mesh) {
  // tetrahedra from the vertices' centroid: the same as from the origin for a closed mesh, and
  // for a mesh with holes (a scan) it does not change when the mesh is moved
  Vector3d o = Vector3d::Zero();
  for (const Vector3d& v : mesh.vertices) o += v;
  if (!mesh.vertices.empty()) o /= static_cast<double>(mesh.vertices.size());
  double volume = 0.0;
  for (const auto& t : mesh.triangles) {
    const Vector3d a = mesh.vertices[t[0]] - o, b = mesh.vertices[t[1]] - o, c = mesh.vertices[t[2]] - o;
    volume += a.dot(b.cross(c)) / 6.0;
  }
  return volume;
}

double convexHullVolume(const std::vector<Vector3d>& points) {
  if (points.size() < 4) return 0.0;
  return computeHull(points).volume;
}

std::vector<ConvexPart> decomposeConvex(const TriangleSoup& mesh,
                                        const DecompositionOptions& options,
                                        DecompositionReport* report,
                                        const std::function<void(double fraction)>& progress) {
  validate(mesh, mesh.vertices, false, options);
  return decomposeConvex(mesh, mesh.vertices, options, report, progress);
}

std::vector<ConvexPart> decomposeConvex(const TriangleSoup& mesh,
                                        const std::vector<Vector3d>& enclosed,
                                        const DecompositionOptions& options,
                                        DecompositionReport* report,
                                        const std::function<void(double fraction)>& progress) {
  validate(mesh, enclosed, true, options);
  // the fraction told never goes back (HACD may run a second time, to merge)
  double told = 0.0;
  auto tell = [&](double fraction) {
    told = std::max(told, fraction);
    if (progress) progress(told);
  };
  DecompositionReport r;
  r.input_vertices = static_cast<int>(mesh.vertices.size());
  r.input_triangles = static_cast<int>(mesh.triangles.size());
  r.mesh_volume = std::abs(meshVolume(mesh));
  tell(0.0);
  Eigen::AlignedBox3d box;
  for (const Vector3d& v : enclosed) box.extend(v);
  const double least_thickness = std::max(1e-6 * box.diagonal().norm(), 1e-9);

  // decimate a large mesh, by edge collapses where CGAL takes it, else by clustering; a very
  // large one (over 50 times the target: a 500,000-triangle scan) is clustered to 25 times the
  // target first, as edge collapses all the way take 20 s there (the parts enclose every vertex
  // of the mesh as given whichever way it was decimated)
  auto start = Clock::now();
  TriangleSoup decimated;
  const TriangleSoup* input = &mesh;
  if (r.input_triangles > options.decimate_to_triangles) {
    TriangleSoup clustered;
    const TriangleSoup* collapsed = &mesh;
    if (r.input_triangles / 50 > options.decimate_to_triangles) {
      clustered = decimateByClustering(mesh, 25 * options.decimate_to_triangles);
      if (!clustered.triangles.empty()) collapsed = &clustered;
    }
    if (!decimateWithCgal(*collapsed, options.decimate_to_triangles, &decimated)) {
      decimated = decimateByClustering(mesh, options.decimate_to_triangles);
    }
    if (!decimated.triangles.empty()) input = &decimated;
  }
  r.decimated_triangles = static_cast<int>(input->triangles.size());
  r.seconds_decimate = secondsSince(start);
  tell(0.1);

  // convex clusters of the decimated mesh (without a surface, all the points as one)
  start = Clock::now();
  std::vector<std::vector<Vector3d>> clusters;
  if (!input->triangles.empty()) {
    clusters = clusterWithHacd(*input, options, [&](double hacd_fraction) { tell(0.1 + 0.5 * hacd_fraction); });
  }
  if (clusters.empty()) clusters.push_back(input->triangles.empty() ? enclosed : input->vertices);
  r.seconds_decompose = secondsSince(start);
  tell(0.6);

  // every cluster's hull, reduced to max_hull_vertices (a slab where it is thin)
  start = Clock::now();
  std::vector<Polytope> hulls;
  std::vector<bool> slabs;
  for (const auto& cluster : clusters) {
    bool slab = false;
    Polytope hull = partHull(cluster, options, least_thickness, &slab);
    if (!hull.vertices.empty()) {
      hulls.push_back(std::move(hull));
      slabs.push_back(slab);
    }
  }
  tell(0.7);

  // every enclosed point to its nearest hull; a part's margin is its farthest point
  std::vector<double> margins(hulls.size(), 0.0);
  std::vector<std::vector<int>> members(hulls.size());
  std::vector<std::pair<double, int>> order(hulls.size());
  for (std::size_t i = 0; i < enclosed.size(); ++i) {
    const Vector3d& p = enclosed[i];
    // bounding spheres give lower bounds: visit the hulls nearest first, stop when none can win
    for (std::size_t h = 0; h < hulls.size(); ++h) {
      order[h] = {std::max(0.0, (p - hulls[h].centre).norm() - hulls[h].radius),
                  static_cast<int>(h)};
    }
    std::sort(order.begin(), order.end());
    double best = std::numeric_limits<double>::infinity();
    int best_hull = 0;
    for (const auto& [lower_bound, h] : order) {
      if (lower_bound >= best) break;
      const double d = distanceToPolytope(p, hulls[h]);
      if (d < best) best = d, best_hull = h;
      if (best == 0.0) break;
    }
    margins[best_hull] = std::max(margins[best_hull], best);
    members[best_hull].push_back(static_cast<int>(i));
    if (i % 4096 == 0) tell(0.7 + 0.15 * static_cast<double>(i) / enclosed.size());
  }

  // parts over the margin bound: rebuilt on the points they enclose (no longer the decimated
  // surface's), then the worst split in two at its median across its longest principal axis,
  // until every margin is within the bound or the budget is spent; then, the same way, parts
  // that hold free space (farther than max_free_distance from every enclosed point), the
  // largest first
  const bool check_free = std::isfinite(options.max_free_distance);
  std::vector<bool> free(hulls.size(), false);
  if (std::isfinite(options.max_margin) || check_free) {
    std::optional<PointGrid> grid;
    if (check_free) grid.emplace(enclosed, options.max_free_distance);
    auto checkFree = [&](std::size_t h) {
      free[h] = check_free && members[h].size() >= 2 && coversFreeSpace(hulls[h], *grid, options.max_free_distance);
    };
    auto rebuild = [&](std::size_t h) {
      std::vector<Vector3d> points;
      points.reserve(members[h].size());
      for (int i : members[h]) points.push_back(enclosed[i]);
      bool slab = false;
      hulls[h] = partHull(points, options, least_thickness, &slab);
      slabs[h] = slab;
      margins[h] = marginOf(hulls[h], enclosed, members[h]);
      checkFree(h);
    };
    for (std::size_t h = 0; h < hulls.size(); ++h) {
      if (margins[h] > options.max_margin && !members[h].empty()) {
        rebuild(h);
      } else {
        checkFree(h);
      }
    }
    while (static_cast<int>(hulls.size()) < options.part_budget) {
      // the worst part of two points or more (one point lies in its own hull) over the margin
      // bound, else the largest holding free space
      std::size_t worst = hulls.size();
      for (std::size_t h = 0; h < hulls.size(); ++h) {
        if (members[h].size() >= 2 && margins[h] > options.max_margin &&
            (worst == hulls.size() || margins[h] > margins[worst])) {
          worst = h;
        }
      }
      if (worst == hulls.size()) {
        for (std::size_t h = 0; h < hulls.size(); ++h) {
          if (free[h] && (worst == hulls.size() || hulls[h].volume > hulls[worst].volume)) worst = h;
        }
      }
      if (worst == hulls.size()) break;
      // the median across the longest principal axis of its points; a part over free space is
      // cut where its two hulls hold the least volume
      auto position = [&](int i) -> const Vector3d& { return enclosed[i]; };
      std::vector<int> upper;
      if (margins[worst] > options.max_margin) {
        upper = splitAtMedian<3>(&members[worst], position);
      } else {
        const FreeSpaceCut cut = leastVolumeCut(members[worst], enclosed, options, least_thickness);
        upper = splitAlong<3>(&members[worst], position, cut.axis, cut.fraction);
      }
      hulls.emplace_back();
      slabs.push_back(false);
      margins.push_back(0.0);
      free.push_back(false);
      members.push_back(std::move(upper));
      rebuild(worst);
      rebuild(hulls.size() - 1);
      ++r.split_parts;
      tell(0.85 + 0.1 * static_cast<double>(hulls.size()) / options.part_budget);
    }
  }
  tell(0.95);

  // drop a part when another kept part encloses it with its margin: the points it covers are
  // then covered by the other, as A ⊂ B ⊕ (mB - mA) gives A ⊕ mA ⊂ B ⊕ mB
  const double tolerance = 1e-9 * box.diagonal().norm();
  std::vector<int> by_volume(hulls.size());
  std::iota(by_volume.begin(), by_volume.end(), 0);
  std::sort(by_volume.begin(), by_volume.end(),
            [&](int a, int b) { return hulls[a].volume < hulls[b].volume; });
  std::vector<bool> dropped(hulls.size(), false);
  for (int a : by_volume) {
    for (std::size_t b = 0; b < hulls.size() && !dropped[a]; ++b) {
      if (static_cast<int>(b) == a || dropped[b]) continue;
      const double allowed = margins[b] - margins[a] + tolerance;
      if (allowed < 0.0) continue;
      // A's centre lies in A: outside B's bounding sphere grown by `allowed`, A is not in B
      if ((hulls[a].centre - hulls[b].centre).norm() > hulls[b].radius + allowed) continue;
      const bool inside = std::all_of(hulls[a].vertices.begin(), hulls[a].vertices.end(),
                                      [&](const Vector3d& v) {
                                        return distanceToPolytope(v, hulls[b]) <= allowed;
                                      });
      if (inside) dropped[a] = true;
    }
  }

  std::vector<ConvexPart> parts;
  for (std::size_t h = 0; h < hulls.size(); ++h) {
    if (dropped[h]) {
      ++r.dropped_inside_parts;
      continue;
    }
    parts.push_back({hulls[h].vertices, margins[h]});
    r.output_vertices += static_cast<int>(hulls[h].vertices.size());
    r.hull_volume += hulls[h].volume;
    r.max_outside_distance = std::max(r.max_outside_distance, margins[h]);
    r.slab_parts += slabs[h] ? 1 : 0;
    r.free_space_parts += free[h] ? 1 : 0;
  }
  r.parts = static_cast<int>(parts.size());
  r.seconds_reduce = secondsSince(start);
  tell(1.0);
  if (report) *report = r;
  return parts;
}

}  // namespace glissade
