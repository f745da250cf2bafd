// Triangle meshes of the drawn shapes, checked against closed forms: the volume they enclose
// (divergence theorem) against the shape's volume, exactly for polytopes and within the bounds
// of a polygonal approximation for curved shapes; that every mesh is closed and consistently
// oriented (each edge, welded by position, used once in each direction), outward, with unit
// vertex normals agreeing with its faces; and where the vertices lie. Seeded random sweeps.
// One suite named after the file, so that `ctest -R TriangleMesh` selects these tests.
#include "glissade/geometry/triangle_mesh.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <map>
#include <numbers>
#include <numeric>
#include <random>
#include <utility>
#include <vector>

#include <Eigen/Geometry>

#include "geometry/box_corners.h"

namespace glissade {
namespace {

using glissade::testing::boxCorners;

using Eigen::Vector3d;

constexpr double kFloatTol = 1e-6;  // relative rounding of float positions and normals [-]

Vector3d position(const TriangleMesh& mesh, std::uint32_t i) {
  return mesh.positions[i].cast<double>();
}

// The volume enclosed by a closed mesh: the sum of p0 . (p1 x p2) / 6 over its triangles [m^3].
double enclosedVolume(const TriangleMesh& mesh) {
  double volume = 0.0;
  for (std::size_t t = 0; t + 2 < mesh.indices.size(); t += 3) {
    const Vector3d p0 = position(mesh, mesh.indices[t]);
    const Vector3d p1 = position(mesh, mesh.indices[t + 1]);
    const Vector3d p2 = position(mesh, mesh.indices[t + 2]);
    volume += p0.dot(p1.cross(p2)) / 6.0;
  }
  return volume;
}

// The surface area of a mesh [m^2].
double surfaceArea(const TriangleMesh& mesh) {
  double area = 0.0;
  for (std::size_t t = 0; t + 2 < mesh.indices.size(); t += 3) {
    const Vector3d p0 = position(mesh, mesh.indices[t]);
    area += 0.5 * (position(mesh, mesh.indices[t + 1]) - p0)
                      .cross(position(mesh, mesh.indices[t + 2]) - p0)
                      .norm();
  }
  return area;
}

// The outward unit normal of triangle t from its corners.
Vector3d faceNormal(const TriangleMesh& mesh, std::size_t t) {
  const Vector3d p0 = position(mesh, mesh.indices[3 * t]);
  return (position(mesh, mesh.indices[3 * t + 1]) - p0)
      .cross(position(mesh, mesh.indices[3 * t + 2]) - p0)
      .normalized();
}

// For each vertex, the smallest index of a vertex at the same position (within `tol`):
// duplicated vertices of flat faces and seams become one.
std::vector<int> weld(const TriangleMesh& mesh, double tol) {
  const int n = static_cast<int>(mesh.positions.size());
  std::vector<int> order(n);
  std::iota(order.begin(), order.end(), 0);
  std::sort(order.begin(), order.end(),
            [&](int a, int b) { return mesh.positions[a].x() < mesh.positions[b].x(); });
  std::vector<int> root(n);
  std::iota(root.begin(), root.end(), 0);
  auto find = [&](int i) {
    while (root[i] != i) i = root[i] = root[root[i]];
    return i;
  };
  // sweep along x, joining every pair closer than tol
  for (int i = 0; i < n; ++i) {
    const Vector3d p = position(mesh, order[i]);
    for (int j = i + 1; j < n && mesh.positions[order[j]].x() - p.x() <= tol; ++j) {
      if ((position(mesh, order[j]) - p).norm() <= tol) {
        const int a = find(order[i]);
        const int b = find(order[j]);
        root[std::max(a, b)] = std::min(a, b);
      }
    }
  }
  std::vector<int> welded(n);
  for (int i = 0; i < n; ++i) welded[i] = find(i);
  return welded;
}

// Checks that the indices are in range, that the mesh is closed and consistently oriented
// (with vertices welded by position, every directed edge is used once and its reverse once),
// and that no triangle collapses.
void expectClosed(const TriangleMesh& mesh, double scale) {
  ASSERT_EQ(mesh.positions.size(), mesh.normals.size());
  ASSERT_EQ(mesh.indices.size() % 3, 0u);
  ASSERT_GE(mesh.indices.size(), 12u);
  for (std::uint32_t i : mesh.indices) ASSERT_LT(i, mesh.positions.size());
  const std::vector<int> welded = weld(mesh, 1e-5 * scale);
  std::map<std::pair<int, int>, int> uses;
  for (std::size_t t = 0; t + 2 < mesh.indices.size(); t += 3) {
    const int a = welded[mesh.indices[t]];
    const int b = welded[mesh.indices[t + 1]];
    const int c = welded[mesh.indices[t + 2]];
    ASSERT_TRUE(a != b && b != c && c != a) << "triangle " << t / 3 << " collapses";
    ++uses[{a, b}];
    ++uses[{b, c}];
    ++uses[{c, a}];
  }
  for (const auto& [edge, count] : uses) {
    ASSERT_EQ(count, 1) << "edge " << edge.first << "-" << edge.second;
    const auto reverse = uses.find({edge.second, edge.first});
    ASSERT_NE(reverse, uses.end()) << "edge " << edge.first << "-" << edge.second << " is open";
  }
}

// How closely vertex normals follow their triangle's normal (the least cosine between them).
constexpr double kFlat = 1.0 - kFloatTol;  // flat faces
constexpr double kHullFacet = 0.999;        // hull facets, planar on Bullet's grid only
constexpr double kSmooth = 0.0;             // curved surfaces: the same side

// Checks that every triangle of a convex mesh faces away from the interior point `p_in`, and
// that every vertex normal has unit length and agrees with the triangles it belongs to: its
// cosine with their normals is above `min_cos`.
void expectOutward(const TriangleMesh& mesh, const Vector3d& p_in, double min_cos) {
  for (std::size_t t = 0; 3 * t < mesh.indices.size(); ++t) {
    const Vector3d n = faceNormal(mesh, t);
    const Vector3d centroid = (position(mesh, mesh.indices[3 * t]) +
                               position(mesh, mesh.indices[3 * t + 1]) +
                               position(mesh, mesh.indices[3 * t + 2])) / 3.0;
    ASSERT_GT(n.dot(centroid - p_in), 0.0) << "triangle " << t << " faces inward";
    for (int k = 0; k < 3; ++k) {
      const Vector3d n_v = mesh.normals[mesh.indices[3 * t + k]].cast<double>();
      ASSERT_NEAR(n_v.norm(), 1.0, kFloatTol);
      ASSERT_GT(n_v.dot(n), min_cos) << "triangle " << t << " corner " << k;
    }
  }
}

// The mean of a mesh's vertices: inside a convex mesh.
Vector3d vertexMean(const TriangleMesh& mesh) {
  Vector3d sum = Vector3d::Zero();
  for (const Eigen::Vector3f& p : mesh.positions) sum += p.cast<double>();
  return sum / static_cast<double>(mesh.positions.size());
}

// The smallest distance of the segment [p_a, p_b] to the planes of the mesh's triangles: the
// mesh contains the capsule of that radius about the segment.
double inradius(const TriangleMesh& mesh, const Vector3d& p_a, const Vector3d& p_b) {
  double rho = std::numeric_limits<double>::infinity();
  for (std::size_t t = 0; 3 * t < mesh.indices.size(); ++t) {
    const Vector3d n = faceNormal(mesh, t);
    const Vector3d p0 = position(mesh, mesh.indices[3 * t]);
    rho = std::min({rho, n.dot(p0 - p_a), n.dot(p0 - p_b)});
  }
  return rho;
}

double capsuleVolume(double radius, double length) {
  return std::numbers::pi * radius * radius * length + 4.0 / 3.0 * std::numbers::pi * radius * radius * radius;
}

// The nearest point of the box [-h, h] to p.
Vector3d clampToBox(const Vector3d& p, const Vector3d& h) { return p.cwiseMax(-h).cwiseMin(h); }

// The grid Bullet's hull computer rounds to, relative to the extent along each axis: hull
// vertices from it are exact to this (hullMesh's documented accuracy).
constexpr double kHullGrid = 1e-4;

// The extent of a mesh: the longest side of its bounding box [m].
double extent(const TriangleMesh& mesh) {
  Eigen::AlignedBox3d box;
  for (const Eigen::Vector3f& p : mesh.positions) box.extend(p.cast<double>());
  return box.sizes().maxCoeff();
}

// A facet plane n . p = d of a convex hull, n outward.
struct Plane {
  Vector3d n;
  double d;
};

// The convex hull of points in general position by brute force, independent of Bullet: every
// triangle of points with all others strictly on one side is a facet. Returns its facet planes
// and adds up its volume and area.
std::vector<Plane> bruteForceHull(const std::vector<Vector3d>& points, double* volume,
                                  double* area) {
  std::vector<Plane> planes;
  *volume = 0.0;
  *area = 0.0;
  const std::size_t n = points.size();
  for (std::size_t i = 0; i < n; ++i) {
    for (std::size_t j = i + 1; j < n; ++j) {
      for (std::size_t k = j + 1; k < n; ++k) {
        Vector3d a = points[i], b = points[j], c = points[k];
        Vector3d normal = (b - a).cross(c - a);
        int above = 0, below = 0;
        for (std::size_t l = 0; l < n; ++l) {
          if (l == i || l == j || l == k) continue;
          (normal.dot(points[l] - a) > 0 ? above : below)++;
        }
        if (above > 0 && below > 0) continue;
        if (above > 0) {  // orient it outward
          std::swap(b, c);
          normal = -normal;
        }
        *volume += a.dot(b.cross(c)) / 6.0;
        *area += 0.5 * normal.norm();
        planes.push_back({normal.normalized(), normal.normalized().dot(a)});
      }
    }
  }
  return planes;
}

void expectSameMesh(const TriangleMesh& a, const TriangleMesh& b) {
  ASSERT_EQ(a.positions.size(), b.positions.size());
  ASSERT_EQ(a.indices, b.indices);
  for (std::size_t i = 0; i < a.positions.size(); ++i) {
    ASSERT_EQ(a.positions[i], b.positions[i]);
    ASSERT_EQ(a.normals[i], b.normals[i]);
  }
}

// ---------------------------------------------------------------------------------------------
// Boxes

TEST(TriangleMesh, BoxEnclosesItsVolumeExactly) {
  // half extents exact in float, so the volume is exact
  const Vector3d h(0.5, 0.25, 1.5);
  const TriangleMesh mesh = boxMesh(h);
  EXPECT_EQ(mesh.positions.size(), 24u);
  EXPECT_EQ(mesh.indices.size(), 36u);
  const double volume = 8.0 * h.prod();
  EXPECT_NEAR(enclosedVolume(mesh), volume, 1e-12 * volume);
  expectClosed(mesh, h.maxCoeff());
  expectOutward(mesh, Vector3d::Zero(), kFlat);
  for (const Eigen::Vector3f& p : mesh.positions) {
    EXPECT_EQ(p.cast<double>().cwiseAbs(), h) << "not a corner: " << p.transpose();
  }
}

TEST(TriangleMesh, RandomBoxesEncloseTheirVolume) {
  std::mt19937 rng(42);
  std::uniform_real_distribution<double> size(0.01, 2.0);
  for (int trial = 0; trial < 50; ++trial) {
    const Vector3d h(size(rng), size(rng), size(rng));
    const TriangleMesh mesh = boxMesh(h);
    const double volume = 8.0 * h.prod();
    EXPECT_NEAR(enclosedVolume(mesh), volume, 4 * kFloatTol * volume) << h.transpose();
    expectClosed(mesh, h.maxCoeff());
    expectOutward(mesh, Vector3d::Zero(), kFlat);
  }
}

// ---------------------------------------------------------------------------------------------
// Spheres, cylinders, capsules

TEST(TriangleMesh, SphereIsInscribedAndConverges) {
  std::mt19937 rng(42);
  std::uniform_real_distribution<double> size(0.01, 2.0);
  for (int trial = 0; trial < 5; ++trial) {
    const double r = size(rng);
    const double volume = 4.0 / 3.0 * std::numbers::pi * r * r * r;
    std::map<int, double> error;
    for (int segments : {3, 4, 7, 16, 32, 64}) {
      const TriangleMesh mesh = sphereMesh(r, segments);
      expectClosed(mesh, r);
      expectOutward(mesh, Vector3d::Zero(), kSmooth);
      // the vertices on the sphere, with its normals
      for (std::size_t i = 0; i < mesh.positions.size(); ++i) {
        const Vector3d p = position(mesh, i);
        ASSERT_NEAR(p.norm(), r, kFloatTol * r);
        ASSERT_LT((mesh.normals[i].cast<double>() - p / p.norm()).norm(), 2 * kFloatTol);
      }
      // between the inscribed polyhedron's insphere and the sphere
      const double rho = inradius(mesh, Vector3d::Zero(), Vector3d::Zero());
      const double v = enclosedVolume(mesh);
      EXPECT_LE(v, volume * (1 + 4 * kFloatTol)) << segments;
      EXPECT_GE(v, 4.0 / 3.0 * std::numbers::pi * rho * rho * rho * (1 - 4 * kFloatTol)) << segments;
      error[segments] = (volume - v) / volume;
    }
    EXPECT_LT(error[64], error[16]);
    EXPECT_LT(error[64], 0.01);
  }
}

TEST(TriangleMesh, CylinderIsTheInscribedPrism) {
  std::mt19937 rng(42);
  std::uniform_real_distribution<double> size(0.01, 2.0);
  for (int trial = 0; trial < 5; ++trial) {
    const double r = size(rng);
    const double length = size(rng);
    const double volume = std::numbers::pi * r * r * length;
    std::map<int, double> error;
    for (int segments : {3, 5, 16, 32, 64}) {
      const TriangleMesh mesh = cylinderMesh(r, length, segments);
      expectClosed(mesh, std::max(r, length));
      expectOutward(mesh, Vector3d::Zero(), kSmooth);
      // the regular prism with `segments` sides inscribed in the cylinder
      const double prism = 0.5 * segments * r * r * std::sin(2 * std::numbers::pi / segments) * length;
      const double v = enclosedVolume(mesh);
      EXPECT_NEAR(v, prism, 4 * kFloatTol * prism) << segments;
      error[segments] = (volume - v) / volume;
      // the vertices on the rims, normals radial on the side and axial on the caps
      for (std::size_t i = 0; i < mesh.positions.size(); ++i) {
        const Vector3d p = position(mesh, i);
        const Vector3d n = mesh.normals[i].cast<double>();
        ASSERT_NEAR(std::abs(p.z()), 0.5 * length, kFloatTol * length);
        if (n.z() == 0.0) {
          ASSERT_NEAR(p.head<2>().norm(), r, kFloatTol * r);
          ASSERT_LT((n.head<2>() - p.head<2>() / r).norm(), 2 * kFloatTol);
        } else {
          ASSERT_EQ(n, Vector3d(0, 0, p.z() > 0 ? 1 : -1));
        }
      }
    }
    EXPECT_LT(error[64], error[16]);
    EXPECT_LT(error[64], 0.01);
  }
}

TEST(TriangleMesh, CapsuleIsInscribedAndConverges) {
  std::mt19937 rng(42);
  std::uniform_real_distribution<double> size(0.01, 2.0);
  for (int trial = 0; trial < 5; ++trial) {
    const double r = size(rng);
    const double length = trial == 0 ? 0.0 : size(rng);  // the first a sphere
    const Vector3d p_a(0, 0, -0.5 * length);
    const Vector3d p_b(0, 0, 0.5 * length);
    const double volume = capsuleVolume(r, length);
    std::map<int, double> error;
    for (int segments : {3, 4, 9, 16, 32, 64}) {
      const TriangleMesh mesh = capsuleMesh(r, length, segments);
      const double scale = r + length;
      expectClosed(mesh, scale);
      expectOutward(mesh, Vector3d::Zero(), kSmooth);
      // the vertices on the capsule, with its normals
      for (std::size_t i = 0; i < mesh.positions.size(); ++i) {
        const Vector3d p = position(mesh, i);
        const Vector3d q(0, 0, std::clamp(p.z(), -0.5 * length, 0.5 * length));
        ASSERT_NEAR((p - q).norm(), r, kFloatTol * scale);
        ASSERT_LT((mesh.normals[i].cast<double>() - (p - q) / r).norm(), 1e-5 * scale / r);
      }
      // between the capsule of the mesh's inradius and the capsule
      const double rho = inradius(mesh, p_a, p_b);
      const double v = enclosedVolume(mesh);
      EXPECT_LE(v, volume * (1 + 4 * kFloatTol)) << segments;
      EXPECT_GE(v, capsuleVolume(rho, length) * (1 - 4 * kFloatTol)) << segments;
      error[segments] = (volume - v) / volume;
    }
    EXPECT_LT(error[64], error[16]);
    EXPECT_LT(error[64], 0.01);
  }
}

TEST(TriangleMesh, SegmentsAreClampedToThree) {
  for (int segments : {-5, 0, 2}) {
    expectSameMesh(sphereMesh(0.5, segments), sphereMesh(0.5, 3));
    expectSameMesh(cylinderMesh(0.5, 1.0, segments), cylinderMesh(0.5, 1.0, 3));
    expectSameMesh(capsuleMesh(0.5, 1.0, segments), capsuleMesh(0.5, 1.0, 3));
  }
  const std::vector<Vector3d> corners = {{-1, -1, -1}, {1, -1, -1}, {-1, 1, -1}, {1, 1, -1},
                                         {-1, -1, 1},  {1, -1, 1},  {-1, 1, 1},  {1, 1, 1}};
  expectSameMesh(hullMesh(corners, 0.1, 0), hullMesh(corners, 0.1, 3));
}

// ---------------------------------------------------------------------------------------------
// Hulls

TEST(TriangleMesh, HullOfBoxCornersIsTheBox) {
  const Vector3d h(0.5, 0.25, 1.5);
  std::vector<Vector3d> points = boxCorners(h);
  const double volume = 8.0 * h.prod();
  {
    const TriangleMesh mesh = hullMesh(points, 0.0);
    EXPECT_EQ(mesh.indices.size(), 36u);  // coplanar facets merged: 6 quads as fans
    EXPECT_NEAR(enclosedVolume(mesh), volume, 1e-9 * volume);
    expectClosed(mesh, 1.0);
    expectOutward(mesh, Vector3d::Zero(), kFlat);
  }
  // interior points, points on faces and duplicates change nothing
  std::mt19937 rng(42);
  std::uniform_real_distribution<double> unit(-1.0, 1.0);
  for (int i = 0; i < 100; ++i) {
    Vector3d p(unit(rng), unit(rng), unit(rng));
    if (i % 3 == 0) p[i % 2] = 1.0;
    points.push_back(p.cwiseProduct(h));
  }
  points.push_back(points[0]);
  const TriangleMesh mesh = hullMesh(points, 0.0);
  EXPECT_NEAR(enclosedVolume(mesh), volume, 1e-9 * volume);
  expectClosed(mesh, 1.0);
  expectOutward(mesh, Vector3d::Zero(), kHullFacet);
  for (const Eigen::Vector3f& p : mesh.positions) {
    EXPECT_EQ(p.cast<double>().cwiseAbs(), h) << "not a corner: " << p.transpose();
  }
}

TEST(TriangleMesh, HullOfRotatedBoxCornersIsTheBox) {
  std::mt19937 rng(42);
  std::uniform_real_distribution<double> size(0.01, 2.0);
  std::normal_distribution<double> gauss;
  for (int trial = 0; trial < 20; ++trial) {
    const Vector3d h(size(rng), size(rng), size(rng));
    const Eigen::Quaterniond q =
        Eigen::Quaterniond(gauss(rng), gauss(rng), gauss(rng), gauss(rng)).normalized();
    const Vector3d t(gauss(rng), gauss(rng), gauss(rng));
    std::vector<Vector3d> points = boxCorners(h);
    for (Vector3d& p : points) p = q * p + t;
    const TriangleMesh mesh = hullMesh(points, 0.0);
    const double volume = 8.0 * h.prod();
    EXPECT_NEAR(enclosedVolume(mesh), volume, 1e-5 * volume) << trial;
    expectClosed(mesh, h.maxCoeff() + t.norm());
    expectOutward(mesh, t, kFlat);
  }
}

TEST(TriangleMesh, HullOfPointsOnASphereIsInsideIt) {
  std::mt19937 rng(42);
  std::normal_distribution<double> gauss;
  std::vector<Vector3d> points;
  for (int i = 0; i < 500; ++i) {
    points.push_back(Vector3d(gauss(rng), gauss(rng), gauss(rng)).normalized());
  }
  const TriangleMesh mesh = hullMesh(points, 0.0);
  const double v = enclosedVolume(mesh);
  const double ball = 4.0 / 3.0 * std::numbers::pi;
  EXPECT_LT(v, ball);
  EXPECT_GT(v, 0.8 * ball);
  expectClosed(mesh, 1.0);
  expectOutward(mesh, Vector3d::Zero(), kHullFacet);
  // every vertex an input point
  for (std::size_t i = 0; i < mesh.positions.size(); ++i) {
    const Vector3d p = position(mesh, i);
    const bool found = std::any_of(points.begin(), points.end(), [&](const Vector3d& q) {
      return (q - p).norm() < kFloatTol;
    });
    ASSERT_TRUE(found) << p.transpose();
  }
}

TEST(TriangleMesh, HullMatchesABruteForceHull) {
  std::mt19937 rng(42);
  std::normal_distribution<double> gauss;
  for (int trial = 0; trial < 20; ++trial) {
    std::vector<Vector3d> points;
    const Vector3d scale(1.0, 0.1 + 0.1 * trial, 0.5);
    for (int i = 0; i < 5 + 3 * trial; ++i) {
      Vector3d p(gauss(rng), gauss(rng), gauss(rng));
      if (trial % 2 == 1) p.normalize();  // all points extreme
      points.push_back(p.cwiseProduct(scale));
    }
    double volume = 0.0, area = 0.0;
    const std::vector<Plane> planes = bruteForceHull(points, &volume, &area);
    const TriangleMesh mesh = hullMesh(points, 0.0);
    const double size = extent(mesh);
    expectClosed(mesh, size);
    expectOutward(mesh, vertexMean(mesh), kHullFacet);
    // the same volume and area, and every vertex on or inside every true facet
    EXPECT_NEAR(enclosedVolume(mesh), volume, 1e-3 * volume) << trial;
    EXPECT_NEAR(surfaceArea(mesh), area, 1e-3 * area) << trial;
    for (const Eigen::Vector3f& p : mesh.positions) {
      for (const Plane& plane : planes) {
        ASSERT_LE(plane.n.dot(p.cast<double>()) - plane.d, kFloatTol * size);
      }
    }
  }
}

TEST(TriangleMesh, HullOfPointsInACubeIsInsideIt) {
  std::mt19937 rng(42);
  std::uniform_real_distribution<double> unit(-1.0, 1.0);
  for (int trial = 0; trial < 20; ++trial) {
    std::vector<Vector3d> points;
    const int count = 4 + trial * 10;
    for (int i = 0; i < count; ++i) points.emplace_back(unit(rng), unit(rng), unit(rng));
    const TriangleMesh mesh = hullMesh(points, 0.0);
    const double v = enclosedVolume(mesh);
    EXPECT_GT(v, 0.0);
    EXPECT_LE(v, 8.0);
    expectClosed(mesh, 1.0);
    expectOutward(mesh, vertexMean(mesh), kHullFacet);
    // with the cube's corners added, the cube
    const std::vector<Vector3d> corners = boxCorners(Vector3d::Ones());
    points.insert(points.end(), corners.begin(), corners.end());
    const TriangleMesh cube = hullMesh(points, 0.0);
    EXPECT_NEAR(enclosedVolume(cube), 8.0, 8.0 * kHullGrid) << trial;
    expectClosed(cube, 1.0);
    expectOutward(cube, Vector3d::Zero(), kHullFacet);
  }
}

TEST(TriangleMesh, DegenerateHullsAreEmpty) {
  std::mt19937 rng(42);
  std::uniform_real_distribution<double> unit(-1.0, 1.0);
  std::vector<std::vector<Vector3d>> cases;
  cases.push_back({});
  cases.push_back({{0, 0, 0}});
  cases.push_back({{0, 0, 0}, {1, 0, 0}, {0, 1, 0}});
  cases.push_back({{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {1, 1, 0}});       // a square
  cases.push_back({{0, 0, 0}, {1, 1, 1}, {2, 2, 2}, {3, 3, 3}, {4, 4, 4}});  // a line
  cases.push_back(std::vector<Vector3d>(10, Vector3d(1, 2, 3)));        // one point
  std::vector<Vector3d> plane;                                           // a tilted disc
  const Eigen::Quaterniond q(Eigen::AngleAxisd(0.3, Vector3d(1, 2, 3).normalized()));
  for (int i = 0; i < 100; ++i) plane.push_back(q * Vector3d(unit(rng), unit(rng), 0.0));
  cases.push_back(plane);
  std::vector<Vector3d> nan = boxCorners(Vector3d::Ones());
  nan[3].x() = std::nan("");
  cases.push_back(nan);
  for (std::size_t c = 0; c < cases.size(); ++c) {
    for (double margin : {0.0, 0.1}) {
      const TriangleMesh mesh = hullMesh(cases[c], margin);
      EXPECT_TRUE(mesh.positions.empty() && mesh.normals.empty() && mesh.indices.empty())
          << "case " << c << " margin " << margin;
    }
  }
}

TEST(TriangleMesh, HullOfBoxWithMarginIsTheRoundedBox) {
  const Vector3d h(0.5, 0.25, 1.5);
  const double m = 0.1;
  // Steiner's formula for the box grown by a ball of radius m, and its flat part alone
  const double faces = 8.0 * (h.x() * h.y() + h.y() * h.z() + h.z() * h.x());
  const double offset_facets = 8.0 * h.prod() + faces * m;
  const double volume = offset_facets + 2.0 * std::numbers::pi * m * m * h.sum() + 4.0 / 3.0 * std::numbers::pi * m * m * m;
  std::map<int, double> error;
  for (int segments : {3, 8, 16, 32, 64}) {
    const TriangleMesh mesh = hullMesh(boxCorners(h), m, segments);
    const double tol = kHullGrid * extent(mesh);
    expectClosed(mesh, 1.0);
    expectOutward(mesh, Vector3d::Zero(), kSmooth);
    // every vertex at distance m from the box, its normal pointing away from the box
    for (std::size_t i = 0; i < mesh.positions.size(); ++i) {
      const Vector3d p = position(mesh, i);
      const Vector3d d = p - clampToBox(p, h);
      ASSERT_NEAR(d.norm(), m, tol);
      ASSERT_LT((mesh.normals[i].cast<double>() - d.normalized()).norm(), 2 * tol / m)
          << p.transpose();
    }
    // between the offset facets and the rounded box
    const double v = enclosedVolume(mesh);
    const double area = surfaceArea(mesh);
    EXPECT_LE(v, volume + area * tol) << segments;
    EXPECT_GE(v, offset_facets - area * tol) << segments;
    error[segments] = (volume - v) / volume;
  }
  EXPECT_LT(error[64], error[16]);
  EXPECT_LT(error[64], 0.001);
}

TEST(TriangleMesh, HullOfRandomPointsWithMarginIsRounded) {
  std::mt19937 rng(42);
  std::normal_distribution<double> gauss;
  std::uniform_real_distribution<double> margin(0.005, 0.5);
  for (int trial = 0; trial < 20; ++trial) {
    std::vector<Vector3d> points;
    for (int i = 0; i < 8 + 2 * trial; ++i) {
      points.push_back(Vector3d(gauss(rng), 0.5 * gauss(rng), 0.2 * gauss(rng)));
    }
    const double m = margin(rng);
    double v0 = 0.0, a0 = 0.0;
    const std::vector<Plane> planes = bruteForceHull(points, &v0, &a0);
    const TriangleMesh mesh = hullMesh(points, m, 8 + trial);
    const double tol = kHullGrid * extent(mesh);
    expectClosed(mesh, 1.0);
    expectOutward(mesh, vertexMean(mesh), kSmooth);
    // more than the hull with its facets offset, no farther than m from any facet plane
    EXPECT_GT(enclosedVolume(mesh), v0 + a0 * m - surfaceArea(mesh) * tol) << trial;
    for (const Eigen::Vector3f& p : mesh.positions) {
      for (const Plane& plane : planes) {
        ASSERT_LE(plane.n.dot(p.cast<double>()) - plane.d, m + tol) << trial;
      }
    }
  }
}

TEST(TriangleMesh, HullMarginBelowBulletsGridIsLeftOut) {
  const std::vector<Vector3d> corners = boxCorners(Vector3d(0.5, 0.25, 1.5));
  expectSameMesh(hullMesh(corners, 1e-4), hullMesh(corners, 0.0));
  EXPECT_NE(hullMesh(corners, 1e-2).positions.size(), hullMesh(corners, 0.0).positions.size());
}

// ---------------------------------------------------------------------------------------------
// Obstacles, link capsules and zones

TEST(TriangleMesh, ObstacleMeshDispatchesOnTheShape) {
  ObstacleModel o;
  o.shape = ObstacleShape::kBox;
  o.half_extents = Vector3d(0.1, 0.2, 0.3);
  expectSameMesh(obstacleMesh(o), boxMesh(o.half_extents));
  o.shape = ObstacleShape::kSphere;
  o.radius = 0.4;
  expectSameMesh(obstacleMesh(o, 12), sphereMesh(0.4, 12));
  o.shape = ObstacleShape::kCylinder;
  o.length = 0.7;
  expectSameMesh(obstacleMesh(o), cylinderMesh(0.4, 0.7, 32));
  o.shape = ObstacleShape::kCapsule;
  expectSameMesh(obstacleMesh(o, 20), capsuleMesh(0.4, 0.7, 20));
  o.shape = ObstacleShape::kHull;
  o.points = boxCorners(Vector3d(0.1, 0.2, 0.3));
  o.margin = 0.05;
  expectSameMesh(obstacleMesh(o, 16), hullMesh(o.points, 0.05, 16));
}

TEST(TriangleMesh, ZoneMeshIsItsRegion) {
  ProtectionZone zone;
  zone.region = ZoneRegion::kBox;
  zone.half_extents = Vector3d(0.3, 0.2, 0.1);
  expectSameMesh(zoneMesh(zone), boxMesh(zone.half_extents));
  zone.region = ZoneRegion::kSphere;
  zone.radius = 0.25;
  expectSameMesh(zoneMesh(zone, 20), sphereMesh(0.25, 20));
}

TEST(TriangleMesh, CapsuleBetweenReachesBeyondItsEnds) {
  std::mt19937 rng(42);
  std::normal_distribution<double> gauss;
  std::uniform_real_distribution<double> size(0.01, 0.2);
  for (int trial = 0; trial < 50; ++trial) {
    const Vector3d p_a(gauss(rng), gauss(rng), gauss(rng));
    Vector3d p_b = p_a + 0.5 * Vector3d(gauss(rng), gauss(rng), gauss(rng));
    if (trial == 0) p_b = p_a + Vector3d(0, 0, -0.3);  // antiparallel to z
    if (trial == 1) p_b = p_a + Vector3d(0, 0, 0.3);   // along z
    const double r = size(rng);
    const TriangleMesh mesh = capsuleBetween(p_a, p_b, r);
    const double scale = p_a.norm() + p_b.norm() + r;
    expectClosed(mesh, scale);
    expectOutward(mesh, 0.5 * (p_a + p_b), kSmooth);
    // the farthest vertices along the axis are the cap tips
    const Vector3d dir = (p_b - p_a).normalized();
    auto farthest = [&](const Vector3d& u) {
      return *std::max_element(
          mesh.positions.begin(), mesh.positions.end(),
          [&](const Eigen::Vector3f& a, const Eigen::Vector3f& b) {
            return a.cast<double>().dot(u) < b.cast<double>().dot(u);
          });
    };
    EXPECT_LT((farthest(dir).cast<double>() - (p_b + r * dir)).norm(), kFloatTol * scale);
    EXPECT_LT((farthest(-dir).cast<double>() - (p_a - r * dir)).norm(), kFloatTol * scale);
    // every vertex at distance r from the segment, its normal pointing away from it
    for (std::size_t i = 0; i < mesh.positions.size(); ++i) {
      const Vector3d p = position(mesh, i);
      const double s = std::clamp((p - p_a).dot(dir), 0.0, (p_b - p_a).norm());
      const Vector3d d = p - (p_a + s * dir);
      ASSERT_NEAR(d.norm(), r, kFloatTol * scale);
      ASSERT_LT((mesh.normals[i].cast<double>() - d / r).norm(), 1e-5 * scale / r);
    }
    // the enclosed volume within the polygonal bound
    const double v = enclosedVolume(mesh);
    const double volume = capsuleVolume(r, (p_b - p_a).norm());
    EXPECT_LE(v, volume * (1 + 1e-4));
    EXPECT_GT(v, 0.95 * volume);
  }
}

TEST(TriangleMesh, CapsuleBetweenCoincidentEndsIsASphere) {
  const Vector3d p_a(0.25, -0.5, 1.0);
  const double r = 0.125;
  const TriangleMesh mesh = capsuleBetween(p_a, p_a, r, 16);
  expectClosed(mesh, 1.0);
  expectOutward(mesh, p_a, kSmooth);
  for (std::size_t i = 0; i < mesh.positions.size(); ++i) {
    const Vector3d d = position(mesh, i) - p_a;
    ASSERT_NEAR(d.norm(), r, kFloatTol);
    ASSERT_LT((mesh.normals[i].cast<double>() - d / r).norm(), 1e-4);
  }
  const double v = enclosedVolume(mesh);
  EXPECT_LT(v, 4.0 / 3.0 * std::numbers::pi * r * r * r);
  EXPECT_GT(v, 0.9 * 4.0 / 3.0 * std::numbers::pi * r * r * r);
}

}  // namespace
}  // namespace glissade
