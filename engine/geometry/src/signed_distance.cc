#include "signed_distance.h"

#include <utility>

#include <BulletCollision/BroadphaseCollision/btBroadphaseProxy.h>
#include <BulletCollision/CollisionShapes/btCapsuleShape.h>
#include <BulletCollision/NarrowPhaseCollision/btGjkEpaPenetrationDepthSolver.h>
#include <BulletCollision/NarrowPhaseCollision/btGjkPairDetector.h>
#include <BulletCollision/NarrowPhaseCollision/btVoronoiSimplexSolver.h>

#include "cores.h"
#include "cylinder_distance.h"
#include "epa.h"
#include "gjk.h"
#include "penetration_probe.h"
#include "simplex.h"

// Why btGjkPairDetector + btGjkEpaPenetrationDepthSolver are not used alone: they are off by far
// more than 1e-6 (measured in tests/engine/geometry/signed_distance_test.cc):
// - its GJK stops early: btVoronoiSimplexSolver takes a tetrahedron with a triple product
//   under 1e-8 m^3 for degenerate and a support point within 1e-6 m of a vertex for a repeat,
//   so on hulls with coplanar vertices it ends on a wrong simplex (1e-5 m, 1e-3 in the normal);
// - its EPA works on the shapes grown by their margins (a sphere's or capsule's radius makes the
//   Minkowski difference curved) with at most 128 vertices: penetrations of a sphere in a
//   cylinder, of concentric spheres or deep in a many-sided hull are off by up to 5e-3 m;
// - after EPA it may flip the normal without moving the witness points (crossing capsules);
// - a cylinder offers only rim points as support points, so GJK creeps towards a point of its
//   side and stops with a normal off by 1e-5 when the distance is small.
// Every shape here is a core (its support mapping without margin: point, segment, box, hull,
// cylinder; cores.h) grown by a ball of its margin, and the signed distance of two such shapes
// is exactly that of their cores minus both margins, with the same normal. So the cores are
// measured:
// - apart: GJK with a robust closest-point sub-algorithm, to a relative duality gap of 1e-14
//   (gjk.h, simplex.h);
// - overlapping: EPA without a vertex limit (exact for polytopes: boxes, hulls, segments; epa.h);
// - where EPA cannot or need not be exact (the Minkowski difference is flat, as for crossing
//   segments, or curved): the maximum over n of the separated distance sd(A + t n, B) - t, by
//   Newton's method on the unit sphere (penetration_probe.h);
// - a point or segment against a cylinder in closed form (a point) or by a root search on the
//   slope of the convex distance along the segment, the cylinder's side being where GJK creeps
//   (cylinder_distance.h).
// Bullet's own result (GJK + EPA) seeds the penetration searches where EPA cannot finish them.

namespace glissade {
namespace {

// Keeps the single closest-point report of btGjkPairDetector.
struct ClosestResult : public btDiscreteCollisionDetectorInterface::Result {
  btVector3 normal_on_b{0, 0, 1};
  btVector3 point_on_b{0, 0, 0};
  btScalar depth = 0;
  bool has = false;

  void setShapeIdentifiersA(int, int) override {}
  void setShapeIdentifiersB(int, int) override {}
  void addContactPoint(const btVector3& normal, const btVector3& point, btScalar depth_in) override {
    normal_on_b = normal;
    point_on_b = point;
    depth = depth_in;
    has = true;
  }
};

// The core of a sphere (a point) or a capsule (a segment), in world coordinates.
bool pointOrSegment(const btConvexShape& shape, const btTransform& X, btVector3* a, btVector3* b) {
  if (shape.getShapeType() == SPHERE_SHAPE_PROXYTYPE) {
    *a = *b = X.getOrigin();
    return true;
  }
  if (shape.getShapeType() == CAPSULE_SHAPE_PROXYTYPE) {
    const auto& capsule = static_cast<const btCapsuleShape&>(shape);
    btVector3 half(0, 0, 0);
    half[capsule.getUpAxis()] = capsule.getHalfHeight();
    *a = X(-half);
    *b = X(half);
    return true;
  }
  return false;
}

// A point or segment core (A) against a cylinder core (B): the closed form, and the probes
// for a penetrating segment; `seed()` is a direction from B to A.
template <typename Seed>
CoreDistance againstCylinder(const Cores& cores, const btVector3& a, const btVector3& b,
                             const Cylinder& c, const Seed& seed) {
  const CoreDistance direct = segmentCylinder(c, a, b, true);
  // a point is exact in closed form, and so is a segment apart from the cylinder
  if (direct.distance > 0 || (a - b).length2() == 0) return direct;
  // a penetrating segment: its deepest point's depth is only a bound
  auto apart = [&](const btVector3& shift, const btVector3&) {
    return segmentCylinder(c, a + shift, b + shift, false);
  };
  const btVector3 axis = c.X.getBasis().getColumn(c.axis);
  const btVector3 guess = seed();
  const btVector3 guesses[5] = {direct.n, guess, -guess, axis, -axis};
  const CoreDistance deep = probePenetration(cores, apart, guesses, 5);
  return deep.valid ? deep : direct;
}

}  // namespace

ShapeDistance signedDistance(const btConvexShape& a, const btTransform& X_W_a,
                             const btConvexShape& b, const btTransform& X_W_b) {
  // Work about the midpoint of the two frames, as Bullet does, for the rounding.
  const btVector3 offset = (X_W_a.getOrigin() + X_W_b.getOrigin()) * 0.5;
  btTransform X_a = X_W_a, X_b = X_W_b;
  X_a.getOrigin() -= offset;
  X_b.getOrigin() -= offset;
  const Cores cores(a, X_a, b, X_b);

  // Bullet's GJK + EPA normal (from b to a), run only when a penetration search needs a seed.
  auto bullet = [&] {
    btVoronoiSimplexSolver simplex;
    btGjkEpaPenetrationDepthSolver epa_solver;
    btGjkPairDetector detector(&a, &b, &simplex, &epa_solver);
    btDiscreteCollisionDetectorInterface::ClosestPointInput input;
    input.m_transformA = X_a;
    input.m_transformB = X_b;
    input.m_maximumDistanceSquared = BT_LARGE_FLOAT;
    ClosestResult result;
    detector.getClosestPoints(input, result, nullptr);
    return result.has ? result.normal_on_b : cores.centreDifference();
  };

  CoreDistance core;
  btVector3 pa, pb;
  Cylinder cylinder;
  if (pointOrSegment(a, X_a, &pa, &pb) && cylinderOf(b, X_b, &cylinder)) {
    core = againstCylinder(cores, pa, pb, cylinder, bullet);
  } else if (pointOrSegment(b, X_b, &pa, &pb) && cylinderOf(a, X_a, &cylinder)) {
    const Cores swapped(b, X_b, a, X_a);  // the segment first, then swap the result back
    core = againstCylinder(swapped, pa, pb, cylinder, [&] { return -bullet(); });
    std::swap(core.a, core.b);
    core.n = -core.n;
  } else {
    Simplex last;
    core = gjk(cores, btVector3(0, 0, 0), cores.centreDifference(), &last);
    if (!core.valid || core.distance < 1e-6 * cores.size()) {
      // overlapping or nearly touching: EPA where the Minkowski difference has a volume; the
      // separated probes where it is flat, where EPA ran out of vertices, or near contact
      bool converged = false;
      CoreDistance deep;
      if (!core.valid && blowUp(cores, &last)) deep = epa(cores, last, &converged);
      if (!converged) {
        auto apart = [&](const btVector3& shift, const btVector3& n) {
          return gjk(cores, shift, n);
        };
        const btVector3 guess = bullet();
        const btVector3 guesses[5] = {deep.valid ? deep.n : btVector3(0, 0, 0), guess, -guess,
                                      core.valid ? core.n : btVector3(0, 0, 0),
                                      cores.centreDifference()};
        // (an unconverged EPA face only bounds the penetration; the probes find it)
        const CoreDistance probed = probePenetration(cores, apart, guesses, 5);
        if (probed.valid) deep = probed;
      }
      if (deep.valid) core = deep;
    }
  }

  ShapeDistance out;
  out.valid = core.valid;
  if (!out.valid) return out;
  out.distance = core.distance - a.getMargin() - b.getMargin();
  out.n_W_ba = core.n;
  out.p_W_b = core.b + core.n * b.getMargin() + offset;
  out.p_W_a = core.a - core.n * a.getMargin() + offset;
  return out;
}

}  // namespace glissade
