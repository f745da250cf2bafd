#include "signed_distance.h"

#include <BulletCollision/NarrowPhaseCollision/btGjkEpaPenetrationDepthSolver.h>
#include <BulletCollision/NarrowPhaseCollision/btGjkPairDetector.h>
#include <BulletCollision/NarrowPhaseCollision/btVoronoiSimplexSolver.h>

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

}  // namespace

ShapeDistance signedDistance(const btConvexShape& a, const btTransform& X_W_a,
                             const btConvexShape& b, const btTransform& X_W_b) {
  btVoronoiSimplexSolver simplex;
  btGjkEpaPenetrationDepthSolver epa;
  btGjkPairDetector gjk(&a, &b, &simplex, &epa);
  btDiscreteCollisionDetectorInterface::ClosestPointInput input;
  input.m_transformA = X_W_a;
  input.m_transformB = X_W_b;
  input.m_maximumDistanceSquared = BT_LARGE_FLOAT;
  ClosestResult result;
  gjk.getClosestPoints(input, result, nullptr);

  ShapeDistance out;
  out.valid = result.has;
  if (!result.has) return out;
  // Bullet reports the point on b, the normal on b (pointing to a) and the signed distance
  out.distance = result.depth;
  out.n_W_ba = result.normal_on_b;
  const btScalar len = out.n_W_ba.length();
  if (len > 0) out.n_W_ba /= len;
  out.p_W_b = result.point_on_b;
  out.p_W_a = result.point_on_b + out.n_W_ba * result.depth;
  return out;
}

}  // namespace glissade
