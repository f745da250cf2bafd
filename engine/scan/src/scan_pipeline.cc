#include "glissade/scan/scan_pipeline.h"

#include <chrono>
#include <cmath>
#include <numeric>

#include "glissade/io/input_error.h"
#include "glissade/io/mesh_file.h"

namespace glissade {
namespace {

using Clock = std::chrono::steady_clock;

double secondsSince(Clock::time_point t0) {
  return std::chrono::duration<double>(Clock::now() - t0).count();
}

// Keeps the triangles marked in `keep_triangle`, and only the vertices they use.
TriangleSoup keepTriangles(const TriangleSoup& in, const std::vector<bool>& keep_triangle) {
  TriangleSoup out;
  std::vector<int> index(in.vertices.size(), -1);
  for (std::size_t t = 0; t < in.triangles.size(); ++t) {
    if (!keep_triangle[t]) continue;
    std::array<int, 3> tri;
    for (int k = 0; k < 3; ++k) {
      int& i = index[in.triangles[t][k]];
      if (i < 0) {
        i = static_cast<int>(out.vertices.size());
        out.vertices.push_back(in.vertices[in.triangles[t][k]]);
      }
      tri[k] = i;
    }
    out.triangles.push_back(tri);
  }
  return out;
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

}  // namespace

void validateScanRecipe(const ScanRecipe& r) {
  auto fail = [](const std::string& field, double value, const std::string& expected) {
    throw InputError("scan: " + field + ": " + std::to_string(value) + ": expected " + expected);
  };
  if (r.input.empty()) throw InputError("scan: input: (missing): expected a mesh or point cloud file");
  if (!(r.scale > 0.0) || !std::isfinite(r.scale)) fail("scale", r.scale, "a factor > 0");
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
  if (d.max_parts < 1 || d.max_parts > 10000) fail("parts", d.max_parts, "1 to 10000");
  if (d.max_hull_vertices < 4 || d.max_hull_vertices > 4096) fail("max_vertices", d.max_hull_vertices, "4 to 4096");
  if (!(d.concavity > 0.0 && d.concavity <= 1.0)) fail("concavity", d.concavity, "a fraction in (0, 1]");
  if (d.decimate_to_triangles < 100) fail("decimate", d.decimate_to_triangles, "at least 100 triangles");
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
  if (report.point_cloud) {
    const std::vector<bool> inside = insideCrop(recipe, cloud);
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
    const std::vector<bool> inside = insideCrop(recipe, mesh.vertices);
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

  // a surface through a cloud: its vertices are all the cloud's points, so that enclosing
  // them all is what the decomposition guarantees
  if (report.point_cloud) {
    tell(0.1, "reconstructing");
    t0 = Clock::now();
    mesh = reconstructSurface(cloud);
    report.seconds_reconstruct = secondsSince(t0);
  }
  report.cleaned_points = static_cast<int>(mesh.vertices.size());
  report.cleaned_faces = static_cast<int>(mesh.triangles.size());

  // split into enclosing convex parts
  const double start = report.point_cloud ? 0.25 : 0.1;
  result.parts = decomposeConvex(mesh, recipe.decomposition, &report.decomposition,
                                 [&](double f) { tell(start + (1.0 - start) * f, "decomposing"); });
  for (const ConvexPart& part : result.parts) {
    report.output_faces += 2 * static_cast<int>(part.points.size()) - 4;  // triangulated polytope
    report.max_margin = std::max(report.max_margin, part.margin);
  }
  result.cleaned = std::move(mesh);
  tell(1.0, "done");
  return result;
}

}  // namespace glissade
