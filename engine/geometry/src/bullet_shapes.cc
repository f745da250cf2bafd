#include "glissade/geometry/bullet_shapes.h"

#include <BulletCollision/CollisionShapes/btBoxShape.h>
#include <BulletCollision/CollisionShapes/btCapsuleShape.h>
#include <BulletCollision/CollisionShapes/btConvexHullShape.h>
#include <BulletCollision/CollisionShapes/btCylinderShape.h>
#include <BulletCollision/CollisionShapes/btSphereShape.h>

namespace glissade {

std::unique_ptr<btConvexShape> makeObstacleShape(const ObstacleModel& o) {
  switch (o.shape) {
    case ObstacleShape::kBox: {
      auto box = std::make_unique<btBoxShape>(toBt(o.half_extents));
      box->setMargin(0);  // btBoxShape keeps the full half extents when the margin changes
      return box;
    }
    case ObstacleShape::kSphere:
      return std::make_unique<btSphereShape>(o.radius);  // the radius is the margin
    case ObstacleShape::kCylinder: {
      auto cyl = std::make_unique<btCylinderShapeZ>(btVector3(o.radius, o.radius, 0.5 * o.length));
      cyl->setMargin(0);
      return cyl;
    }
    case ObstacleShape::kCapsule:
      return std::make_unique<btCapsuleShapeZ>(o.radius, o.length);  // the radius is the margin
    case ObstacleShape::kHull: {
      auto hull = std::make_unique<btConvexHullShape>();
      for (const auto& p : o.points) hull->addPoint(toBt(p), false);
      hull->recalcLocalAabb();
      hull->setMargin(o.margin);  // zero unless the scan pipeline states one
      return hull;
    }
  }
  return nullptr;
}

}  // namespace glissade
