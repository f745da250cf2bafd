// Obstacles of each shape, and poses, for the geometry tests' scenes.
#pragma once

#include <utility>
#include <vector>

#include <Eigen/Core>
#include <Eigen/Geometry>

#include "glissade/geometry/obstacle.h"

namespace glissade::testing {

// The pose at t, turned by `angle` [rad] about `axis` (any length).
inline Eigen::Isometry3d pose(const Eigen::Vector3d& t, double angle, const Eigen::Vector3d& axis) {
  Eigen::Isometry3d X = Eigen::Isometry3d::Identity();
  X.linear() = Eigen::AngleAxisd(angle, axis.normalized()).toRotationMatrix();
  X.translation() = t;
  return X;
}

// The box [-h, h] at X.
inline ObstacleModel boxObstacle(const Eigen::Vector3d& h,
                                 const Eigen::Isometry3d& X = Eigen::Isometry3d::Identity()) {
  ObstacleModel o;
  o.name = "box";
  o.shape = ObstacleShape::kBox;
  o.half_extents = h;
  o.X_W_O = X;
  return o;
}

// The sphere of radius R about X's origin.
inline ObstacleModel sphereObstacle(double R,
                                    const Eigen::Isometry3d& X = Eigen::Isometry3d::Identity()) {
  ObstacleModel o;
  o.name = "sphere";
  o.shape = ObstacleShape::kSphere;
  o.radius = R;
  o.X_W_O = X;
  return o;
}

// The cylinder of radius R about X's z axis, z in [-L/2, L/2].
inline ObstacleModel cylinderObstacle(double R, double L,
                                      const Eigen::Isometry3d& X = Eigen::Isometry3d::Identity()) {
  ObstacleModel o;
  o.name = "cylinder";
  o.shape = ObstacleShape::kCylinder;
  o.radius = R;
  o.length = L;
  o.X_W_O = X;
  return o;
}

// The capsule of radius R about X's z axis, its segment z in [-L/2, L/2].
inline ObstacleModel capsuleObstacle(double R, double L,
                                     const Eigen::Isometry3d& X = Eigen::Isometry3d::Identity()) {
  ObstacleModel o;
  o.name = "capsule";
  o.shape = ObstacleShape::kCapsule;
  o.radius = R;
  o.length = L;
  o.X_W_O = X;
  return o;
}

// The convex hull of `points` (frame O) grown by `margin`, at X.
inline ObstacleModel hullObstacle(std::vector<Eigen::Vector3d> points, double margin = 0,
                                  const Eigen::Isometry3d& X = Eigen::Isometry3d::Identity()) {
  ObstacleModel o;
  o.name = "hull";
  o.shape = ObstacleShape::kHull;
  o.points = std::move(points);
  o.margin = margin;
  o.X_W_O = X;
  return o;
}

}  // namespace glissade::testing
