// A virtual protection zone: a region in which chosen end-effector velocity components are
// forbidden (thesis 3.2.1, e.g. "keep the tool upright" forbids rotation about x and y).
#pragma once

#include <string>
#include <vector>

#include <Eigen/Core>
#include <Eigen/Geometry>

namespace glissade {

using Vector6d = Eigen::Matrix<double, 6, 1>;

// The region where a zone acts, in its frame Z at X_W_Z.
enum class ZoneRegion { kBox, kSphere };

// A protection zone. While the end effector is inside the region, every normal n (6-D,
// world-aligned, [linear; angular]) is a limitation: commands with n . v < 0 are refused.
// Forbidding a component outright takes both n and -n.
struct ProtectionZone {
  std::string name;
  ZoneRegion region = ZoneRegion::kBox;
  Eigen::Isometry3d X_W_Z = Eigen::Isometry3d::Identity();
  Eigen::Vector3d half_extents = Eigen::Vector3d::Zero();  // box [m]
  double radius = 0.0;                                     // sphere [m]
  std::vector<Vector6d> normals;

  // True if p_W lies inside the region.
  bool contains(const Eigen::Vector3d& p_W) const;
};

}  // namespace glissade
