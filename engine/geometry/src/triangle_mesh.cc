#include "glissade/geometry/triangle_mesh.h"

#include "bullet_hull.h"

#include <algorithm>
#include <cmath>
#include <map>
#include <utility>

#include <Eigen/Geometry>

namespace glissade {
namespace {

using Eigen::Vector3d;

constexpr double kPi = 3.14159265358979323846;

// One ring of a surface of revolution about z, or one of its poles.
struct ProfilePoint {
  double rho = 0.0;     // distance from the z axis [m]
  double z = 0.0;       // height [m]
  double n_rho = 0.0;   // radial component of the outward normal [-]
  double n_z = 0.0;     // axial component of the outward normal [-]
  bool pole = false;    // a single vertex on the axis instead of a ring
};

// Appends a vertex at p with the unit normal along n, and returns its index.
std::uint32_t addVertex(TriangleMesh& mesh, const Vector3d& p, const Vector3d& n) {
  mesh.positions.push_back(p.cast<float>());
  mesh.normals.push_back(n.cast<float>().normalized());
  return static_cast<std::uint32_t>(mesh.positions.size() - 1);
}

// Appends the triangle a, b, c (counter-clockwise seen from outside).
void addTriangle(TriangleMesh& mesh, std::uint32_t a, std::uint32_t b, std::uint32_t c) {
  mesh.indices.insert(mesh.indices.end(), {a, b, c});
}

// Appends the surface of revolution of `profile` (listed from the bottom to the top, with
// outward normals) with `segments` meridians: rings share their vertices (smooth normals).
void addRevolution(TriangleMesh& mesh, const std::vector<ProfilePoint>& profile, int segments) {
  // the vertices of each ring (one for a pole)
  std::vector<std::vector<std::uint32_t>> rings;
  for (const ProfilePoint& q : profile) {
    std::vector<std::uint32_t> ring;
    if (q.pole) {
      ring.push_back(addVertex(mesh, Vector3d(0, 0, q.z), Vector3d(0, 0, q.n_z)));
    } else {
      for (int j = 0; j < segments; ++j) {
        const double phi = 2.0 * kPi * j / segments;
        const Vector3d radial(std::cos(phi), std::sin(phi), 0.0);
        ring.push_back(addVertex(mesh, q.rho * radial + Vector3d(0, 0, q.z),
                                 q.n_rho * radial + Vector3d(0, 0, q.n_z)));
      }
    }
    rings.push_back(std::move(ring));
  }
  // the bands between consecutive rings, counter-clockwise seen from outside
  for (std::size_t k = 0; k + 1 < rings.size(); ++k) {
    const std::vector<std::uint32_t>& lo = rings[k];
    const std::vector<std::uint32_t>& hi = rings[k + 1];
    for (int j = 0; j < segments; ++j) {
      const int jn = (j + 1) % segments;
      if (lo.size() == 1) {
        addTriangle(mesh, lo[0], hi[jn], hi[j]);
      } else if (hi.size() == 1) {
        addTriangle(mesh, lo[j], lo[jn], hi[0]);
      } else {
        addTriangle(mesh, lo[j], lo[jn], hi[j]);
        addTriangle(mesh, lo[jn], hi[jn], hi[j]);
      }
    }
  }
}

// The rings of a sphere of `radius` about the origin, from pole to pole, in `bands` bands.
std::vector<ProfilePoint> sphereProfile(double radius, int bands) {
  std::vector<ProfilePoint> profile;
  profile.push_back({0.0, -radius, 0.0, -1.0, true});
  for (int k = 1; k < bands; ++k) {
    const double theta = kPi * k / bands;  // polar angle from the bottom pole
    profile.push_back({radius * std::sin(theta), -radius * std::cos(theta), std::sin(theta),
                       -std::cos(theta), false});
  }
  profile.push_back({0.0, radius, 0.0, 1.0, true});
  return profile;
}

// Unit directions on a sphere grid of `segments` meridians and max(2, segments / 2) bands.
std::vector<Vector3d> sphereDirections(int segments) {
  std::vector<Vector3d> directions;
  for (const ProfilePoint& q : sphereProfile(1.0, std::max(2, segments / 2))) {
    if (q.pole) {
      directions.emplace_back(0.0, 0.0, q.n_z);
      continue;
    }
    for (int j = 0; j < segments; ++j) {
      const double phi = 2.0 * kPi * j / segments;
      directions.emplace_back(q.n_rho * std::cos(phi), q.n_rho * std::sin(phi), q.n_z);
    }
  }
  return directions;
}

// Bullet's hull computer rounds every coordinate to a grid of this many steps across the
// points' extent along that axis (btConvexHullInternal::compute).
constexpr double kBulletHullGridSteps = 10216.0;

// The smallest hull margin drawn, relative to the hull's extent: ten steps of Bullet's grid,
// so that the rounded vertices Bullet returns stay close to the rounded surface.
constexpr double kMinMarginOfExtent = 10.0 / kBulletHullGridSteps;

// A convex hull as polygons.
struct HullPolygons {
  std::vector<Vector3d> vertices;         // hull vertices [m]
  std::vector<int> input_index;           // the input point of each hull vertex
  std::vector<std::vector<int>> faces;    // vertex loops, counter-clockwise from outside
  std::vector<Vector3d> face_normals;     // outward unit normal of each face
};

// Computes the convex hull of `points` with Bullet. Its vertices are the exact input points
// (`exact`), which can make it slightly non-convex where the grid Bullet rounds to changed
// the hull, or Bullet's rounded copies, which make it convex. Returns false when it spans no
// volume.
bool computeHull(const std::vector<Vector3d>& points, bool exact, HullPolygons* hull) {
  if (points.size() < 4) return false;
  for (const Vector3d& p : points) {
    if (!p.allFinite()) return false;
  }
  BulletHull bullet = bulletHull(points);
  // a flat set of points comes back as a polygon with two sides
  if (bullet.input_index.size() < 4 || bullet.faces.size() < 4) return false;

  // the vertices, exact or rounded
  *hull = HullPolygons();
  hull->input_index = bullet.input_index;
  for (std::size_t v = 0; v < bullet.input_index.size(); ++v) {
    hull->vertices.push_back(exact ? points[bullet.input_index[v]] : bullet.rounded[v]);
  }
  double volume = 0.0;
  for (std::vector<int>& loop : bullet.faces) {
    // Newell's normal of the polygon, and its part of the enclosed volume
    Vector3d normal = Vector3d::Zero();
    for (std::size_t i = 0; i < loop.size(); ++i) {
      const Vector3d& p = hull->vertices[loop[i]];
      const Vector3d& q = hull->vertices[loop[(i + 1) % loop.size()]];
      normal += p.cross(q);
      volume += hull->vertices[loop[0]].dot(p.cross(q)) / 6.0;
    }
    if (normal.norm() == 0.0) continue;  // a sliver of no area: nothing to draw
    hull->faces.push_back(std::move(loop));
    hull->face_normals.push_back(normal.normalized());
  }
  // a volume this small relative to the extent is a flat set in rounding
  Eigen::AlignedBox3d box;
  for (const Vector3d& p : points) box.extend(p);
  const double extent = box.sizes().maxCoeff();
  return hull->faces.size() >= 4 && volume > 1e-12 * extent * extent * extent;
}

// Appends the polygons of `hull`, each as a fan of triangles with the polygon's normal.
void addFlatHull(TriangleMesh& mesh, const HullPolygons& hull) {
  for (std::size_t f = 0; f < hull.faces.size(); ++f) {
    const std::vector<int>& loop = hull.faces[f];
    const auto first = static_cast<std::uint32_t>(mesh.positions.size());
    for (int v : loop) addVertex(mesh, hull.vertices[v], hull.face_normals[f]);
    for (std::size_t i = 1; i + 1 < loop.size(); ++i) {
      addTriangle(mesh, first, first + static_cast<std::uint32_t>(i),
                  first + static_cast<std::uint32_t>(i + 1));
    }
  }
}

// Points on the surface of `hull` grown by `margin`, with their outward normals.
void roundedHullSamples(const HullPolygons& hull, double margin, int segments,
                        std::vector<Vector3d>* samples, std::vector<Vector3d>* sample_normals) {
  auto add = [&](int v, const Vector3d& n) {
    samples->push_back(hull.vertices[v] + margin * n);
    sample_normals->push_back(n);
  };
  // every facet offset along its normal, and the face on each side of each directed edge
  std::map<std::pair<int, int>, int> face_of_edge;
  for (std::size_t f = 0; f < hull.faces.size(); ++f) {
    const std::vector<int>& loop = hull.faces[f];
    for (std::size_t i = 0; i < loop.size(); ++i) {
      add(loop[i], hull.face_normals[f]);
      face_of_edge[{loop[i], loop[(i + 1) % loop.size()]}] = static_cast<int>(f);
    }
  }
  // arcs across every edge, from one face normal to the other, of at most 2 pi / segments
  const double step = 2.0 * kPi / segments;
  for (const auto& [edge, f] : face_of_edge) {
    if (edge.first > edge.second) continue;  // each undirected edge once
    const auto other = face_of_edge.find({edge.second, edge.first});
    if (other == face_of_edge.end()) continue;
    const Vector3d& n_f = hull.face_normals[f];
    const Vector3d& n_g = hull.face_normals[other->second];
    const double angle = std::acos(std::clamp(n_f.dot(n_g), -1.0, 1.0));
    const int arcs = std::max(1, static_cast<int>(std::ceil(angle / step)));
    for (int j = 1; j < arcs; ++j) {
      const Vector3d n = (double(arcs - j) / arcs * n_f + double(j) / arcs * n_g).normalized();
      add(edge.first, n);
      add(edge.second, n);
    }
  }
  // points on the sphere about the hull vertex that supports each grid direction
  for (const Vector3d& n : sphereDirections(segments)) {
    int best = 0;
    for (std::size_t v = 1; v < hull.vertices.size(); ++v) {
      if (hull.vertices[v].dot(n) > hull.vertices[best].dot(n)) best = static_cast<int>(v);
    }
    add(best, n);
  }
}

// Rigidly moves a mesh: positions by X, normals by its rotation.
void transformMesh(TriangleMesh& mesh, const Eigen::Isometry3d& X) {
  for (std::size_t i = 0; i < mesh.positions.size(); ++i) {
    mesh.positions[i] = (X * mesh.positions[i].cast<double>()).cast<float>();
    mesh.normals[i] = (X.linear() * mesh.normals[i].cast<double>()).cast<float>().normalized();
  }
}

}  // namespace

TriangleMesh boxMesh(const Eigen::Vector3d& half_extents) {
  TriangleMesh mesh;
  for (int axis = 0; axis < 3; ++axis) {
    for (double sign : {1.0, -1.0}) {
      // the face's normal n, and in-face axes u, v with u x v = n
      const Vector3d n = sign * Vector3d::Unit(axis);
      Vector3d u = Vector3d::Unit((axis + 1) % 3);
      Vector3d v = Vector3d::Unit((axis + 2) % 3);
      if (sign < 0) std::swap(u, v);
      const Vector3d center = n.cwiseProduct(half_extents);
      const Vector3d du = u.cwiseProduct(half_extents);
      const Vector3d dv = v.cwiseProduct(half_extents);
      // corners counter-clockwise seen from outside
      const std::uint32_t a = addVertex(mesh, center - du - dv, n);
      const std::uint32_t b = addVertex(mesh, center + du - dv, n);
      const std::uint32_t c = addVertex(mesh, center + du + dv, n);
      const std::uint32_t d = addVertex(mesh, center - du + dv, n);
      addTriangle(mesh, a, b, c);
      addTriangle(mesh, a, c, d);
    }
  }
  return mesh;
}

TriangleMesh sphereMesh(double radius, int segments) {
  segments = std::max(3, segments);
  TriangleMesh mesh;
  addRevolution(mesh, sphereProfile(radius, std::max(2, segments / 2)), segments);
  return mesh;
}

TriangleMesh cylinderMesh(double radius, double length, int segments) {
  segments = std::max(3, segments);
  const double h = 0.5 * length;
  TriangleMesh mesh;
  // the side: two rings with radial normals
  addRevolution(mesh, {{radius, -h, 1.0, 0.0, false}, {radius, h, 1.0, 0.0, false}}, segments);
  // the flat caps: a pole and a ring each, with axial normals
  addRevolution(mesh, {{0.0, -h, 0.0, -1.0, true}, {radius, -h, 0.0, -1.0, false}}, segments);
  addRevolution(mesh, {{radius, h, 0.0, 1.0, false}, {0.0, h, 0.0, 1.0, true}}, segments);
  return mesh;
}

TriangleMesh capsuleMesh(double radius, double length, int segments) {
  segments = std::max(3, segments);
  const int cap_bands = std::max(1, segments / 4);
  const double h = 0.5 * length;
  std::vector<ProfilePoint> profile;
  // the bottom cap from its pole to the equator at z = -h
  profile.push_back({0.0, -h - radius, 0.0, -1.0, true});
  for (int k = 1; k < cap_bands; ++k) {
    const double theta = 0.5 * kPi * k / cap_bands;  // polar angle from the bottom pole
    profile.push_back({radius * std::sin(theta), -h - radius * std::cos(theta), std::sin(theta),
                       -std::cos(theta), false});
  }
  profile.push_back({radius, -h, 1.0, 0.0, false});
  // the top cap from the equator at z = h to its pole (one equator for a sphere)
  if (h > 0.0) profile.push_back({radius, h, 1.0, 0.0, false});
  for (int k = 1; k < cap_bands; ++k) {
    const double theta = 0.5 * kPi * k / cap_bands;  // polar angle from the equator
    profile.push_back({radius * std::cos(theta), h + radius * std::sin(theta), std::cos(theta),
                       std::sin(theta), false});
  }
  profile.push_back({0.0, h + radius, 0.0, 1.0, true});
  TriangleMesh mesh;
  addRevolution(mesh, profile, segments);
  return mesh;
}

TriangleMesh hullMesh(const std::vector<Eigen::Vector3d>& points, double margin, int segments) {
  segments = std::max(3, segments);
  TriangleMesh mesh;
  HullPolygons hull;
  if (!computeHull(points, true, &hull)) return mesh;
  // a margin too small for Bullet's grid to round the hull with is left out
  Eigen::AlignedBox3d box;
  for (const Vector3d& p : hull.vertices) box.extend(p);
  if (!(margin >= kMinMarginOfExtent * box.sizes().maxCoeff())) {
    addFlatHull(mesh, hull);
    return mesh;
  }
  // the convex hull of points on the rounded surface, with their smooth normals: Bullet's
  // rounded vertices keep it convex
  std::vector<Vector3d> samples;
  std::vector<Vector3d> sample_normals;
  roundedHullSamples(hull, margin, segments, &samples, &sample_normals);
  HullPolygons rounded;
  if (!computeHull(samples, false, &rounded)) return mesh;
  for (std::size_t v = 0; v < rounded.vertices.size(); ++v) {
    addVertex(mesh, rounded.vertices[v], sample_normals[rounded.input_index[v]]);
  }
  for (const std::vector<int>& loop : rounded.faces) {
    for (std::size_t i = 1; i + 1 < loop.size(); ++i) {
      addTriangle(mesh, static_cast<std::uint32_t>(loop[0]), static_cast<std::uint32_t>(loop[i]),
                  static_cast<std::uint32_t>(loop[i + 1]));
    }
  }
  return mesh;
}

TriangleMesh obstacleMesh(const ObstacleModel& obstacle, int segments) {
  switch (obstacle.shape) {
    case ObstacleShape::kBox:
      return boxMesh(obstacle.half_extents);
    case ObstacleShape::kSphere:
      return sphereMesh(obstacle.radius, segments);
    case ObstacleShape::kCylinder:
      return cylinderMesh(obstacle.radius, obstacle.length, segments);
    case ObstacleShape::kCapsule:
      return capsuleMesh(obstacle.radius, obstacle.length, segments);
    case ObstacleShape::kHull:
      return hullMesh(obstacle.points, obstacle.margin, segments);
  }
  return {};
}

TriangleMesh capsuleBetween(const Eigen::Vector3d& p_a, const Eigen::Vector3d& p_b, double radius,
                            int segments) {
  const Vector3d d = p_b - p_a;
  const double length = d.norm();
  Eigen::Isometry3d X = Eigen::Isometry3d::Identity();
  X.translation() = 0.5 * (p_a + p_b);
  if (length < 1e-9) {
    // coincident ends: a sphere with the capsule's bands
    TriangleMesh mesh = capsuleMesh(radius, 0.0, segments);
    transformMesh(mesh, X);
    return mesh;
  }
  // the capsule along z, turned onto p_a -> p_b
  TriangleMesh mesh = capsuleMesh(radius, length, segments);
  X.linear() = Eigen::Quaterniond::FromTwoVectors(Vector3d::UnitZ(), d / length).toRotationMatrix();
  transformMesh(mesh, X);
  return mesh;
}

TriangleMesh zoneMesh(const ProtectionZone& zone, int segments) {
  if (zone.region == ZoneRegion::kSphere) return sphereMesh(zone.radius, segments);
  return boxMesh(zone.half_extents);
}

}  // namespace glissade
