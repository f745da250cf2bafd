// GJK on the cores (engine/geometry/src/gjk.h): the distance, witness points and normal of a
// point, a segment, a box and a hull that are apart, against the closed forms of
// tests/engine/geometry/closed_forms.h, on random poses; the translated core; and the simplex it
// hands to EPA when the cores overlap.
#include "gjk.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <memory>

#include <BulletCollision/CollisionShapes/btCapsuleShape.h>
#include <BulletCollision/CollisionShapes/btSphereShape.h>

#include "geometry/box_corners.h"
#include "geometry/closed_forms.h"
#include "geometry/obstacle_models.h"
#include "geometry/rng.h"
#include "glissade/geometry/bullet_shapes.h"

namespace glissade {
namespace {

using glissade::testing::boxCorners;
using glissade::testing::boxObstacle;
using glissade::testing::closestSegSeg;
using glissade::testing::CoreSd;
using glissade::testing::cylinderObstacle;
using glissade::testing::hullObstacle;
using glissade::testing::pointBox;
using glissade::testing::pointCylinder;
using glissade::testing::PointSd;
using glissade::testing::Rng;
using glissade::testing::SegSeg;
using glissade::testing::segmentBox;

using Eigen::Isometry3d;
using Eigen::Vector3d;

// GJK reaches a relative duality gap of 1e-14: distances to rounding, witnesses and normals
// nearly so.
constexpr double kGjkDistanceTol = 1e-12;  // [m]
constexpr double kGjkWitnessTol = 1e-10;   // [m] and [-]

// The largest errors of GJK's results over a sweep.
struct GjkErrors {
  double distance = 0, witness = 0, normal = 0;
  int count = 0;

  // One result against the expected distance, witnesses on A and B (world) and normal.
  void add(const CoreDistance& d, double distance_expected, const Vector3d& a, const Vector3d& b,
           const Vector3d& n, bool witness_unique) {
    ++count;
    EXPECT_TRUE(d.valid);
    distance = std::max(distance, std::abs(d.distance - distance_expected));
    normal = std::max(normal, (toEigen(d.n) - n).norm());
    if (witness_unique) {
      witness = std::max({witness, (toEigen(d.a) - a).norm(), (toEigen(d.b) - b).norm()});
    }
    // the witnesses are a distance apart along the normal, whether or not unique
    witness = std::max(witness, (toEigen(d.a - d.b) - d.distance * toEigen(d.n)).norm());
  }
  void expectWithinTolerances() const {
    EXPECT_LT(distance, kGjkDistanceTol) << count << " cases";
    EXPECT_LT(witness, kGjkWitnessTol) << count << " cases";
    EXPECT_LT(normal, kGjkWitnessTol) << count << " cases";
  }
};

// A point core (a sphere's centre) against a box core, and against the box as a hull of its
// corners (coplanar vertices, where btGjkPairDetector stops on a wrong simplex), at least 1e-3
// apart.
TEST(Gjk, PointAgainstBoxAndBoxHull) {
  Rng rng(81);
  GjkErrors errors;
  for (int i = 0; i < 2000; ++i) {
    const Vector3d h(rng.uniform(0.05, 0.4), rng.uniform(0.05, 0.4), rng.uniform(0.05, 0.4));
    const auto box = makeObstacleShape(i % 2 ? boxObstacle(h) : hullObstacle(boxCorners(h)));
    const Isometry3d X_W_O = rng.pose(1.0);
    const Vector3d p_O = rng.inBox(h + Vector3d::Constant(0.3));
    const PointSd expected = pointBox(p_O, h);
    if (expected.sd < 1e-3) continue;
    const btSphereShape sphere(rng.uniform(0.01, 0.1));  // its core: the centre
    const btTransform X_a(btMatrix3x3::getIdentity(), toBt(X_W_O * p_O)), X_b = toBt(X_W_O);
    const Cores cores(sphere, X_a, *box, X_b);
    const CoreDistance d = gjk(cores, btVector3(0, 0, 0), cores.centreDifference());
    errors.add(d, expected.sd, X_W_O * p_O, X_W_O * expected.q, X_W_O.linear() * expected.n, true);
  }
  EXPECT_GT(errors.count, 1000);
  errors.expectWithinTolerances();
}

// A segment core (a capsule's axis) against a box core.
TEST(Gjk, SegmentAgainstBox) {
  Rng rng(82);
  GjkErrors errors;
  for (int i = 0; i < 2000; ++i) {
    const Vector3d h(rng.uniform(0.05, 0.4), rng.uniform(0.05, 0.4), rng.uniform(0.05, 0.4));
    const auto box = makeObstacleShape(boxObstacle(h));
    const Isometry3d X_W_O = rng.pose(1.0);
    // the capsule along z of its frame C, placed in the box frame
    const double length = rng.uniform(0.02, 0.6);
    Isometry3d X_O_C = Isometry3d::Identity();
    X_O_C.linear() = rng.rotation();
    X_O_C.translation() = rng.inBox(h + Vector3d::Constant(0.3));
    const Vector3d a_O = X_O_C * Vector3d(0, 0, -0.5 * length);
    const Vector3d b_O = X_O_C * Vector3d(0, 0, 0.5 * length);
    const CoreSd expected = segmentBox(a_O, b_O, h);
    if (expected.sd < 1e-3) continue;
    const btCapsuleShapeZ capsule(rng.uniform(0.01, 0.1), length);
    const btTransform X_a = toBt(X_W_O * X_O_C), X_b = toBt(X_W_O);
    const Cores cores(capsule, X_a, *box, X_b);
    const CoreDistance d = gjk(cores, btVector3(0, 0, 0), cores.centreDifference());
    errors.add(d, expected.sd, X_W_O * expected.p_core, X_W_O * expected.q,
               X_W_O.linear() * expected.n, expected.witness_unique);
  }
  EXPECT_GT(errors.count, 1000);
  errors.expectWithinTolerances();
}

// Two segment cores (capsule axes): the nearest points of two segments.
TEST(Gjk, SegmentAgainstSegment) {
  Rng rng(83);
  GjkErrors errors;
  for (int i = 0; i < 2000; ++i) {
    const double la = rng.uniform(0.02, 0.6), lb = rng.uniform(0, 0.6);
    const Isometry3d X_W_A = rng.pose(0.3), X_W_B = rng.pose(0.3);
    const Vector3d a0 = X_W_A * Vector3d(0, 0, -0.5 * la), a1 = X_W_A * Vector3d(0, 0, 0.5 * la);
    const Vector3d b0 = X_W_B * Vector3d(0, 0, -0.5 * lb), b1 = X_W_B * Vector3d(0, 0, 0.5 * lb);
    const SegSeg expected = closestSegSeg(a0, a1, b0, b1);
    if (expected.dist < 1e-3) continue;
    const btCapsuleShapeZ a(0.05, la), b(0.02, lb);
    const btTransform X_a = toBt(X_W_A), X_b = toBt(X_W_B);
    const Cores cores(a, X_a, b, X_b);
    const CoreDistance d = gjk(cores, btVector3(0, 0, 0), cores.centreDifference());
    // parallel segments touch along a stretch
    const bool unique = std::abs(X_W_A.linear().col(2).dot(X_W_B.linear().col(2))) < 1 - 1e-6;
    errors.add(d, expected.dist, expected.c1, expected.c2,
               (expected.c1 - expected.c2) / expected.dist, unique);
  }
  EXPECT_GT(errors.count, 1000);
  errors.expectWithinTolerances();
}

// A point core against a cylinder core (curved: its support points are on its rims, and GJK
// approaches a point of its side only in the limit), at least 1e-2 apart: the distance to the
// duality gap.
TEST(Gjk, PointAgainstCylinder) {
  Rng rng(85);
  GjkErrors errors;
  for (int i = 0; i < 2000; ++i) {
    const double R = rng.uniform(0.03, 0.3), H = rng.uniform(0.03, 0.4);
    const auto cylinder = makeObstacleShape(cylinderObstacle(R, 2 * H));
    const Isometry3d X_W_O = rng.pose(1.0);
    const Vector3d p_O = rng.inBox(Vector3d(R + 0.3, R + 0.3, H + 0.3));
    const PointSd expected = pointCylinder(p_O, R, H);
    if (expected.sd < 1e-2) continue;
    const btSphereShape sphere(0.05);
    const btTransform X_a(btMatrix3x3::getIdentity(), toBt(X_W_O * p_O)), X_b = toBt(X_W_O);
    const Cores cores(sphere, X_a, *cylinder, X_b);
    const CoreDistance d = gjk(cores, btVector3(0, 0, 0), cores.centreDifference());
    errors.add(d, expected.sd, X_W_O * p_O, X_W_O * expected.q, X_W_O.linear() * expected.n, true);
  }
  EXPECT_GT(errors.count, 1000);
  errors.expectWithinTolerances();
}

// The shift translates A: the distance of the point p + shift to the box.
TEST(Gjk, ShiftTranslatesTheFirstCore) {
  const Vector3d h(0.3, 0.2, 0.1);
  const auto box = makeObstacleShape(boxObstacle(h));
  const btSphereShape sphere(0.05);
  const btTransform X_a(btMatrix3x3::getIdentity(), btVector3(0.1, 0.05, 0.02));  // inside
  const btTransform X_b = btTransform::getIdentity();
  const Cores cores(sphere, X_a, *box, X_b);
  for (const Vector3d& shift : {Vector3d(0.5, 0, 0), Vector3d(0, 0, 0.3), Vector3d(0.4, 0.4, 0.4)}) {
    const Vector3d p = Vector3d(0.1, 0.05, 0.02) + shift;
    const PointSd expected = pointBox(p, h);
    const CoreDistance d = gjk(cores, toBt(shift), toBt(shift));
    ASSERT_TRUE(d.valid);
    EXPECT_NEAR(d.distance, expected.sd, kGjkDistanceTol);
    EXPECT_LT((toEigen(d.a) - p).norm(), kGjkWitnessTol);
    EXPECT_LT((toEigen(d.b) - expected.q).norm(), kGjkWitnessTol);
    EXPECT_LT((toEigen(d.n) - expected.n).norm(), kGjkWitnessTol);
  }
}

// Overlapping cores are invalid, and the simplex left is a tetrahedron about the origin, from
// which EPA starts; touching (a point on a face) counts as overlapping.
TEST(Gjk, OverlappingCoresLeaveATetrahedronAboutTheOrigin) {
  Rng rng(84);
  for (int i = 0; i < 200; ++i) {
    const Vector3d h(rng.uniform(0.05, 0.4), rng.uniform(0.05, 0.4), rng.uniform(0.05, 0.4));
    const auto box = makeObstacleShape(boxObstacle(h));
    const btSphereShape sphere(0.05);
    const btTransform X_b = toBt(rng.pose(1.0));
    const btTransform X_a(btMatrix3x3::getIdentity(), X_b(toBt(rng.inBox(0.9 * h))));
    const Cores cores(sphere, X_a, *box, X_b);
    Simplex last;
    const CoreDistance d = gjk(cores, btVector3(0, 0, 0), cores.centreDifference(), &last);
    EXPECT_FALSE(d.valid);
    ASSERT_EQ(last.n, 4);
    Simplex copy = last;
    EXPECT_FALSE(reduceSimplex(&copy)) << "the origin is inside the simplex";
  }
  const auto box = makeObstacleShape(boxObstacle(Vector3d(0.5, 0.5, 0.5)));
  const btSphereShape sphere(0.05);
  const btTransform X_a(btMatrix3x3::getIdentity(), btVector3(0.5, 0.125, -0.25));
  const btTransform X_b = btTransform::getIdentity();
  EXPECT_FALSE(gjk(Cores(sphere, X_a, *box, X_b), btVector3(0, 0, 0), btVector3(1, 0, 0)).valid);
}

}  // namespace
}  // namespace glissade
