// A random capsule core (a segment) overlapping a box, with its exact depth: the case EPA and the
// penetration probe are both checked on (the maximum of the separated distance sits on a kink of
// the zonotope's facets). Drawn the same way for both, from the caller's seeded Rng.
#pragma once

#include <memory>

#include <BulletCollision/CollisionShapes/btCapsuleShape.h>
#include <Eigen/Geometry>

#include "geometry/closed_forms.h"
#include "geometry/obstacle_models.h"
#include "geometry/rng.h"
#include "glissade/geometry/bullet_shapes.h"

namespace glissade::testing {

struct SegmentInBoxCase {
  std::unique_ptr<btConvexShape> box;       // the box [-h, h] in its frame O
  std::unique_ptr<btCapsuleShapeZ> capsule; // radius 0.05, its axis the segment (along z of C)
  Eigen::Isometry3d X_W_O = Eigen::Isometry3d::Identity();
  btTransform X_W_C, X_W_B;                 // the capsule's and the box's poses, for the cores
  CoreSd expected;                          // the segment's depth in the box, normal in O
};

// Draws one case: half extents in [0.05, 0.4] m, a segment of 0.02 to 0.8 m turned at random about
// a centre inside the box, the pair at a random pose within 1 m. False (nothing to check) when
// the segment is less than 1 mm deep or its deepest direction is ambiguous (two facets within
// 1e-4 m): the draws are taken either way, so a seed gives the same sequence of cases.
inline bool drawSegmentInBox(Rng* rng, SegmentInBoxCase* c) {
  const Eigen::Vector3d h(rng->uniform(0.05, 0.4), rng->uniform(0.05, 0.4), rng->uniform(0.05, 0.4));
  const double length = rng->uniform(0.02, 0.8);
  Eigen::Isometry3d X_O_C = Eigen::Isometry3d::Identity();
  X_O_C.linear() = rng->rotation();
  X_O_C.translation() = rng->inBox(h);
  c->expected = segmentBox(X_O_C * Eigen::Vector3d(0, 0, -0.5 * length),
                           X_O_C * Eigen::Vector3d(0, 0, 0.5 * length), h);
  if (c->expected.sd > -1e-3 || c->expected.ambiguity < 1e-4) return false;
  c->X_W_O = rng->pose(1.0);
  c->box = makeObstacleShape(boxObstacle(h));
  c->capsule = std::make_unique<btCapsuleShapeZ>(0.05, length);
  c->X_W_C = toBt(c->X_W_O * X_O_C);
  c->X_W_B = toBt(c->X_W_O);
  return true;
}

}  // namespace glissade::testing
