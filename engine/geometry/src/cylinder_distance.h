// A point or a segment against a cylinder, in closed form (engine-internal: Bullet types): a
// cylinder offers GJK only rim points as support points, so GJK creeps towards a point of its
// side and stops with a normal off by 1e-5 when the distance is small; these need no support
// mapping.
#pragma once

#include <BulletCollision/CollisionShapes/btConvexShape.h>
#include <LinearMath/btTransform.h>

#include "cores.h"

namespace glissade {

// A solid cylinder about one axis of its frame, without margin.
struct Cylinder {
  btTransform X;  // the cylinder's frame (its centre at the origin)
  int axis = 2;   // the axis it is about: 0, 1 or 2 for x, y or z
  double radius = 0, half_height = 0;  // [m]
};

// The cylinder of a btCylinderShape (of any axis) at pose X; false for any other shape.
bool cylinderOf(const btConvexShape& shape, const btTransform& X, Cylinder* c);

// The signed distance of point p (cylinder frame) to the cylinder, with the nearest boundary
// point q and the outward normal n there (inside: of the nearest of the side and the caps).
double pointCylinder(const Cylinder& c, const btVector3& p, btVector3* q, btVector3* n);

// Segment a-b (world) against the cylinder: the nearest point of the segment minimises the
// convex signed distance along it, where its slope (monotone) changes sign; the root is found by
// the Illinois variant of regula falsi. Valid when the segment is apart, or when `overlap_ok`
// (then the signed distance of its deepest point, only a bound on the segment's penetration).
// The result's a lies on the segment, b on the cylinder, n points from b to a.
CoreDistance segmentCylinder(const Cylinder& c, const btVector3& a_W, const btVector3& b_W,
                             bool overlap_ok);

}  // namespace glissade
