#include "bullet_hull.h"

#include <LinearMath/btConvexHullComputer.h>

namespace glissade {

BulletHull bulletHull(const std::vector<Eigen::Vector3d>& points) {
  BulletHull hull;
  if (points.empty()) return hull;
  btConvexHullComputer computer;
  computer.compute(points[0].data(), static_cast<int>(sizeof(Eigen::Vector3d)),
                   static_cast<int>(points.size()), 0.0, 0.0);
  for (int v = 0; v < computer.vertices.size(); ++v) {
    hull.input_index.push_back(computer.original_vertex_index[v]);
    hull.rounded.emplace_back(computer.vertices[v].x(), computer.vertices[v].y(),
                              computer.vertices[v].z());
  }
  for (int f = 0; f < computer.faces.size(); ++f) {
    // walk the face's edges
    std::vector<int> loop;
    const btConvexHullComputer::Edge* first = &computer.edges[computer.faces[f]];
    const btConvexHullComputer::Edge* e = first;
    do {
      loop.push_back(e->getSourceVertex());
      e = e->getNextEdgeOfFace();
    } while (e != first);
    hull.faces.push_back(std::move(loop));
  }
  return hull;
}

}  // namespace glissade
