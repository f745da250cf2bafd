// The triangle mesh every mesh reader returns and the scan pipeline and decomposition take.
#pragma once

#include <array>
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

}  // namespace glissade
