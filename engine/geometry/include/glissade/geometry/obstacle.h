// A static (or scripted) convex obstacle in the world.
#pragma once

#include <string>
#include <vector>

#include <Eigen/Core>
#include <Eigen/Geometry>

namespace glissade {

// The convex shapes an obstacle can have. Cylinders and capsules lie along their z axis.
enum class ObstacleShape { kBox, kSphere, kCylinder, kCapsule, kHull };

// Returns "box", "sphere", "cylinder", "capsule" or "hull".
const char* toString(ObstacleShape shape);

// One convex obstacle, in its own frame O placed at X_W_O.
struct ObstacleModel {
  std::string name;
  ObstacleShape shape = ObstacleShape::kBox;
  Eigen::Vector3d half_extents = Eigen::Vector3d::Zero();  // box [m]
  double radius = 0.0;                                     // sphere, cylinder, capsule [m]
  double length = 0.0;  // cylinder height, or capsule segment length (without caps) [m]
  std::vector<Eigen::Vector3d> points;  // hull vertices in frame O [m]
  double margin = 0.0;  // hull only: a stated enlargement, kept exact as Bullet's margin [m]
  Eigen::Isometry3d X_W_O = Eigen::Isometry3d::Identity();
  bool is_protected = true;  // false: no limitation (users avoid it themselves); contacts count
};

}  // namespace glissade
