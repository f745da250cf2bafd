// The closed forms of a point and a segment against a cylinder
// (engine/geometry/src/cylinder_distance.h), for cylinders about each axis at random poses,
// against the signed distance in the meridian plane (the distance to a rectangle in (rho, z))
// and, for the nearest point, against dense sampling of the cylinder's surface and of the
// segment.
#include "cylinder_distance.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <memory>
#include <numbers>

#include <BulletCollision/CollisionShapes/btBoxShape.h>
#include <BulletCollision/CollisionShapes/btCylinderShape.h>

#include "geometry/closed_forms.h"
#include "geometry/obstacle_models.h"
#include "geometry/rng.h"
#include "glissade/geometry/bullet_shapes.h"

namespace glissade {
namespace {

using glissade::testing::closestOnSegment;
using glissade::testing::pose;
using glissade::testing::Rng;

using Eigen::Isometry3d;
using Eigen::Vector3d;

constexpr double kCylinderTol = 1e-12;  // on distances and points [m] and normals [-]

// A btCylinderShape about `axis` (0, 1, 2: x, y, z) of radius R and half height H, without
// margin.
std::unique_ptr<btCylinderShape> cylinderShape(int axis, double R, double H) {
  btVector3 h(R, R, R);
  h[axis] = H;
  std::unique_ptr<btCylinderShape> shape;
  if (axis == 0) shape = std::make_unique<btCylinderShapeX>(h);
  if (axis == 1) shape = std::make_unique<btCylinderShape>(h);  // Bullet's default is y
  if (axis == 2) shape = std::make_unique<btCylinderShapeZ>(h);
  shape->setMargin(0);
  return shape;
}

// The signed distance of p (cylinder frame) to the cylinder: that of (rho, z) to the rectangle
// [0, R] x [-H, H] of the meridian half-plane.
double meridianSd(const Cylinder& c, const btVector3& p) {
  const double rho = std::hypot(p[(c.axis + 1) % 3], p[(c.axis + 2) % 3]);
  const double dr = rho - c.radius, dz = std::abs(p[c.axis]) - c.half_height;
  if (dr > 0 || dz > 0) return std::hypot(std::max(dr, 0.0), std::max(dz, 0.0));
  return std::max(dr, dz);
}

// The least distance from p (cylinder frame) to points of the cylinder's surface sampled about
// every 2 mm (side and caps, rims included).
double sampledSurfaceDistance(const Cylinder& c, const btVector3& p) {
  const int u = c.axis, i = (u + 1) % 3, j = (u + 2) % 3;
  const int angles = 1000;
  const int heights = static_cast<int>(c.half_height / 0.001) + 1;
  const int radii = static_cast<int>(c.radius / 0.002) + 1;
  double best = BT_LARGE_FLOAT;
  for (int a = 0; a < angles; ++a) {
    const double phi = 2 * std::numbers::pi * a / angles;
    btVector3 x(0, 0, 0);
    // the side
    for (int k = 0; k <= heights; ++k) {
      x[i] = c.radius * std::cos(phi), x[j] = c.radius * std::sin(phi);
      x[u] = c.half_height * (2.0 * k / heights - 1);
      best = std::min(best, (p - x).length());
    }
    // the caps
    for (int k = 0; k <= radii; ++k) {
      const double r = c.radius * k / radii;
      x[i] = r * std::cos(phi), x[j] = r * std::sin(phi);
      for (double s : {-1.0, 1.0}) {
        x[u] = s * c.half_height;
        best = std::min(best, (p - x).length());
      }
    }
  }
  return best;
}

TEST(CylinderDistance, CylinderOfEachAxis) {
  const btTransform X = toBt(pose(Vector3d(0.1, 0.2, 0.3), 0.5, Vector3d(1, 1, 0)));
  for (int axis = 0; axis < 3; ++axis) {
    const auto shape = cylinderShape(axis, 0.1, 0.3);
    Cylinder c;
    ASSERT_TRUE(cylinderOf(*shape, X, &c));
    EXPECT_EQ(c.axis, axis);
    EXPECT_DOUBLE_EQ(c.radius, 0.1);
    EXPECT_DOUBLE_EQ(c.half_height, 0.3);
    EXPECT_EQ(c.X.getOrigin(), X.getOrigin());
  }
  const btBoxShape box(btVector3(0.1, 0.1, 0.3));
  Cylinder c;
  EXPECT_FALSE(cylinderOf(box, X, &c));
}

// Points inside and outside, near the side, the caps and the rims: the signed distance in the
// meridian plane; the nearest point on the surface, |sd| away along the normal; and no sampled
// surface point nearer.
TEST(CylinderDistance, PointCylinder) {
  Rng rng(111);
  double worst = 0, worst_sampled = -1;
  for (int i = 0; i < 3000; ++i) {
    Cylinder c;
    c.axis = i % 3;
    c.radius = rng.uniform(0.03, 0.3);
    c.half_height = rng.uniform(0.03, 0.4);
    btVector3 p = toBt(rng.inBox(Vector3d::Constant(c.radius + 0.1)));
    p[c.axis] = rng.uniform(-c.half_height - 0.1, c.half_height + 0.1);
    btVector3 q, n;
    const double sd = pointCylinder(c, p, &q, &n);
    const double expected = meridianSd(c, p);
    worst = std::max({worst, std::abs(sd - expected), std::abs(meridianSd(c, q)),
                      (p - q - n * sd).length(), std::abs(n.length() - 1)});
    // on the surface, nothing nearer than |sd| (sampled every 2 mm, so up to 1.5 mm farther)
    if (i < 60) {
      const double sampled = sampledSurfaceDistance(c, p);
      worst_sampled = std::max(worst_sampled, std::abs(sd) - sampled);
      EXPECT_LT(sampled, std::abs(sd) + 1.5e-3);
    }
  }
  EXPECT_LT(worst, kCylinderTol);
  EXPECT_LT(worst_sampled, kCylinderTol);
}

// The least signed distance over the segment a + s d, s in [0, 1] (cylinder frame): the best of
// 2001 samples, refined by golden-section search (the signed distance of a convex set is convex
// along a line) on the two intervals beside it.
double segmentMinimum(const Cylinder& c, const btVector3& a, const btVector3& d) {
  auto sd = [&](double s) { return meridianSd(c, a + d * s); };
  const int n = 2000;
  int best = 0;
  for (int k = 1; k <= n; ++k) {
    if (sd(double(k) / n) < sd(double(best) / n)) best = k;
  }
  double lo = std::max(best - 1, 0) / double(n), hi = std::min(best + 1, n) / double(n);
  const double g = (std::sqrt(5.0) - 1) / 2;
  for (int k = 0; k < 200; ++k) {
    const double m1 = hi - g * (hi - lo), m2 = lo + g * (hi - lo);
    (sd(m1) < sd(m2) ? hi : lo) = sd(m1) < sd(m2) ? m2 : m1;
  }
  return std::min({sd(0.5 * (lo + hi)), sd(0), sd(1)});
}

// Random segments about cylinders at random poses: apart, the least distance over the segment,
// with a on the segment, b on the surface and a - b = distance n; overlapping, nothing unless
// asked, and then the signed distance of the deepest point.
TEST(CylinderDistance, SegmentCylinder) {
  Rng rng(112);
  double worst = 0;
  int apart = 0, overlapping = 0;
  for (int i = 0; i < 1500; ++i) {
    const int axis = i % 3;
    const double R = rng.uniform(0.03, 0.3), H = rng.uniform(0.03, 0.4);
    const auto shape = cylinderShape(axis, R, H);
    const Isometry3d X_W_C = rng.pose(1.0);
    Cylinder c;
    ASSERT_TRUE(cylinderOf(*shape, toBt(X_W_C), &c));
    const Vector3d mid = rng.inBox(Vector3d::Constant(std::max(R, H) + 0.2));
    const Vector3d a_C = mid - rng.uniform(0, 0.3) * rng.unit();
    const Vector3d b_C = i % 10 == 0 ? a_C : Vector3d(mid + rng.uniform(0, 0.3) * rng.unit());
    const btVector3 a_W = toBt(X_W_C * a_C), b_W = toBt(X_W_C * b_C);
    const double expected = segmentMinimum(c, toBt(a_C), toBt(b_C - a_C));
    const CoreDistance only_apart = segmentCylinder(c, a_W, b_W, false);
    const CoreDistance any = segmentCylinder(c, a_W, b_W, true);
    ASSERT_TRUE(any.valid);
    if (expected > 1e-9) {
      ++apart;
      ASSERT_TRUE(only_apart.valid);
    } else if (expected < -1e-9) {
      ++overlapping;
      EXPECT_FALSE(only_apart.valid);
    }
    // a on the segment and at that distance, b on the surface, a - b = distance n
    const btVector3 a = c.X.invXform(any.a), b = c.X.invXform(any.b);
    worst = std::max({worst, std::abs(any.distance - expected),
                      (toEigen(a) - closestOnSegment(toEigen(a), a_C, b_C)).norm(),
                      std::abs(meridianSd(c, a) - any.distance), std::abs(meridianSd(c, b)),
                      (any.a - any.b - any.n * any.distance).length(),
                      std::abs(any.n.length() - 1)});
  }
  EXPECT_GT(apart, 500);
  EXPECT_GT(overlapping, 100);
  EXPECT_LT(worst, kCylinderTol);
}

}  // namespace
}  // namespace glissade
