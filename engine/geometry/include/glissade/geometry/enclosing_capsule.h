// The capsule that encloses a set of points (a convex part of a URDF collision mesh), for the
// arm's capsule-and-point collision model.
#pragma once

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

}  // namespace glissade
