#include "glissade/scan/obstacle_limits.h"

#include <algorithm>

#include <Eigen/Eigenvalues>

namespace glissade {

bool hullSpansVolume(const std::vector<Eigen::Vector3d>& points) {
  if (static_cast<int>(points.size()) < kLeastHullPoints) return false;
  // centred, the points have rank 3
  Eigen::Vector3d mean = Eigen::Vector3d::Zero();
  for (const auto& p : points) mean += p / static_cast<double>(points.size());
  Eigen::Matrix3d scatter = Eigen::Matrix3d::Zero();
  for (const auto& p : points) scatter += (p - mean) * (p - mean).transpose();
  const Eigen::Vector3d spread = Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d>(scatter).eigenvalues();
  return spread[0] > kLeastHullSpread * std::max(1e-12, spread[2]);
}

}  // namespace glissade
