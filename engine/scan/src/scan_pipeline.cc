#include "glissade/scan/scan_pipeline.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <numeric>
#include <unordered_set>

#include "glissade/io/input_error.h"
#include "glissade/io/mesh_file.h"
#include "glissade/io/triangle_soup.h"

namespace glissade {
namespace {

using Clock = std::chrono::steady_clock;

double secondsSince(Clock::time_point t0) {
  return std::chrono::duration<double>(Clock::now() - t0).count();
}

// Keeps the triangles whose three vertices are all marked in `keep_vertex`.
TriangleSoup keepTrianglesOf(const TriangleSoup& in, const std::vector<bool>& keep_vertex) {
  std::vector<bool> keep(in.triangles.size());
  for (std::size_t t = 0; t < in.triangles.size(); ++t) {
    const auto& tri = in.triangles[t];
    keep[t] = keep_vertex[tri[0]] && keep_vertex[tri[1]] && keep_vertex[tri[2]];
  }
  return keepTriangles(in, keep);
}

// Drops disconnected pieces (through shared vertices) smaller than `fraction` of the mesh.
TriangleSoup dropSmallPieces(const TriangleSoup& in, double fraction, int* dropped) {
  std::vector<int> parent(in.vertices.size());
  std::iota(parent.begin(), parent.end(), 0);
  auto find = [&parent](int i) {
    while (parent[i] != i) i = parent[i] = parent[parent[i]];
    return i;
  };
  for (const auto& t : in.triangles) {
    parent[find(t[1])] = find(t[0]);
    parent[find(t[2])] = find(t[0]);
  }
  std::vector<int> size(in.vertices.size(), 0);
  for (const auto& t : in.triangles) ++size[find(t[0])];
  const double least = fraction * static_cast<double>(in.triangles.size());
  std::vector<bool> keep(in.triangles.size());
  *dropped = 0;
  std::vector<bool> counted(in.vertices.size(), false);
  for (std::size_t t = 0; t < in.triangles.size(); ++t) {
    const int root = find(in.triangles[t][0]);
    keep[t] = size[root] >= least;
    if (!keep[t] && !counted[root]) {
      counted[root] = true;
      ++*dropped;
    }
  }
  return keepTriangles(in, keep);
}

// Input coordinates to the robot's base frame B: scale, up axis onto z, turn, move.
void placeInBase(const ScanRecipe& r, std::vector<Eigen::Vector3d>* points) {
  const Eigen::Matrix3d R_up =
      r.up == 'y' ? Eigen::AngleAxisd(M_PI / 2, Eigen::Vector3d::UnitX()).toRotationMatrix()
                  : Eigen::Matrix3d::Identity();
  const Eigen::Matrix3d R_B_in = (Eigen::AngleAxisd(r.rpy.z(), Eigen::Vector3d::UnitZ()) *
                                  Eigen::AngleAxisd(r.rpy.y(), Eigen::Vector3d::UnitY()) *
                                  Eigen::AngleAxisd(r.rpy.x(), Eigen::Vector3d::UnitX()))
                                     .toRotationMatrix() *
                                 R_up;
  for (Eigen::Vector3d& v : *points) v = R_B_in * (r.scale * v) + r.p_B;
}

std::vector<bool> insideCrop(const ScanRecipe& r, const std::vector<Eigen::Vector3d>& points) {
  std::vector<bool> inside(points.size(), true);
  if (!r.crop) return inside;
  for (std::size_t i = 0; i < points.size(); ++i) inside[i] = r.crop_B.contains(points[i]);
  return inside;
}

bool isPlyPath(const std::string& path) {
  return path.size() > 4 && (path.substr(path.size() - 4) == ".ply" || path.substr(path.size() - 4) == ".PLY");
}

int countFalse(const std::vector<bool>& v) {
  return static_cast<int>(std::count(v.begin(), v.end(), false));
}

std::string formatted(const char* format, double value) {
  char text[64];
  std::snprintf(text, sizeof text, format, value);
  return text;
}

// At most about `most` of `points`, one per cell of a grid (the first point in each, in the
// cloud's order), the cell grown until few enough cells hold a point.
std::vector<Eigen::Vector3d> gridSample(const std::vector<Eigen::Vector3d>& points, int most) {
  if (static_cast<int>(points.size()) <= most) return points;
  Eigen::AlignedBox3d box;
  for (const Eigen::Vector3d& p : points) box.extend(p);
  // a surface of n points in cells of side h holds about area / h^2 of them: start from the
  // box's largest face, then grow the cell by 10 % until few enough are occupied
  const Eigen::Vector3d side = box.sizes();
  const double area = std::max({side.x() * side.y(), side.y() * side.z(), side.z() * side.x()});
  double cell = std::max({std::sqrt(area / most), 1e-6 * side.norm(), 1e-12});
  for (;;) {
    std::unordered_set<std::uint64_t> occupied;
    occupied.reserve(2 * static_cast<std::size_t>(most));
    std::vector<Eigen::Vector3d> sample;
    for (const Eigen::Vector3d& p : points) {
      const Eigen::Vector3d g = ((p - box.min()) / cell).array().floor();
      const std::uint64_t key = (static_cast<std::uint64_t>(g.x()) << 42) ^
                                (static_cast<std::uint64_t>(g.y()) << 21) ^ static_cast<std::uint64_t>(g.z());
      if (occupied.insert(key).second) sample.push_back(p);
      if (static_cast<int>(sample.size()) > most) break;
    }
    if (static_cast<int>(sample.size()) <= most) return sample;
    cell *= 1.1;
  }
}

// The bounding-box diagonal of `points` [m].
double diagonalOf(const std::vector<Eigen::Vector3d>& points, const std::vector<bool>& inside) {
  Eigen::AlignedBox3d box;
  for (std::size_t i = 0; i < points.size(); ++i) {
    if (inside[i]) box.extend(points[i]);
  }
  return box.isEmpty() ? 0.0 : box.diagonal().norm();
}

// Refuses a scan larger than recipe.max_size, naming its size and the scale that would fit it.
void checkSize(const ScanRecipe& recipe, double size) {
  if (size <= recipe.max_size) return;
  struct Unit {
    const char* flag;   // --units
    const char* scale;  // --scale
    double factor;
    const char* name;
  };
  std::string advice;
  for (const Unit& u : {Unit{"mm", "0.001", 0.001, "millimetres"}, Unit{"cm", "0.01", 0.01, "centimetres"}}) {
    if (size * u.factor <= recipe.max_size) {
      advice = std::string("; if the file is in ") + u.name + ", give --scale " + u.scale + " (--units " +
               u.flag + ", scale: " + u.scale + " in a scan recipe)";
      break;
    }
  }
  throw InputError(recipe.input, 0, "size",
                   formatted("%.4g m across", size) + " (the bounding box's diagonal at scale " +
                       formatted("%.6g", recipe.scale) + (recipe.crop ? ", cropped" : "") + ")",
                   "a scan at most " + formatted("%.4g", recipe.max_size) +
                       " m across (--max-size, max_size in a scan recipe), the size of a robot's "
                       "surroundings" +
                       advice);
}

// Refuses parts that do not hold to obstacle_limits.h or to the recipe's margin bound, naming
// the first such part, its margin and the options that would help.
void checkParts(const ScanRecipe& recipe, const std::vector<ConvexPart>& parts) {
  for (std::size_t i = 0; i < parts.size(); ++i) {
    const ConvexPart& part = parts[i];
    const std::string name = "part " + std::to_string(i + 1) + " of " + std::to_string(parts.size()) +
                             " (obstacle scan_" + std::to_string(i) + ")";
    if (!(part.margin <= recipe.max_margin) || !(part.margin <= kMostHullMargin)) {
      throw InputError(
          recipe.input, 0, name, formatted("margin %.4g m", part.margin),
          formatted("a margin within --max-margin %.4g m", recipe.max_margin) +
              " (max_margin in a scan recipe) once --part-budget " + std::to_string(recipe.part_budget) +
              " parts exist; a larger --part-budget or --max-vertices (" +
              std::to_string(recipe.decomposition.max_hull_vertices) + ") splits the scan finer, " +
              formatted("a larger --max-margin (at most %.2g m) accepts it", kMostHullMargin) +
              ", and a scan in other units needs --scale or --units");
    }
    if (!hullSpansVolume(part.points)) {
      throw InputError(recipe.input, 0, name, std::to_string(part.points.size()) + " points",
                       "a part of at least 4 points spanning a volume");
    }
  }
}

}  // namespace

void validateScanRecipe(const ScanRecipe& r) {
  auto fail = [](const std::string& field, double value, const std::string& expected) {
    throw InputError("scan: " + field + ": " + std::to_string(value) + ": expected " + expected);
  };
  if (r.input.empty()) throw InputError("scan: input: (missing): expected a mesh or point cloud file");
  if (!(r.scale >= kLeastScanScale && r.scale <= kMostScanScale)) fail("scale", r.scale, "a factor in [1e-6, 1e6] m per unit");
  if (r.up != 'z' && r.up != 'y') throw InputError(std::string("scan: up: ") + r.up + ": expected z or y");
  if (!r.rpy.allFinite() || !r.p_B.allFinite()) fail("rpy/translate", NAN, "finite numbers");
  if (r.crop && (!r.crop_B.min().allFinite() || !r.crop_B.max().allFinite() ||
                 (r.crop_B.min().array() >= r.crop_B.max().array()).any())) {
    fail("crop", NAN, "finite xmin ymin zmin below xmax ymax zmax");
  }
  if (!(r.min_piece >= 0.0 && r.min_piece < 1.0)) fail("min_piece", r.min_piece, "a fraction in [0, 1)");
  if (r.outliers.neighbours < 0 || r.outliers.neighbours > 1000) {
    fail("outlier neighbours", r.outliers.neighbours, "0 (off) to 1000");
  }
  if (!(r.outliers.sigmas > 0.0) || !std::isfinite(r.outliers.sigmas)) {
    fail("outlier sigmas", r.outliers.sigmas, "a number of standard deviations > 0");
  }
  const DecompositionOptions& d = r.decomposition;
  if (d.max_parts < 1 || d.max_parts > kMostScanParts) fail("parts", d.max_parts, "1 to 10000");
  if (d.max_hull_vertices < kLeastHullVertices || d.max_hull_vertices > kMostHullVertices) {
    fail("max_vertices", d.max_hull_vertices, "4 to 4096");
  }
  if (!(d.concavity > 0.0 && d.concavity <= 1.0)) fail("concavity", d.concavity, "a fraction in (0, 1]");
  if (d.decimate_to_triangles < kLeastDecimation || d.decimate_to_triangles > kMostDecimation) {
    fail("decimate", d.decimate_to_triangles, "100 to 10000000 triangles");
  }
  if (!(r.max_margin > 0.0 && r.max_margin <= kMostHullMargin)) {
    fail("max_margin", r.max_margin, "a margin in (0, 0.1] m (the most a scene's hull may have)");
  }
  if (r.part_budget < 1 || r.part_budget > kMostScanParts) fail("part_budget", r.part_budget, "1 to 10000 parts");
  if (!(r.max_size > 0.0 && r.max_size <= kMostScanSize)) fail("max_size", r.max_size, "a size in (0, 1000] m");
}

ScanResult runScanPipeline(const ScanRecipe& recipe, const ScanProgress& progress) {
  validateScanRecipe(recipe);
  auto tell = [&](double fraction, const char* stage) {
    if (progress) progress(fraction, stage);
  };
  ScanResult result;
  ScanReport& report = result.report;

  // read: a mesh, unless the file is a cloud (by its extension, or a PLY without faces)
  tell(0.0, "reading");
  Clock::time_point t0 = Clock::now();
  TriangleSoup mesh;
  std::vector<Eigen::Vector3d> cloud;
  report.point_cloud = isPointCloudPath(recipe.input);
  if (!report.point_cloud) {
    try {
      mesh = readMeshFile(recipe.input, /*allow_points_only=*/true);
      report.point_cloud = mesh.triangles.empty();
    } catch (const InputError&) {
      // assimp reads no PLY without faces: a PLY CGAL reads as points is a cloud
      if (!isPlyPath(recipe.input)) throw;
      cloud = readPointCloudFile(recipe.input);
      report.point_cloud = true;
    }
  }
  if (report.point_cloud && cloud.empty()) cloud = readPointCloudFile(recipe.input);
  report.input_points = static_cast<int>(report.point_cloud ? cloud.size() : mesh.vertices.size());
  report.input_faces = static_cast<int>(mesh.triangles.size());
  report.seconds_read = secondsSince(t0);

  // clean: into the base frame, the workspace box, outliers, small pieces
  tell(0.05, "cleaning");
  t0 = Clock::now();
  std::vector<Eigen::Vector3d>& points = report.point_cloud ? cloud : mesh.vertices;
  placeInBase(recipe, &points);
  // a scan in the wrong units is refused before any work on it
  const std::vector<bool> in_crop = insideCrop(recipe, points);
  report.size = diagonalOf(points, in_crop);
  checkSize(recipe, report.size);
  if (report.point_cloud) {
    const std::vector<bool>& inside = in_crop;
    report.cropped_points = countFalse(inside);
    std::vector<Eigen::Vector3d> kept;
    for (std::size_t i = 0; i < cloud.size(); ++i) {
      if (inside[i]) kept.push_back(cloud[i]);
    }
    const std::vector<bool> inlier = statisticalInliers(kept, recipe.outliers);
    report.outliers_dropped = countFalse(inlier);
    cloud.clear();
    for (std::size_t i = 0; i < kept.size(); ++i) {
      if (inlier[i]) cloud.push_back(kept[i]);
    }
  } else {
    const std::vector<bool>& inside = in_crop;
    report.cropped_points = countFalse(inside);
    mesh = keepTrianglesOf(mesh, inside);
    // a mesh's noise is its small disconnected pieces: the statistical test would also drop
    // the real vertices of sparsely sampled regions (217 of the bunny's), which must be enclosed
    mesh = dropSmallPieces(mesh, recipe.min_piece, &report.small_pieces_dropped);
  }
  if (points.empty() || (!report.point_cloud && mesh.triangles.empty())) {
    throw InputError(recipe.input, 0, recipe.crop ? "crop" : "file", "nothing left after clean-up",
                     recipe.crop ? "a crop box around the scan, in the robot's base frame [m]"
                                 : "a scan with more than outliers in it");
  }
  report.seconds_clean = secondsSince(t0);

  // a surface through a cloud (through a sample of a large one); the parts enclose every point
  // of it all the same. A flat cloud (a table top seen from one side) has no surface: its
  // parts are made by splitting its points alone
  if (report.point_cloud) {
    tell(0.1, "reconstructing");
    t0 = Clock::now();
    const std::vector<Eigen::Vector3d> sample = gridSample(cloud, kMostReconstructedPoints);
    report.reconstructed_points = static_cast<int>(sample.size());
    try {
      mesh = reconstructSurface(sample);
    } catch (const InputError&) {
      mesh = TriangleSoup{sample, {}};
    }
    report.seconds_reconstruct = secondsSince(t0);
  }
  // the parts cover no space farther than kFreeDistanceMargins margins from the scan's surface.
  // HACD measures concavity along the surface's normals: a cloud's are not oriented, and a
  // mesh's may point either way (a room drawn as a box, its normals outwards, is one solid to
  // HACD), so clusters of a room's seams, or the whole room, would span its air. A mesh's
  // surface is its triangles: the parts also enclose samples on the large ones (a CAD mesh has
  // no vertex inside a wall), at most kMostSurfaceSamples, which coarsens the check on a large
  // mesh of large triangles
  double free_distance = kFreeDistanceMargins * recipe.max_margin;
  std::vector<Eigen::Vector3d> mesh_points;
  if (!report.point_cloud) {
    double spacing = kSurfaceSampleSpacing * free_distance;
    std::size_t count = surfaceSampleCount(mesh, spacing);
    while (count > kMostSurfaceSamples) {
      spacing *= 1.05 * std::sqrt(static_cast<double>(count) / kMostSurfaceSamples);
      count = surfaceSampleCount(mesh, spacing);
    }
    free_distance = std::max(free_distance, spacing / kSurfaceSampleSpacing);
    mesh_points = mesh.vertices;
    const std::vector<Eigen::Vector3d> samples = surfaceSamples(mesh, spacing);
    mesh_points.insert(mesh_points.end(), samples.begin(), samples.end());
    report.surface_samples = static_cast<int>(samples.size());
  }
  const std::vector<Eigen::Vector3d>& enclosed = report.point_cloud ? cloud : mesh_points;
  report.cleaned_points = static_cast<int>(enclosed.size());
  report.cleaned_faces = static_cast<int>(mesh.triangles.size());

  // split into enclosing convex parts, each margin within the bound, thin parts as slabs
  DecompositionOptions options = recipe.decomposition;
  options.max_margin = recipe.max_margin;
  options.part_budget = std::max(recipe.part_budget, recipe.decomposition.max_parts);
  options.slab_thickness = recipe.max_margin;
  options.max_free_distance = free_distance;
  // a cloud's surface is a reconstruction, whose flat regions HACD clusters slowly; a mesh's
  // are left to HACD (apart, a scanned tabletop's top became slabs that covered 95 % of the
  // points 4 mm above it, where HACD's parts cover 14 %)
  options.planar_regions_apart = report.point_cloud;
  const double start = report.point_cloud ? 0.25 : 0.1;
  result.parts = decomposeConvex(mesh, enclosed, options, &report.decomposition,
                                 [&](double f) { tell(start + (1.0 - start) * f, "decomposing"); });
  checkParts(recipe, result.parts);
  for (const ConvexPart& part : result.parts) {
    report.output_faces += 2 * static_cast<int>(part.points.size()) - 4;  // triangulated polytope
    report.max_margin = std::max(report.max_margin, part.margin);
  }
  result.cleaned = std::move(mesh);
  tell(1.0, "done");
  return result;
}

}  // namespace glissade
