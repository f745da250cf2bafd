// The near-planar regions of a triangle mesh (a floor, a wall, a table top), for the convex
// decomposition: HACD is given each large one alone (convex_decomposition.cc).
#pragma once

#include <vector>

#include <Eigen/Core>

#include "glissade/io/triangle_soup.h"

namespace glissade {

// Regions of triangles joined across shared edges. Each is grown from a seed, the largest
// triangle not yet in a region, and holds only triangles whose normal is within max_angle of
// the seed's (either orientation) and whose vertices are within max_distance of the seed's
// plane. Every triangle is in exactly one region; a degenerate triangle (zero area) is a region
// of its own.
struct PlanarRegions {
  std::vector<int> of_triangle;          // each triangle's region, in [0, normals.size())
  std::vector<Eigen::Vector3d> normals;  // each region's plane: normals[r] . x = offsets[r]
  std::vector<double> offsets;           // [m]
  std::vector<int> sizes;                // triangles in each region
};

// `max_distance` [m], `max_angle` [rad].
PlanarRegions findPlanarRegions(const TriangleSoup& mesh, double max_distance, double max_angle);

}  // namespace glissade
