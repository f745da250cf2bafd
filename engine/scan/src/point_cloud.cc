#include "glissade/scan/point_cloud.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <filesystem>
#include <fstream>

#include <CGAL/Advancing_front_surface_reconstruction.h>
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/IO/read_points.h>
#include <CGAL/Orthogonal_k_neighbor_search.h>
#include <CGAL/Search_traits_3.h>

#include "glissade/io/file_extension.h"
#include "glissade/io/input_error.h"
#include "glissade/io/ply_mesh.h"

namespace glissade {
namespace {

// Delaunay-based reconstruction needs exact predicates; inexact constructions are enough.
using Kernel = CGAL::Exact_predicates_inexact_constructions_kernel;
using Point = Kernel::Point_3;

std::vector<Point> toCgal(const std::vector<Eigen::Vector3d>& points) {
  std::vector<Point> out;
  out.reserve(points.size());
  for (const Eigen::Vector3d& p : points) out.emplace_back(p.x(), p.y(), p.z());
  return out;
}

}  // namespace

bool isPointCloudPath(const std::string& path) {
  const std::string ext = lowerExtension(path);
  return ext == ".xyz" || ext == ".pwn";
}

std::vector<Eigen::Vector3d> readPointCloudFile(const std::string& path) {
  const std::string ext = lowerExtension(path);
  if (ext != ".xyz" && ext != ".pwn" && ext != ".ply") {
    throw InputError(path, 0, "file", ext.empty() ? "(no extension)" : ext,
                     "a point cloud: .xyz, .pwn or .ply");
  }
  if (!std::ifstream(path)) throw InputError(path, 0, "file", path, "a readable point cloud");
  // PLY through glissade's own reader (ply_mesh.h: its vertices, any faces left aside), the
  // same whatever CGAL the system has; XYZ and PWN through CGAL
  if (ext == ".ply") {
    std::vector<Eigen::Vector3d> points = readPlyMesh(path, true).vertices;
    if (points.empty()) throw InputError(path, 0, "points", "none", "at least one point");
    return points;
  }
  std::vector<Point> read;
  if (!CGAL::IO::read_points(path, std::back_inserter(read))) {
    throw InputError(path, 0, "file", path,
                     "a point cloud CGAL can read (XYZ/PWN: \"x y z [nx ny nz]\" per line)");
  }
  if (read.empty()) throw InputError(path, 0, "points", "none", "at least one point");
  std::vector<Eigen::Vector3d> points;
  points.reserve(read.size());
  for (std::size_t i = 0; i < read.size(); ++i) {
    const Eigen::Vector3d p(read[i].x(), read[i].y(), read[i].z());
    if (!p.allFinite()) {
      throw InputError(path, 0, "point " + std::to_string(i + 1),
                       std::to_string(p.x()) + " " + std::to_string(p.y()) + " " +
                           std::to_string(p.z()),
                       "finite coordinates");
    }
    points.push_back(p);
  }
  return points;
}

std::vector<bool> statisticalInliers(const std::vector<Eigen::Vector3d>& points,
                                     const OutlierOptions& options) {
  std::vector<bool> keep(points.size(), true);
  const int k = options.neighbours;
  if (k <= 0 || points.size() <= static_cast<std::size_t>(k)) return keep;
  using Traits = CGAL::Search_traits_3<Kernel>;
  using Search = CGAL::Orthogonal_k_neighbor_search<Traits>;
  const std::vector<Point> cloud = toCgal(points);
  const Search::Tree tree(cloud.begin(), cloud.end());
  // the mean distance of every point to its k nearest others (the first found is itself)
  std::vector<double> mean_distance(points.size());
  for (std::size_t i = 0; i < cloud.size(); ++i) {
    const Search search(tree, cloud[i], static_cast<unsigned>(k + 1));
    double sum = 0.0;
    int found = 0;
    bool self_skipped = false;
    for (const auto& [point, squared] : search) {
      if (!self_skipped && squared == 0.0) {
        self_skipped = true;  // the query point itself (a duplicate counts once as itself)
        continue;
      }
      if (found == k) break;
      sum += std::sqrt(squared);
      ++found;
    }
    mean_distance[i] = found > 0 ? sum / found : 0.0;
  }
  double mean = 0.0;
  for (double d : mean_distance) mean += d;
  mean /= static_cast<double>(points.size());
  double variance = 0.0;
  for (double d : mean_distance) variance += (d - mean) * (d - mean);
  variance /= static_cast<double>(points.size() - 1);
  const double threshold = mean + options.sigmas * std::sqrt(variance);
  for (std::size_t i = 0; i < points.size(); ++i) keep[i] = mean_distance[i] <= threshold;
  return keep;
}

TriangleSoup reconstructSurface(const std::vector<Eigen::Vector3d>& points) {
  if (points.size() < 4) {
    throw InputError("point cloud: " + std::to_string(points.size()) +
                     " points: expected at least 4 to make a surface through");
  }
  const std::vector<Point> cloud = toCgal(points);
  std::vector<std::array<std::size_t, 3>> facets;
  CGAL::advancing_front_surface_reconstruction(cloud.begin(), cloud.end(),
                                               std::back_inserter(facets));
  if (facets.empty()) {
    throw InputError("point cloud: " + std::to_string(points.size()) +
                     " points: expected points around a volume (no surface could be made; are "
                     "they coplanar?)");
  }
  // facets in a canonical order: each turned to start at its smallest index (keeping its
  // orientation), then sorted. (The surface itself may still differ between runs in one
  // process: CGAL breaks ties between candidate facets by handle, that is by address. The scan
  // cache is what makes a cloud's obstacles the same from one load to the next.)
  for (auto& f : facets) std::rotate(f.begin(), std::min_element(f.begin(), f.end()), f.end());
  std::sort(facets.begin(), facets.end());
  TriangleSoup soup;
  soup.vertices = points;
  soup.triangles.reserve(facets.size());
  for (const auto& f : facets) {
    soup.triangles.push_back({static_cast<int>(f[0]), static_cast<int>(f[1]), static_cast<int>(f[2])});
  }
  return soup;
}

}  // namespace glissade
