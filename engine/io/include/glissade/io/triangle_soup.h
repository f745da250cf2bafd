// The triangle mesh every mesh reader returns and the scan pipeline and decomposition take.
#pragma once

#include <array>
#include <cstddef>
#include <vector>

#include <Eigen/Core>

namespace glissade {

// A triangle mesh as a scanner or a mesh file gives it: shared vertices and index triples.
// It need not be closed, oriented nor manifold.
struct TriangleSoup {
  std::vector<Eigen::Vector3d> vertices;      // vertex positions [m]
  std::vector<std::array<int, 3>> triangles;  // three indices into `vertices` per triangle
};

// The triangles of `mesh` marked in `keep` (one flag per triangle), in their order, with only the
// vertices they use, in the order of first use.
TriangleSoup keepTriangles(const TriangleSoup& mesh, const std::vector<bool>& keep);

// Points on the triangles of `mesh` such that every point of every triangle lies within
// `spacing` [m] of one of them or of a vertex of its triangle: on each triangle, rows parallel
// to its longest edge, 0.8 spacing apart, each sampled every 0.8 spacing or closer (its corners
// left out: they are mesh vertices). A triangle no larger than that adds nothing, so a dense
// mesh gets few; a CAD mesh of large triangles gets about area / (0.8 spacing)^2. Degenerate
// triangles are sampled along their longest edge. In triangle order, deterministic.
std::vector<Eigen::Vector3d> surfaceSamples(const TriangleSoup& mesh, double spacing);

// How many points surfaceSamples(mesh, spacing) returns, without making them.
std::size_t surfaceSampleCount(const TriangleSoup& mesh, double spacing);

}  // namespace glissade
