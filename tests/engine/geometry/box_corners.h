// The corners of an axis-aligned box, shared by the geometry tests.
#pragma once

#include <vector>

#include <Eigen/Core>

namespace glissade::testing {

// The 8 corners of the box [-h, h].
inline std::vector<Eigen::Vector3d> boxCorners(const Eigen::Vector3d& h) {
  std::vector<Eigen::Vector3d> corners;
  for (int i = 0; i < 8; ++i) {
    corners.emplace_back(i & 1 ? h.x() : -h.x(), i & 2 ? h.y() : -h.y(), i & 4 ? h.z() : -h.z());
  }
  return corners;
}

}  // namespace glissade::testing
