// The cores of two Bullet convex shapes (engine-internal: Bullet types): every shape here is a
// core (its support mapping without margin: point, segment, box, hull, cylinder) grown by a ball
// of its margin, and the algorithms (gjk.h, epa.h, penetration_probe.h, cylinder_distance.h)
// measure the cores; signed_distance.h subtracts the margins.
#pragma once

#include <algorithm>

#include <BulletCollision/CollisionShapes/btConvexShape.h>
#include <LinearMath/btTransform.h>

namespace glissade {

// The signed distance between two cores, A translated by some shift.
struct CoreDistance {
  bool valid = false;  // GJK: the cores are apart; others: a result was found
  double distance = 0;
  btVector3 a{0, 0, 0}, b{0, 0, 0};  // witness points on (the translated) A and on B
  btVector3 n{0, 0, 1};              // unit, from B to A
};

// A point of the Minkowski difference of the cores, w = a - b, with the points it comes from.
struct Vertex {
  btVector3 w, a, b;
};

// The cores of two shapes (their support mappings without margin). It keeps references to the
// shapes and their poses, which must outlive it.
class Cores {
 public:
  Cores(const btConvexShape& a, const btTransform& X_a, const btConvexShape& b,
        const btTransform& X_b)
      : a_(a), b_(b), X_a_(X_a), X_b_(X_b) {
    btVector3 c;
    btScalar ra = 0, rb = 0;
    a.getBoundingSphere(c, ra);
    b.getBoundingSphere(c, rb);
    size_ = std::max<double>(ra + rb, 1e-9);
  }

  // The point of (A + shift) - B farthest along `dir` (nonzero). The direction is normalised:
  // some shapes (btCapsuleShape) replace directions shorter than 0.01 by the x axis.
  Vertex support(const btVector3& dir, const btVector3& shift) const {
    const btVector3 u = dir / dir.length();
    const btVector3 pa = X_a_(a_.localGetSupportingVertexWithoutMargin(u * X_a_.getBasis())) + shift;
    const btVector3 pb = X_b_(b_.localGetSupportingVertexWithoutMargin(-u * X_b_.getBasis()));
    return {pa - pb, pa, pb};
  }
  // A length of the problem (the sum of the bounding radii), for relative tolerances.
  double size() const { return size_; }
  // The origin of A's frame less that of B's: a first direction from B to A.
  btVector3 centreDifference() const { return X_a_.getOrigin() - X_b_.getOrigin(); }

 private:
  const btConvexShape& a_;
  const btConvexShape& b_;
  const btTransform& X_a_;
  const btTransform& X_b_;
  double size_ = 1;
};

}  // namespace glissade
