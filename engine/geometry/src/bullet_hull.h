// Bullet's convex hull of a point set, as plain vectors: the one place that walks
// btConvexHullComputer's edge structure.
#pragma once

#include <vector>

#include <Eigen/Core>

namespace glissade {

// A convex hull as Bullet computes it.
struct BulletHull {
  std::vector<int> input_index;            // the input point of each hull vertex
  std::vector<Eigen::Vector3d> rounded;    // each hull vertex as Bullet rounded it [m]
  std::vector<std::vector<int>> faces;     // vertex loops, counter-clockwise seen from outside
};

// Computes the hull of `points` (Bullet returns nothing for fewer than 3 points, and a polygon
// with two faces for a flat set).
BulletHull bulletHull(const std::vector<Eigen::Vector3d>& points);

}  // namespace glissade
