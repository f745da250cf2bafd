// The penetration probe (engine/geometry/src/penetration_probe.h): the maximum over n of the
// separated distance sd(A + t n, B) - t, with GJK or the cylinder's closed form as the separated
// distance, against the closed forms of tests/engine/geometry/closed_forms.h: a segment in a box
// (where EPA is exact), crossing segments and coincident points (flat Minkowski
// differences, where EPA cannot start), and a segment piercing a cylinder.
#include "penetration_probe.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include <BulletCollision/CollisionShapes/btCapsuleShape.h>
#include <BulletCollision/CollisionShapes/btSphereShape.h>

#include "cylinder_distance.h"
#include "geometry/closed_forms.h"
#include "geometry/obstacle_models.h"
#include "geometry/rng.h"
#include "geometry/segment_in_box_case.h"
#include "gjk.h"
#include "glissade/geometry/bullet_shapes.h"

namespace glissade {
namespace {

using glissade::testing::CoreSd;
using glissade::testing::cylinderObstacle;
using glissade::testing::pose;
using glissade::testing::Rng;
using glissade::testing::SegmentInBoxCase;
using glissade::testing::drawSegmentInBox;

using Eigen::Isometry3d;
using Eigen::Vector3d;

constexpr double kProbeTol = 1e-9;  // on depths [m] and normals [-]

// The probe with GJK as the separated distance, from `guesses` (directions from B to A).
CoreDistance probeWithGjk(const Cores& cores, std::initializer_list<Vector3d> guesses) {
  const auto apart = [&cores](const btVector3& shift, const btVector3& guess) {
    return gjk(cores, shift, guess);
  };
  btVector3 directions[8];
  int count = 0;
  for (const Vector3d& g : guesses) directions[count++] = toBt(g);
  return probePenetration(cores, apart, directions, count);
}

// `n` turned by `angle` [rad] about a random axis across it.
Vector3d turned(const Vector3d& n, double angle, Rng* rng) {
  const Vector3d axis = n.cross(rng->unit()).normalized();
  return Eigen::AngleAxisd(angle, axis) * n;
}

// A segment core overlapping a box (a polytope, EPA's case: the maximum sits on a kink, and
// from a guess off the normal the probe may stop short of it). From the normal: the depth over
// the zonotope's facets, the normal, and witnesses the depth apart along it; from random
// directions: never deeper than the true depth (every probe bounds the signed distance below).
TEST(PenetrationProbe, SegmentInBox) {
  Rng rng(101);
  double worst_distance = 0, worst_normal = 0, worst_apart = 0, worst_bound = -1;
  int count = 0;
  for (int i = 0; i < 300; ++i) {
    SegmentInBoxCase c;
    if (!drawSegmentInBox(&rng, &c)) continue;
    const CoreSd& expected = c.expected;
    const Isometry3d& X_W_O = c.X_W_O;
    const Cores cores(*c.capsule, c.X_W_C, *c.box, c.X_W_B);
    const Vector3d n_W = X_W_O.linear() * expected.n;
    const CoreDistance d = probeWithGjk(cores, {n_W});
    ++count;
    ASSERT_TRUE(d.valid);
    worst_distance = std::max(worst_distance, std::abs(d.distance - expected.sd));
    worst_normal = std::max(worst_normal, (toEigen(d.n) - n_W).norm());
    worst_apart = std::max(worst_apart, (toEigen(d.a - d.b) - d.distance * toEigen(d.n)).norm());
    const CoreDistance anywhere = probeWithGjk(cores, {rng.unit(), rng.unit()});
    ASSERT_TRUE(anywhere.valid);
    worst_bound = std::max(worst_bound, anywhere.distance - expected.sd);
  }
  EXPECT_GT(count, 100);
  EXPECT_LT(worst_distance, kProbeTol);
  EXPECT_LT(worst_normal, kProbeTol);
  EXPECT_LT(worst_apart, kProbeTol);
  EXPECT_LT(worst_bound, 1e-12);
}

// Crossing segments touch: no depth, the normal across both (from a guess off by up to 0.3
// rad); so do coincident points, from any guess.
TEST(PenetrationProbe, CrossingSegmentsAndCoincidentPoints) {
  Rng rng(102);
  for (int i = 0; i < 50; ++i) {
    // two capsule axes through one point, at random angles
    const Isometry3d X_W_A = rng.pose(0.5);
    Isometry3d X_W_B = X_W_A;
    X_W_B.linear() = rng.rotation();
    X_W_B.translation() += X_W_A.linear().col(2) * rng.uniform(-0.1, 0.1) -
                           X_W_B.linear().col(2) * rng.uniform(-0.1, 0.1);
    const btCapsuleShapeZ a(0.05, 0.4), b(0.03, 0.3);
    const btTransform X_a = toBt(X_W_A), X_b = toBt(X_W_B);
    const Vector3d across = X_W_A.linear().col(2).cross(X_W_B.linear().col(2)).normalized();
    const CoreDistance d =
        probeWithGjk(Cores(a, X_a, b, X_b), {turned(across, rng.uniform(0, 0.3), &rng)});
    ASSERT_TRUE(d.valid);
    EXPECT_NEAR(d.distance, 0, kProbeTol);
    EXPECT_NEAR(std::abs(toEigen(d.n).dot(across)), 1, kProbeTol);
  }
  const btSphereShape a(0.05), b(0.1);
  const btTransform X = toBt(pose(Vector3d(0.1, 0.2, 0.3), 0.4, Vector3d(1, 0, 1)));
  const CoreDistance d = probeWithGjk(Cores(a, X, b, X), {rng.unit()});
  ASSERT_TRUE(d.valid);
  EXPECT_NEAR(d.distance, 0, kProbeTol);
  EXPECT_NEAR(d.n.length(), 1, kProbeTol);
}

// A segment piercing a cylinder's side radially, its inner end 0.05 deep, with the closed form
// as the separated distance: pushed out along the radius by 0.05.
TEST(PenetrationProbe, SegmentPiercingACylinder) {
  const Isometry3d X_W_O = pose(Vector3d(0.4, -0.3, 0.8), 0.6, Vector3d(1, 2, 3));
  const auto shape = makeObstacleShape(cylinderObstacle(0.1, 0.4, X_W_O));
  const btTransform X_b = toBt(X_W_O);
  Cylinder c;
  ASSERT_TRUE(cylinderOf(*shape, X_b, &c));
  const btVector3 a = toBt(X_W_O * Vector3d(0.05, 0, 0)), b = toBt(X_W_O * Vector3d(0.3, 0, 0));
  // the capsule whose core is the segment a-b
  const btCapsuleShapeX capsule(0.03, 0.25);
  const btTransform X_a(X_b.getBasis(), (a + b) * 0.5);
  const Cores cores(capsule, X_a, *shape, X_b);
  const auto apart = [&](const btVector3& shift, const btVector3&) {
    return segmentCylinder(c, a + shift, b + shift, false);
  };
  const btVector3 axis = X_b.getBasis().getColumn(2);
  const btVector3 guesses[3] = {cores.centreDifference(), axis, -axis};
  const CoreDistance d = probePenetration(cores, apart, guesses, 3);
  ASSERT_TRUE(d.valid);
  EXPECT_NEAR(d.distance, -0.05, kProbeTol);
  EXPECT_LT((toEigen(d.n) - X_W_O.linear() * Vector3d::UnitX()).norm(), kProbeTol);
  EXPECT_LT((toEigen(d.b) - X_W_O * Vector3d(0.1, 0, 0)).norm(), kProbeTol);
  EXPECT_LT((toEigen(d.a) - X_W_O * Vector3d(0.05, 0, 0)).norm(), kProbeTol);
}

// Zero guesses give no direction to start from.
TEST(PenetrationProbe, NoDirectionNoResult) {
  const btSphereShape a(0.05), b(0.1);
  const btTransform X = btTransform::getIdentity();
  const Cores cores(a, X, b, X);
  const auto apart = [&cores](const btVector3& shift, const btVector3& guess) {
    return gjk(cores, shift, guess);
  };
  const btVector3 zeros[2] = {btVector3(0, 0, 0), btVector3(0, 0, 0)};
  EXPECT_FALSE(probePenetration(cores, apart, zeros, 2).valid);
  EXPECT_FALSE(probePenetration(cores, apart, zeros, 0).valid);
}

}  // namespace
}  // namespace glissade
