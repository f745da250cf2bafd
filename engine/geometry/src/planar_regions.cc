#include "planar_regions.h"

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <numeric>
#include <unordered_map>

namespace glissade {

PlanarRegions findPlanarRegions(const TriangleSoup& mesh, double max_distance, double max_angle) {
  const std::size_t n = mesh.triangles.size();
  std::vector<Eigen::Vector3d> normals(n);
  std::vector<double> areas(n);
  for (std::size_t t = 0; t < n; ++t) {
    const auto& tri = mesh.triangles[t];
    const Eigen::Vector3d& a = mesh.vertices[tri[0]];
    const Eigen::Vector3d twice = (mesh.vertices[tri[1]] - a).cross(mesh.vertices[tri[2]] - a);
    areas[t] = 0.5 * twice.norm();
    normals[t] = areas[t] > 0.0 ? Eigen::Vector3d(twice / twice.norm()) : Eigen::Vector3d::Zero();
  }
  // the triangles beside each edge
  auto edge = [](int a, int b) {
    return static_cast<std::uint64_t>(static_cast<std::uint32_t>(std::min(a, b))) << 32 |
           static_cast<std::uint32_t>(std::max(a, b));
  };
  std::unordered_map<std::uint64_t, std::vector<int>> beside;
  beside.reserve(2 * n);
  for (std::size_t t = 0; t < n; ++t) {
    const auto& tri = mesh.triangles[t];
    for (int k = 0; k < 3; ++k) beside[edge(tri[k], tri[(k + 1) % 3])].push_back(static_cast<int>(t));
  }
  // seeds: the largest triangles first (ties by index, so the regions do not depend on the sort)
  std::vector<int> seeds(n);
  std::iota(seeds.begin(), seeds.end(), 0);
  std::stable_sort(seeds.begin(), seeds.end(), [&](int a, int b) { return areas[a] > areas[b]; });
  const double least_cosine = std::cos(max_angle);

  PlanarRegions regions;
  regions.of_triangle.assign(n, -1);
  std::vector<int> stack;
  for (int seed : seeds) {
    if (regions.of_triangle[seed] >= 0) continue;
    const int r = static_cast<int>(regions.normals.size());
    const Eigen::Vector3d& normal = normals[seed];
    const double offset = normal.dot(mesh.vertices[mesh.triangles[seed][0]]);
    regions.normals.push_back(normal);
    regions.offsets.push_back(offset);
    regions.sizes.push_back(1);
    regions.of_triangle[seed] = r;
    if (areas[seed] <= 0.0) continue;
    stack.assign(1, seed);
    while (!stack.empty()) {
      const auto& tri = mesh.triangles[stack.back()];
      stack.pop_back();
      for (int k = 0; k < 3; ++k) {
        for (int u : beside[edge(tri[k], tri[(k + 1) % 3])]) {
          if (regions.of_triangle[u] >= 0 || areas[u] <= 0.0) continue;
          if (std::abs(normals[u].dot(normal)) < least_cosine) continue;
          const auto& next = mesh.triangles[u];
          if (!std::all_of(next.begin(), next.end(), [&](int v) {
                return std::abs(normal.dot(mesh.vertices[v]) - offset) <= max_distance;
              })) {
            continue;
          }
          regions.of_triangle[u] = r;
          ++regions.sizes[r];
          stack.push_back(u);
        }
      }
    }
  }
  return regions;
}

}  // namespace glissade
