#include "glissade/geometry/enclosing_capsule.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include <Eigen/Eigenvalues>

namespace glissade {

CapsuleModel enclosingCapsule(const std::vector<Eigen::Vector3d>& points, double margin) {
  Eigen::Vector3d centre = Eigen::Vector3d::Zero();
  for (const Eigen::Vector3d& p : points) centre += p;
  centre /= static_cast<double>(points.size());
  Eigen::Matrix3d scatter = Eigen::Matrix3d::Zero();
  for (const Eigen::Vector3d& p : points) scatter += (p - centre) * (p - centre).transpose();
  // the eigenvector of the largest eigenvalue (Eigen sorts them increasing)
  const Eigen::Vector3d axis =
      Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d>(scatter).eigenvectors().col(2).normalized();

  double radius = 0.0;
  for (const Eigen::Vector3d& p : points) {
    const Eigen::Vector3d d = p - centre;
    radius = std::max(radius, (d - d.dot(axis) * axis).norm());
  }
  // a hair more than the farthest point, so that it is inside despite rounding
  radius = radius * (1.0 + 1e-12) + 1e-12;
  double t_hi = -std::numeric_limits<double>::infinity();
  double t_lo = std::numeric_limits<double>::infinity();
  for (const Eigen::Vector3d& p : points) {
    const Eigen::Vector3d d = p - centre;
    const double t = d.dot(axis);
    const double r = (d - t * axis).norm();
    const double reach = std::sqrt(std::max(0.0, radius * radius - r * r));
    t_hi = std::max(t_hi, t - reach);
    t_lo = std::min(t_lo, t + reach);
  }
  // the segment [t_lo, t_hi]; when t_lo > t_hi every point is within `radius` of any axial
  // coordinate between them: a sphere at their middle
  if (t_lo > t_hi) t_lo = t_hi = 0.5 * (t_lo + t_hi);
  CapsuleModel capsule;
  capsule.p_L_a = centre + t_lo * axis;
  capsule.p_L_b = centre + t_hi * axis;
  capsule.radius = radius + margin;
  return capsule;
}

}  // namespace glissade
