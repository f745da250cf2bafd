#include "glissade/io/weld_vertices.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>
#include <unordered_map>
#include <vector>

#include <Eigen/Geometry>

namespace glissade {
namespace {

// 21 bits per cell coordinate: a tolerance of 1e-6 of the diagonal gives at most 1e6 + 1 cells
// along an axis, below 2^21
constexpr std::int64_t kCellBits = 21;
constexpr std::int64_t kCellMask = (std::int64_t{1} << kCellBits) - 1;

std::uint64_t cellKey(std::int64_t x, std::int64_t y, std::int64_t z) {
  return (static_cast<std::uint64_t>(x & kCellMask) << (2 * kCellBits)) |
         (static_cast<std::uint64_t>(y & kCellMask) << kCellBits) |
         static_cast<std::uint64_t>(z & kCellMask);
}

}  // namespace

TriangleSoup weldVertices(const TriangleSoup& mesh, double relative_tolerance, int* welded) {
  if (welded != nullptr) *welded = 0;
  if (mesh.vertices.empty()) return mesh;
  Eigen::AlignedBox3d box;
  for (const Eigen::Vector3d& v : mesh.vertices) box.extend(v);
  const double diagonal = box.diagonal().norm();
  // the cell is at least the tolerance, and coarse enough for the key's 21 bits per axis
  const double tolerance = std::max(0.0, relative_tolerance) * diagonal;
  const double cell = std::max({tolerance, diagonal / static_cast<double>(kCellMask - 2),
                                std::numeric_limits<double>::min()});
  const double tolerance2 = tolerance * tolerance;

  // the kept vertices of every cell, as a list through `next_in_cell`
  std::unordered_map<std::uint64_t, int> first_in_cell;
  first_in_cell.reserve(mesh.vertices.size());
  std::vector<int> next_in_cell;
  next_in_cell.reserve(mesh.vertices.size());
  TriangleSoup out;
  out.vertices.reserve(mesh.vertices.size());
  std::vector<int> remap(mesh.vertices.size());
  for (std::size_t i = 0; i < mesh.vertices.size(); ++i) {
    const Eigen::Vector3d& p = mesh.vertices[i];
    const Eigen::Vector3d g = ((p - box.min()) / cell).array().floor();
    const std::int64_t gx = static_cast<std::int64_t>(g.x()), gy = static_cast<std::int64_t>(g.y()),
                       gz = static_cast<std::int64_t>(g.z());
    // the earliest kept vertex within the tolerance, in this cell or a neighbouring one
    int match = -1;
    for (std::int64_t dx = -1; dx <= 1; ++dx) {
      for (std::int64_t dy = -1; dy <= 1; ++dy) {
        for (std::int64_t dz = -1; dz <= 1; ++dz) {
          const auto it = first_in_cell.find(cellKey(gx + dx, gy + dy, gz + dz));
          if (it == first_in_cell.end()) continue;
          for (int k = it->second; k >= 0; k = next_in_cell[k]) {
            if ((out.vertices[k] - p).squaredNorm() <= tolerance2 && (match < 0 || k < match)) match = k;
          }
        }
      }
    }
    if (match >= 0) {
      remap[i] = match;
      continue;
    }
    // a new kept vertex, at the head of its cell's list
    const int index = static_cast<int>(out.vertices.size());
    out.vertices.push_back(p);
    auto [it, inserted] = first_in_cell.try_emplace(cellKey(gx, gy, gz), index);
    next_in_cell.push_back(inserted ? -1 : it->second);
    if (!inserted) it->second = index;
    remap[i] = index;
  }
  if (welded != nullptr) *welded = static_cast<int>(mesh.vertices.size() - out.vertices.size());

  // the triangles on the kept vertices, without those that collapsed
  out.triangles.reserve(mesh.triangles.size());
  for (const auto& t : mesh.triangles) {
    const std::array<int, 3> r{remap[t[0]], remap[t[1]], remap[t[2]]};
    if (r[0] != r[1] && r[1] != r[2] && r[2] != r[0]) out.triangles.push_back(r);
  }
  return out;
}

}  // namespace glissade
