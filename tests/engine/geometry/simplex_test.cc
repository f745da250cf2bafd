// GJK's distance sub-algorithm (engine/geometry/src/simplex.h): the point of a segment, a
// triangle or a tetrahedron nearest the origin, certified by the optimality condition of a
// convex set's nearest point (x . (v - x) >= 0 at every vertex v) and compared with Ericson's
// closest point of a triangle, including the long thin triangles GJK builds on curved shapes.
#include "simplex.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "geometry/closed_forms.h"
#include "geometry/rng.h"
#include "glissade/geometry/bullet_shapes.h"

namespace glissade {
namespace {

using glissade::testing::closestOnTriangle;
using glissade::testing::Rng;

using Eigen::Vector3d;

// A simplex of the given points (as w; the points they come from are left zero).
Simplex simplexOf(std::initializer_list<Vector3d> points) {
  Simplex s;
  for (const Vector3d& p : points) s.v[s.n++].w = toBt(p);
  return s;
}

// How far x, nearest the origin among the hull of `vertices`, is from optimal: the largest
// |x|^2 - x . v, which is <= 0 at the nearest point.
double optimalityGap(const btVector3& x, std::initializer_list<btVector3> vertices) {
  double gap = -BT_LARGE_FLOAT;
  for (const btVector3& v : vertices) gap = std::max(gap, x.length2() - x.dot(v));
  return gap;
}

TEST(Simplex, SegmentWeightsHandCases) {
  double wp = -1, wq = -1;
  // the interior point
  btVector3 x = segmentWeights(btVector3(-1, 2, 0), btVector3(3, 2, 0), &wp, &wq);
  EXPECT_EQ(x, btVector3(0, 2, 0));
  EXPECT_DOUBLE_EQ(wp, 0.75);
  EXPECT_DOUBLE_EQ(wq, 0.25);
  // beyond either end
  x = segmentWeights(btVector3(1, 1, 0), btVector3(3, 1, 0), &wp, &wq);
  EXPECT_EQ(x, btVector3(1, 1, 0));
  EXPECT_EQ(wp, 1);
  EXPECT_EQ(wq, 0);
  x = segmentWeights(btVector3(3, 1, 0), btVector3(1, 1, 0), &wp, &wq);
  EXPECT_EQ(x, btVector3(1, 1, 0));
  EXPECT_EQ(wp, 0);
  EXPECT_EQ(wq, 1);
  // a point
  x = segmentWeights(btVector3(1, 2, 3), btVector3(1, 2, 3), &wp, &wq);
  EXPECT_EQ(x, btVector3(1, 2, 3));
  EXPECT_EQ(wp + wq, 1);
}

// Random triangles around the origin, well shaped and long and thin (the third vertex 1e-3 to
// 1e-7 off the line of the other two): the point is in the triangle and optimal, and it is
// Ericson's on the well-shaped ones.
TEST(Simplex, TriangleWeightsAreTheNearestPoint) {
  Rng rng(71);
  double worst_gap = 0, worst_inside = 0, worst_ericson = 0;
  for (int i = 0; i < 20000; ++i) {
    const bool thin = i % 2 == 1;
    const Vector3d a = rng.inBox(Vector3d::Constant(1));
    const Vector3d b = rng.inBox(Vector3d::Constant(1));
    const Vector3d c = thin ? Vector3d(a + std::pow(10.0, rng.uniform(-7, -3)) * rng.unit() +
                                       rng.uniform(0, 1) * (b - a))
                            : rng.inBox(Vector3d::Constant(1));
    const double scale = std::max({(b - a).norm(), (c - a).norm(), (c - b).norm()});
    double w[3] = {-1, -1, -1};
    const btVector3 x = triangleWeights(toBt(a), toBt(b), toBt(c), w);
    // in the triangle: weights of a convex combination that gives x
    EXPECT_GE(std::min({w[0], w[1], w[2]}), 0.0);
    EXPECT_NEAR(w[0] + w[1] + w[2], 1.0, 1e-12);
    const Vector3d combined = w[0] * a + w[1] * b + w[2] * c;
    worst_inside = std::max(worst_inside, (combined - toEigen(x)).norm() / scale);
    // optimal: no vertex nearer the origin along x
    worst_gap = std::max(worst_gap, optimalityGap(x, {toBt(a), toBt(b), toBt(c)}));
    if (!thin) {
      const Vector3d e = closestOnTriangle(Vector3d::Zero(), a, b, c);
      worst_ericson = std::max(worst_ericson, (e - toEigen(x)).norm());
    }
  }
  EXPECT_LT(worst_inside, 1e-12);
  EXPECT_LT(worst_gap, 1e-14);
  EXPECT_LT(worst_ericson, 1e-12);
}

TEST(Simplex, ReduceKeepsTheVerticesOfTheNearestFeature) {
  // the nearest point of the tetrahedron is on its face z = 1, its edge x = y = 1 and its
  // vertex (1, 1, 1) in turn
  struct Case {
    Simplex s;
    int n;
    Vector3d closest;
  };
  const Case cases[] = {
      {simplexOf({{-1, -1, 1}, {2, -1, 1}, {-1, 2, 1}, {0, 0, 3}}), 3, {0, 0, 1}},
      {simplexOf({{1, 1, -1}, {1, 1, 2}, {3, 1, 0}, {1, 3, 0}}), 2, {1, 1, 0}},
      {simplexOf({{1, 1, 1}, {3, 1, 1}, {1, 3, 1}, {1, 1, 3}}), 1, {1, 1, 1}},
      {simplexOf({{1, -1, 0}, {1, 1, 0}}), 2, {1, 0, 0}},
      {simplexOf({{2, 0, 0}}), 1, {2, 0, 0}},
  };
  for (const Case& c : cases) {
    Simplex s = c.s;
    ASSERT_TRUE(reduceSimplex(&s));
    EXPECT_EQ(s.n, c.n);
    EXPECT_LT((toEigen(s.closest) - c.closest).norm(), 1e-15);
    // the kept vertices and their weights give the point
    btVector3 combined(0, 0, 0);
    double sum = 0;
    for (int i = 0; i < s.n; ++i) {
      EXPECT_GT(s.weight[i], 0);
      combined += s.v[i].w * s.weight[i];
      sum += s.weight[i];
    }
    EXPECT_NEAR(sum, 1, 1e-15);
    EXPECT_LT((toEigen(combined) - c.closest).norm(), 1e-15);
  }
}

TEST(Simplex, ReduceReportsTheOriginInsideATetrahedron) {
  const Simplex inside = simplexOf({{-1, -1, -1}, {3, -1, -1}, {-1, 3, -1}, {-1, -1, 3}});
  Simplex s = inside;
  EXPECT_FALSE(reduceSimplex(&s));
  EXPECT_EQ(s.n, 4);
  for (int i = 0; i < 4; ++i) EXPECT_EQ(s.v[i].w, inside.v[i].w);
  // a flat tetrahedron through the origin has no inside: the origin is on its face
  Simplex flat = simplexOf({{-1, -1, 0}, {2, -1, 0}, {-1, 2, 0}, {0, 0, 0}});
  ASSERT_TRUE(reduceSimplex(&flat));
  EXPECT_LT(flat.closest.length(), 1e-15);
}

}  // namespace
}  // namespace glissade
