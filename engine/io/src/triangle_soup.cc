#include "glissade/io/triangle_soup.h"

#include <cstddef>

namespace glissade {

TriangleSoup keepTriangles(const TriangleSoup& mesh, const std::vector<bool>& keep) {
  TriangleSoup kept;
  std::vector<int> index(mesh.vertices.size(), -1);  // each vertex's index in `kept`
  for (std::size_t t = 0; t < mesh.triangles.size(); ++t) {
    if (!keep[t]) continue;
    std::array<int, 3> triangle{};
    for (int k = 0; k < 3; ++k) {
      const int v = mesh.triangles[t][k];
      if (index[v] < 0) {
        index[v] = static_cast<int>(kept.vertices.size());
        kept.vertices.push_back(mesh.vertices[v]);
      }
      triangle[k] = index[v];
    }
    kept.triangles.push_back(triangle);
  }
  return kept;
}

}  // namespace glissade
