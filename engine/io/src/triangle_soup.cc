#include "glissade/io/triangle_soup.h"

#include <algorithm>
#include <cmath>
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

namespace {

// Calls emit(point) for the samples of one triangle (see surfaceSamples), or, with kCount,
// emit(count) once per row with the number of that row's samples.
template <bool kCount, class Emit>
void sampleTriangle(const Eigen::Vector3d& a, const Eigen::Vector3d& b, const Eigen::Vector3d& c,
                    double step, Emit emit) {
  // p0 p1: the longest edge; apex: the corner opposite it
  const Eigen::Vector3d* corners[3] = {&a, &b, &c};
  int longest = 0;
  double length = -1.0;
  for (int k = 0; k < 3; ++k) {
    const double l = (*corners[(k + 1) % 3] - *corners[k]).norm();
    if (l > length) length = l, longest = k;
  }
  const Eigen::Vector3d& p0 = *corners[longest];
  const Eigen::Vector3d& p1 = *corners[(longest + 1) % 3];
  const Eigen::Vector3d& apex = *corners[(longest + 2) % 3];
  if (!(length > step)) return;  // within `step` of a corner everywhere (or not finite)
  const Eigen::Vector3d edge = p1 - p0;
  const Eigen::Vector3d foot = p0 + edge * (edge.dot(apex - p0) / (length * length));
  const double height = (apex - foot).norm();
  const int rows = std::max(1, static_cast<int>(std::ceil(height / step)));
  // row r at fraction t = r / rows of the way from the longest edge to the apex (the apex's own
  // row, r = rows, is the apex alone)
  for (int r = 0; r < rows; ++r) {
    const double t = static_cast<double>(r) / rows;
    const Eigen::Vector3d from = p0 + t * (apex - p0);
    const Eigen::Vector3d to = p1 + t * (apex - p1);
    const int segments = std::max(1, static_cast<int>(std::ceil((1.0 - t) * length / step)));
    if constexpr (kCount) {
      emit(static_cast<std::size_t>(r == 0 ? segments - 1 : segments + 1));
    } else {
      for (int i = 0; i <= segments; ++i) {
        if (r == 0 && (i == 0 || i == segments)) continue;  // p0 and p1
        const double u = static_cast<double>(i) / segments;
        emit(Eigen::Vector3d(from + u * (to - from)));
      }
    }
  }
}

}  // namespace

std::vector<Eigen::Vector3d> surfaceSamples(const TriangleSoup& mesh, double spacing) {
  std::vector<Eigen::Vector3d> samples;
  for (const std::array<int, 3>& t : mesh.triangles) {
    sampleTriangle<false>(mesh.vertices[t[0]], mesh.vertices[t[1]], mesh.vertices[t[2]],
                          0.8 * spacing, [&](const Eigen::Vector3d& p) { samples.push_back(p); });
  }
  return samples;
}

std::size_t surfaceSampleCount(const TriangleSoup& mesh, double spacing) {
  std::size_t count = 0;
  for (const std::array<int, 3>& t : mesh.triangles) {
    sampleTriangle<true>(mesh.vertices[t[0]], mesh.vertices[t[1]], mesh.vertices[t[2]],
                         0.8 * spacing, [&](std::size_t n) { count += n; });
  }
  return count;
}

}  // namespace glissade
