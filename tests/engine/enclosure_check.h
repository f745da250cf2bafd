// An independent check of the convex decomposition's guarantee, shared by its tests: is a point
// inside some part's hull grown by its margin? Computed without the code under test.
#pragma once

#include <algorithm>
#include <cmath>
#include <utility>
#include <vector>

#include <Eigen/Core>

#include "glissade/geometry/convex_decomposition.h"

namespace glissade {

// An outer approximation of one part, computed without the code under test: the support
// function of its hull in the directions of its facets (found by brute force over vertex
// triples) and in 400 spread directions. A point p is accepted when u . p <= h(u) + margin for
// every such direction u and for the direction from p's nearest hull vertex.
struct SupportCheck {
  std::vector<Eigen::Vector3d> points;
  std::vector<Eigen::Vector3d> directions;
  std::vector<double> support;
  double margin = 0.0;

  double supportOf(const Eigen::Vector3d& u) const {
    double h = -1e300;
    for (const Eigen::Vector3d& v : points) h = std::max(h, u.dot(v));
    return h;
  }

  explicit SupportCheck(const ConvexPart& part) : points(part.points), margin(part.margin) {
    const int n = static_cast<int>(points.size());
    for (int i = 0; i < n; ++i) {
      for (int j = i + 1; j < n; ++j) {
        for (int k = j + 1; k < n; ++k) {
          Eigen::Vector3d normal = (points[j] - points[i]).cross(points[k] - points[i]);
          if (normal.norm() < 1e-12) continue;
          normal.normalize();
          double lo = 0.0, hi = 0.0;
          for (const Eigen::Vector3d& v : points) {
            lo = std::min(lo, normal.dot(v - points[i]));
            hi = std::max(hi, normal.dot(v - points[i]));
          }
          if (hi <= 1e-9) directions.push_back(normal);
          if (lo >= -1e-9) directions.push_back(-normal);
        }
      }
    }
    // a Fibonacci sphere of directions
    const double golden = M_PI * (3.0 - std::sqrt(5.0));
    for (int i = 0; i < 400; ++i) {
      const double z = 1.0 - 2.0 * (i + 0.5) / 400.0;
      const double r = std::sqrt(1.0 - z * z);
      directions.emplace_back(r * std::cos(golden * i), r * std::sin(golden * i), z);
    }
    for (const Eigen::Vector3d& u : directions) support.push_back(supportOf(u));
  }

  bool covers(const Eigen::Vector3d& p, double tolerance) const {
    for (std::size_t d = 0; d < directions.size(); ++d) {
      if (directions[d].dot(p) > support[d] + margin + tolerance) return false;
    }
    const Eigen::Vector3d* nearest = &points[0];
    for (const Eigen::Vector3d& v : points) {
      if ((p - v).norm() < (p - *nearest).norm()) nearest = &v;
    }
    const Eigen::Vector3d away = p - *nearest;
    if (away.norm() == 0.0) return true;
    const Eigen::Vector3d u = away.normalized();
    return u.dot(p) <= supportOf(u) + margin + tolerance;
  }
};

// Whether some part covers p, trying the parts with the nearest vertices first.
inline bool someCovers(const std::vector<SupportCheck>& checks, const Eigen::Vector3d& p, double tolerance) {
  std::vector<std::pair<double, int>> order;
  for (std::size_t c = 0; c < checks.size(); ++c) {
    double d = 1e300;
    for (const Eigen::Vector3d& v : checks[c].points) d = std::min(d, (p - v).squaredNorm());
    order.push_back({d, static_cast<int>(c)});
  }
  std::sort(order.begin(), order.end());
  for (const auto& [d, c] : order) {
    if (checks[c].covers(p, tolerance)) return true;
  }
  return false;
}

}  // namespace glissade
