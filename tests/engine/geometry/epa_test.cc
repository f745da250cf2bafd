// EPA on the cores (engine/geometry/src/epa.h): the penetration of a point in a box and in a
// tetrahedron and of a segment in a box, from GJK's simplex, against the closed forms of
// tests/engine/geometry/closed_forms.h (exact for these polytopes); and blowUp on flat Minkowski
// differences.
#include "epa.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include <BulletCollision/CollisionShapes/btCapsuleShape.h>
#include <BulletCollision/CollisionShapes/btSphereShape.h>

#include "geometry/closed_forms.h"
#include "geometry/obstacle_models.h"
#include "geometry/rng.h"
#include "geometry/segment_in_box_case.h"
#include "gjk.h"
#include "glissade/geometry/bullet_shapes.h"

namespace glissade {
namespace {

using glissade::testing::boxObstacle;
using glissade::testing::CoreSd;
using glissade::testing::hullObstacle;
using glissade::testing::makePolytope;
using glissade::testing::pointBox;
using glissade::testing::pointPolytope;
using glissade::testing::pose;
using glissade::testing::SegmentInBoxCase;
using glissade::testing::drawSegmentInBox;
using glissade::testing::PointSd;
using glissade::testing::Polytope;
using glissade::testing::Rng;

using Eigen::Isometry3d;
using Eigen::Vector3d;

// EPA is exact for polytopes: depths to rounding, normals and witnesses nearly so.
constexpr double kEpaDistanceTol = 1e-12;  // [m]
constexpr double kEpaNormalTol = 1e-10;    // [-]

// GJK, then EPA from its tetrahedron: the penetration of overlapping cores, and whether EPA
// converged (false also when GJK found them apart or blowUp found the difference flat).
CoreDistance epaFromGjk(const Cores& cores, bool* converged) {
  *converged = false;
  Simplex last;
  if (gjk(cores, btVector3(0, 0, 0), cores.centreDifference(), &last).valid) return {};
  if (!blowUp(cores, &last)) return {};
  return epa(cores, last, converged);
}

// A point core (a sphere's centre) inside a box or a tetrahedron, at a random pose: the depth
// to the nearest face, its normal, the point as A's witness and its foot on the face as B's.
TEST(Epa, PointInsideBoxAndTetrahedron) {
  const Polytope tetrahedron = makePolytope(
      {Vector3d(-0.1, -0.1, -0.1), Vector3d(0.3, -0.05, -0.1), Vector3d(-0.05, 0.25, -0.08),
       Vector3d(0.02, 0.03, 0.28)},
      {{0, 1, 2}, {0, 1, 3}, {0, 2, 3}, {1, 2, 3}});
  Rng rng(91);
  double worst_distance = 0, worst_normal = 0, worst_witness = 0;
  int count = 0;
  for (int i = 0; i < 1000; ++i) {
    const bool box = i % 2 == 0;
    const Vector3d h(rng.uniform(0.05, 0.4), rng.uniform(0.05, 0.4), rng.uniform(0.05, 0.4));
    const auto shape =
        makeObstacleShape(box ? boxObstacle(h) : hullObstacle(tetrahedron.vertices));
    const Vector3d p_O = box ? rng.inBox(h) : Vector3d(rng.inBox(Vector3d::Constant(0.2)));
    const PointSd expected = box ? pointBox(p_O, h) : pointPolytope(p_O, tetrahedron);
    // a clear nearest face, well inside
    if (expected.sd > -1e-3 || expected.ambiguity < 1e-4) continue;
    const Isometry3d X_W_O = rng.pose(1.0);
    const btSphereShape sphere(0.05);
    const btTransform X_a(btMatrix3x3::getIdentity(), toBt(X_W_O * p_O)), X_b = toBt(X_W_O);
    bool converged = false;
    const CoreDistance d = epaFromGjk(Cores(sphere, X_a, *shape, X_b), &converged);
    ++count;
    ASSERT_TRUE(d.valid);
    EXPECT_TRUE(converged);
    worst_distance = std::max(worst_distance, std::abs(d.distance - expected.sd));
    worst_normal = std::max(worst_normal, (toEigen(d.n) - X_W_O.linear() * expected.n).norm());
    worst_witness = std::max({worst_witness, (toEigen(d.a) - X_W_O * p_O).norm(),
                              (toEigen(d.b) - X_W_O * expected.q).norm()});
  }
  EXPECT_GT(count, 300);
  EXPECT_LT(worst_distance, kEpaDistanceTol);
  EXPECT_LT(worst_normal, kEpaNormalTol);
  EXPECT_LT(worst_witness, kEpaNormalTol);
}

// A segment core (a capsule's axis) overlapping a box: the depth over the zonotope's facets.
TEST(Epa, SegmentOverlappingBox) {
  Rng rng(92);
  double worst_distance = 0, worst_normal = 0, worst_apart = 0;
  int count = 0;
  for (int i = 0; i < 1000; ++i) {
    SegmentInBoxCase c;
    if (!drawSegmentInBox(&rng, &c)) continue;
    const CoreSd& expected = c.expected;
    const Isometry3d& X_W_O = c.X_W_O;
    bool converged = false;
    const CoreDistance d = epaFromGjk(Cores(*c.capsule, c.X_W_C, *c.box, c.X_W_B), &converged);
    ++count;
    ASSERT_TRUE(d.valid);
    EXPECT_TRUE(converged);
    worst_distance = std::max(worst_distance, std::abs(d.distance - expected.sd));
    worst_normal = std::max(worst_normal, (toEigen(d.n) - X_W_O.linear() * expected.n).norm());
    // the witnesses are the depth apart along the normal (not unique: a face contact)
    worst_apart = std::max(worst_apart, (toEigen(d.a - d.b) - d.distance * toEigen(d.n)).norm());
  }
  EXPECT_GT(count, 300);
  EXPECT_LT(worst_distance, kEpaDistanceTol);
  EXPECT_LT(worst_normal, kEpaNormalTol);
  EXPECT_LT(worst_apart, kEpaNormalTol);
}

// Crossing segments, a point on a segment and concentric points have a flat Minkowski
// difference: no tetrahedron, no EPA.
TEST(Epa, BlowUpFindsFlatDifferences) {
  const btCapsuleShapeZ along_z(0.05, 0.4);
  const btCapsuleShapeX along_x(0.03, 0.3);
  const btSphereShape sphere(0.02);
  const btTransform X = toBt(pose(Vector3d(0.1, 0.2, 0.3), 0.7, Vector3d(1, 2, 3)));
  const btTransform X_up(X.getBasis(), X(btVector3(0, 0, 0.1)));  // on its z axis
  struct Case {
    const btConvexShape& a;
    const btTransform& X_a;
    const btConvexShape& b;
  };
  for (const Case& c : {Case{along_x, X_up, along_z}, Case{sphere, X_up, along_z},
                        Case{sphere, X, sphere}}) {
    const Cores cores(c.a, c.X_a, c.b, X);
    Simplex last;
    ASSERT_FALSE(gjk(cores, btVector3(0, 0, 0), cores.centreDifference(), &last).valid);
    EXPECT_FALSE(blowUp(cores, &last));
  }
  // a point inside a box has a volume
  const auto box = makeObstacleShape(boxObstacle(Vector3d(0.1, 0.2, 0.3)));
  const Cores cores(sphere, X_up, *box, X);
  Simplex last;
  ASSERT_FALSE(gjk(cores, btVector3(0, 0, 0), cores.centreDifference(), &last).valid);
  EXPECT_TRUE(blowUp(cores, &last));
  EXPECT_EQ(last.n, 4);
}

}  // namespace
}  // namespace glissade
