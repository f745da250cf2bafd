#include "glissade/geometry/enclosing_capsule.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numeric>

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

double capsuleVolume(const CapsuleModel& capsule) {
  const double r = capsule.radius;
  return M_PI * r * r * ((capsule.p_L_b - capsule.p_L_a).norm() + 4.0 / 3.0 * r);
}

namespace {

// A group of triangles and the capsule around their vertices.
struct TriangleGroup {
  std::vector<int> triangles;
  CapsuleModel capsule;
  double volume = 0.0;
  bool splittable = true;  // false once a cut was tried and did not pay
};

TriangleGroup enclosingGroup(const std::vector<Eigen::Vector3d>& vertices,
                             const std::vector<std::array<int, 3>>& triangles,
                             std::vector<int> members, std::vector<Eigen::Vector3d>* scratch) {
  TriangleGroup group;
  group.triangles = std::move(members);
  scratch->clear();
  for (int t : group.triangles) {
    for (int k = 0; k < 3; ++k) scratch->push_back(vertices[triangles[t][k]]);
  }
  group.capsule = enclosingCapsule(*scratch, 0.0);
  group.volume = capsuleVolume(group.capsule);
  return group;
}

}  // namespace

std::vector<CapsuleModel> enclosingCapsules(const std::vector<Eigen::Vector3d>& vertices,
                                            const std::vector<std::array<int, 3>>& triangles,
                                            int max_capsules) {
  std::vector<Eigen::Vector3d> scratch;
  std::vector<int> all(triangles.size());
  std::iota(all.begin(), all.end(), 0);
  std::vector<TriangleGroup> groups;
  groups.push_back(enclosingGroup(vertices, triangles, std::move(all), &scratch));
  while (static_cast<int>(groups.size()) < max_capsules) {
    // the largest group that may still be cut
    int largest = -1;
    for (int g = 0; g < static_cast<int>(groups.size()); ++g) {
      if (groups[g].splittable && groups[g].triangles.size() >= 2 &&
          (largest < 0 || groups[g].volume > groups[largest].volume)) {
        largest = g;
      }
    }
    if (largest < 0) break;
    TriangleGroup& group = groups[largest];
    // cut at the median centroid along the capsule's axis
    const Eigen::Vector3d axis = group.capsule.p_L_b - group.capsule.p_L_a;
    Eigen::Vector3d direction = axis.norm() > 1e-12 ? Eigen::Vector3d(axis.normalized())
                                                    : Eigen::Vector3d::UnitX();
    auto along = [&](int t) {
      const std::array<int, 3>& tri = triangles[t];
      return direction.dot(vertices[tri[0]] + vertices[tri[1]] + vertices[tri[2]]);
    };
    std::vector<int> members = group.triangles;
    const std::size_t half = members.size() / 2;
    std::nth_element(members.begin(), members.begin() + half, members.end(),
                     [&](int a, int b) { return along(a) < along(b); });
    TriangleGroup low = enclosingGroup(
        vertices, triangles, std::vector<int>(members.begin(), members.begin() + half), &scratch);
    TriangleGroup high = enclosingGroup(
        vertices, triangles, std::vector<int>(members.begin() + half, members.end()), &scratch);
    if (low.volume + high.volume > 0.95 * group.volume) {
      group.splittable = false;
      continue;
    }
    group = std::move(low);
    groups.push_back(std::move(high));
  }
  std::vector<CapsuleModel> capsules;
  for (const TriangleGroup& g : groups) capsules.push_back(g.capsule);
  return capsules;
}

}  // namespace glissade
