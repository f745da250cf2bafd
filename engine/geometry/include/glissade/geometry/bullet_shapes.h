// Conversions between Eigen and Bullet, and the Bullet shape of an obstacle (engine-internal).
#pragma once

#include <memory>

#include <BulletCollision/CollisionShapes/btConvexShape.h>
#include <LinearMath/btTransform.h>

#include "glissade/geometry/obstacle.h"

namespace glissade {

inline btVector3 toBt(const Eigen::Vector3d& v) { return btVector3(v.x(), v.y(), v.z()); }
inline Eigen::Vector3d toEigen(const btVector3& v) { return Eigen::Vector3d(v.x(), v.y(), v.z()); }

inline btQuaternion toBt(const Eigen::Quaterniond& q) {
  return btQuaternion(q.x(), q.y(), q.z(), q.w());
}

inline btTransform toBt(const Eigen::Isometry3d& X) {
  const Eigen::Matrix3d& R = X.linear();
  const btMatrix3x3 basis(R(0, 0), R(0, 1), R(0, 2), R(1, 0), R(1, 1), R(1, 2), R(2, 0),
                          R(2, 1), R(2, 2));
  return btTransform(basis, toBt(X.translation()));
}

inline Eigen::Isometry3d toEigen(const btTransform& X) {
  Eigen::Isometry3d out = Eigen::Isometry3d::Identity();
  const btMatrix3x3& B = X.getBasis();
  for (int i = 0; i < 3; ++i) {
    for (int j = 0; j < 3; ++j) out.linear()(i, j) = B[i][j];
  }
  out.translation() = toEigen(X.getOrigin());
  return out;
}

// A Bullet shape with exactly the geometry of the obstacle: no margin is added or removed
// (box, cylinder and hull margins are zero, or the hull's stated margin; sphere and capsule
// radii are Bullet's margins and stay).
std::unique_ptr<btConvexShape> makeObstacleShape(const ObstacleModel& o);

}  // namespace glissade
