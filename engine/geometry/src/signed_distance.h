// The exact signed distance between two Bullet convex shapes (engine-internal: Bullet types).
#pragma once

#include <BulletCollision/CollisionShapes/btConvexShape.h>
#include <LinearMath/btTransform.h>

namespace glissade {

// Result of signedDistance, in world coordinates.
struct ShapeDistance {
  double distance = 0.0;   // > 0 apart, < 0 overlapping (penetration depth) [m]
  btVector3 p_W_a;         // witness point on shape a
  btVector3 p_W_b;         // witness point on shape b
  btVector3 n_W_ba;        // unit normal from b towards a
  bool valid = false;      // false if GJK/EPA reported nothing
};

// Runs btGjkPairDetector with btGjkEpaPenetrationDepthSolver and refines its result on the
// shapes' cores (see signed_distance.cc): exact to rounding for points, segments and polytopes,
// and for points and segments against cylinders. Shape margins are part of the shapes: sphere
// and capsule radii are their margins and must stay; hulls, boxes and cylinders must have zero
// margin (or a margin meant to enlarge them). Penetrations use thread-local buffers that grow
// once and are then reused.
ShapeDistance signedDistance(const btConvexShape& a, const btTransform& X_W_a,
                             const btConvexShape& b, const btTransform& X_W_b);

}  // namespace glissade
