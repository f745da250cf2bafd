// Triangle meshes of the shapes glissade draws (obstacles, link capsules, protection zones),
// made in the engine so that the app can render them without seeing a Bullet header.
#pragma once

#include <cstdint>
#include <vector>

#include <Eigen/Core>

#include "glissade/controllers/protection_zone.h"
#include "glissade/geometry/obstacle.h"

namespace glissade {

// An indexed triangle mesh in the frame of the shape it was made from. Triangles are
// counter-clockwise seen from outside, so their geometric normals point outward. Curved
// surfaces share vertices and carry smooth normals; flat faces and hull facets have vertices
// of their own carrying the face normal.
struct TriangleMesh {
  std::vector<Eigen::Vector3f> positions;  // vertex positions in the shape's frame [m]
  std::vector<Eigen::Vector3f> normals;    // outward unit normal at each vertex [-]
  std::vector<std::uint32_t> indices;      // three vertex indices per triangle
};

// The box [-half_extents, half_extents]: 6 faces of 2 triangles, 4 vertices per face.
// Precondition: half_extents > 0.
TriangleMesh boxMesh(const Eigen::Vector3d& half_extents);

// A sphere of `radius` [m] about the origin: `segments` meridians (at least 3) and
// max(2, segments / 2) bands from pole to pole along z. Its vertices lie on the sphere, so it
// is inscribed in it. Precondition: radius > 0.
TriangleMesh sphereMesh(double radius, int segments);

// A cylinder of `radius` [m] and `length` [m] along z, centred on the origin: a regular prism
// with `segments` sides (at least 3) inscribed in it, with flat caps. Preconditions: radius > 0,
// length > 0.
TriangleMesh cylinderMesh(double radius, double length, int segments);

// A capsule along z, centred on the origin: the cap centres are at z = ±length / 2 [m] and
// the caps of `radius` [m] reach z = ±(length / 2 + radius). `segments` meridians (at least 3),
// and max(1, segments / 4) bands per cap; the vertices lie on the capsule. With length 0 it is
// a sphere of 2 * max(1, segments / 4) bands. Preconditions: radius > 0, length >= 0.
TriangleMesh capsuleMesh(double radius, double length, int segments);

// The convex hull of `points` [m], computed with Bullet's btConvexHullComputer, grown by
// `margin` [m] (the Minkowski sum with a ball, as Bullet's margin makes it).
// With no margin each facet (coplanar facets merged into one polygon) is a fan of triangles
// with flat normals, and every vertex is one of `points`. Bullet chooses them on a grid of
// 1/10216 of the points' extent along each axis, so a point that close to the hull's surface
// may be left out, and the mesh may be non-convex at that scale.
// A positive margin rounds the hull: the mesh is the convex hull of points that lie on the
// rounded surface (every facet offset outward by the margin, arcs of at most 2 pi / segments
// across every edge, and points on the sphere about every vertex in a segments x segments / 2
// grid of directions), with their smooth normals. Its vertices are Bullet's copies of those
// points, rounded to the grid above (which keeps the mesh convex): they lie within 1e-4 of
// the rounded hull's extent from its surface, and its rounded parts are approximated as
// sphereMesh approximates a sphere. A margin under 10 grid steps (1/1000 of the extent) is
// not drawn.
// Returns an empty mesh for fewer than 4 points, a non-finite point, or points that span no
// volume. Precondition: margin >= 0; segments is clamped to at least 3.
TriangleMesh hullMesh(const std::vector<Eigen::Vector3d>& points, double margin,
                      int segments = 32);

// The mesh of an obstacle's shape in its frame O, with `segments` as in the shape functions
// above. Precondition: the obstacle passed the scene file's validation.
TriangleMesh obstacleMesh(const ObstacleModel& obstacle, int segments = 32);

// A capsule of `radius` [m] whose cap centres are p_a and p_b (for a link capsule: p_L_a and
// p_L_b, in the link frame L) [m], with `segments` as in capsuleMesh; a sphere about their
// midpoint when they coincide (closer than 1e-9 m). Precondition: radius > 0.
TriangleMesh capsuleBetween(const Eigen::Vector3d& p_a, const Eigen::Vector3d& p_b, double radius,
                            int segments = 24);

// The region of a protection zone, a box or a sphere, in its frame Z.
// Precondition: the zone passed the scene file's validation.
TriangleMesh zoneMesh(const ProtectionZone& zone, int segments = 32);

}  // namespace glissade
