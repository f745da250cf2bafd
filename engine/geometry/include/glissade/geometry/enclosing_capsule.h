// The capsule that encloses a set of points (a convex part of a URDF collision mesh), for the
// arm's capsule-and-point collision model.
#pragma once

#include <array>
#include <vector>

#include <Eigen/Core>

#include "glissade/kinematics/robot_model.h"

namespace glissade {

// A capsule containing every point grown by `margin` (so, being convex, their convex hull
// grown by it too). Its axis is the points' principal axis through their centroid; its
// radius the largest distance of a point from that axis plus the margin; its segment the
// shortest one along the axis that then reaches every point (a point at axial coordinate t
// and distance r from the axis needs the segment to come within sqrt(R^2 - r^2) of t). Not
// the smallest capsule in general, but enclosing by construction. Needs at least one point.
CapsuleModel enclosingCapsule(const std::vector<Eigen::Vector3d>& points, double margin);

// The volume of a capsule [m^3].
double capsuleVolume(const CapsuleModel& capsule);

// At most `max_capsules` capsules whose union contains every triangle of a mesh (every vertex,
// edge and face of it, not only the vertices): the triangles are split into groups, and each
// group's capsule is enclosingCapsule of its triangles' vertices, so that each triangle lies
// whole in one convex capsule. Starting from one group, the group whose capsule is largest is
// cut in two at the median of its triangles' centroids along its principal axis while that
// makes the sum of the volumes smaller (by at least 5 %). Costs O(max_capsules * triangles
// log triangles) time and O(vertices + triangles) memory. A triangle soup (a binary STL,
// every triangle with its own three vertices) needs no welding: only vertex positions count.
// Needs at least one triangle, every index in range.
std::vector<CapsuleModel> enclosingCapsules(const std::vector<Eigen::Vector3d>& vertices,
                                            const std::vector<std::array<int, 3>>& triangles,
                                            int max_capsules);

}  // namespace glissade
