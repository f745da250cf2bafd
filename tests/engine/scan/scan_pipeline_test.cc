// The scan pipeline on real scans: placement, crop, outliers, small pieces, clouds, enclosure.
#include "glissade/scan/scan_pipeline.h"

#include <cmath>
#include <fstream>
#include <string>
#include <vector>

#include <Eigen/Geometry>
#include <gtest/gtest.h>

#include "cgal_data.h"
#include "enclosure_check.h"
#include "glissade/io/input_error.h"
#include "glissade/io/mesh_file.h"
#include "glissade/scan/point_cloud.h"

namespace glissade {
namespace {

using Eigen::Vector3d;

// The placement written out independently: up axis y onto z is +90 degrees about x, then
// rotations about fixed x, y and z, then the translation.
Vector3d placed(const ScanRecipe& r, const Vector3d& p) {
  const Eigen::Matrix3d up = r.up == 'y' ? Eigen::Matrix3d{{1, 0, 0}, {0, 0, -1}, {0, 1, 0}}
                                         : Eigen::Matrix3d::Identity();
  auto rot = [](int axis, double a) {
    Eigen::Matrix3d m = Eigen::Matrix3d::Identity();
    const int i = (axis + 1) % 3, j = (axis + 2) % 3;
    m(i, i) = std::cos(a), m(i, j) = -std::sin(a), m(j, i) = std::sin(a), m(j, j) = std::cos(a);
    return m;
  };
  return rot(2, r.rpy.z()) * rot(1, r.rpy.y()) * rot(0, r.rpy.x()) * up * (r.scale * p) + r.p_B;
}

// Every point inside some part grown by its margin (the independent support-function check).
int uncoveredPoints(const std::vector<ConvexPart>& parts, const std::vector<Vector3d>& points) {
  std::vector<SupportCheck> checks;
  for (const ConvexPart& part : parts) checks.emplace_back(part);
  int uncovered = 0;
  for (const Vector3d& p : points) uncovered += someCovers(checks, p, 1e-9) ? 0 : 1;
  return uncovered;
}

TEST(ScanPipelineTest, AKittenCloudPlacedOnTheTableIsEnclosed) {
  ScanRecipe recipe;
  recipe.input = testing::cgalDataFile("data/points_3/kitten.xyz");
  recipe.scale = 1.5;
  recipe.up = 'y';
  recipe.rpy = Vector3d(0.1, -0.2, 0.7);
  recipe.p_B = Vector3d(0.5, -0.1, 0.3);
  std::vector<double> fractions;
  const ScanResult scan = runScanPipeline(recipe, [&](double f, const char*) { fractions.push_back(f); });
  const ScanReport& r = scan.report;
  EXPECT_TRUE(r.point_cloud);
  EXPECT_EQ(r.input_points, 5210);
  EXPECT_EQ(r.input_faces, 0);
  EXPECT_LE(r.outliers_dropped, 52);  // a clean scan keeps 99 % of its points
  EXPECT_EQ(r.cleaned_points, r.input_points - r.outliers_dropped);
  EXPECT_GT(r.cleaned_faces, r.cleaned_points);
  ASSERT_FALSE(scan.parts.empty());
  // HACD's parts, then split where a hull held space 10 cm from every point (the kitten's
  // inside, as a room's air: a cloud does not tell them apart)
  EXPECT_LE(static_cast<int>(scan.parts.size()), recipe.part_budget);
  EXPECT_EQ(r.decomposition.free_space_parts, 0);
  for (const ConvexPart& part : scan.parts) {
    EXPECT_LE(static_cast<int>(part.points.size()), recipe.decomposition.max_hull_vertices);
  }
  ASSERT_FALSE(fractions.empty());
  EXPECT_TRUE(std::is_sorted(fractions.begin(), fractions.end()));
  EXPECT_EQ(fractions.back(), 1.0);

  // the cleaned points are the input's points placed in the base frame, computed here anew
  const std::vector<Vector3d> input = readPointCloudFile(recipe.input);
  std::vector<Vector3d> expected;
  for (const Vector3d& p : input) expected.push_back(placed(recipe, p));
  int matched = 0;
  for (const Vector3d& v : scan.cleaned.vertices) {
    for (const Vector3d& e : expected) {
      if ((v - e).norm() < 1e-12) {
        ++matched;
        break;
      }
    }
  }
  EXPECT_EQ(matched, r.cleaned_points);
  EXPECT_EQ(uncoveredPoints(scan.parts, scan.cleaned.vertices), 0);
  // and the check can fail: the input as it was, unplaced, is elsewhere
  EXPECT_GT(uncoveredPoints(scan.parts, input), 0);
}

TEST(ScanPipelineTest, CropKeepsTheWorkspaceBoxOnly) {
  ScanRecipe recipe;
  recipe.input = testing::cgalDataFile("data/points_3/hippo1.ply");
  const std::vector<Vector3d> input = readPointCloudFile(recipe.input);
  Eigen::AlignedBox3d box;
  for (const Vector3d& p : input) box.extend(p);
  recipe.crop = true;
  recipe.crop_B = Eigen::AlignedBox3d(box.min(), Vector3d(box.center().x(), box.max().y(), box.max().z()));
  int inside = 0;
  for (const Vector3d& p : input) inside += recipe.crop_B.contains(p) ? 1 : 0;
  const ScanResult scan = runScanPipeline(recipe);
  EXPECT_EQ(scan.report.cropped_points, static_cast<int>(input.size()) - inside);
  for (const Vector3d& v : scan.cleaned.vertices) EXPECT_TRUE(recipe.crop_B.contains(v));
  EXPECT_EQ(uncoveredPoints(scan.parts, scan.cleaned.vertices), 0);

  // a box beside the scan leaves nothing: an error that says so
  recipe.crop_B = Eigen::AlignedBox3d(box.max() + Vector3d::Constant(1), box.max() + Vector3d::Constant(2));
  try {
    runScanPipeline(recipe);
    FAIL() << "no error for an empty crop";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("crop"), std::string::npos) << e.what();
  }
}

TEST(ScanPipelineTest, AMeshLosesItsStrayPiecesOnlyAndStaysEnclosed) {
  // a real mesh with a small stray triangle far off (scanner noise) and a spike vertex
  const std::string original = testing::cgalDataFile("data/meshes/elephant.off");
  TriangleSoup mesh = readMeshFile(original);
  const int faces = static_cast<int>(mesh.triangles.size());
  Eigen::AlignedBox3d box;
  for (const Vector3d& v : mesh.vertices) box.extend(v);
  const Vector3d far = box.max() + box.diagonal();
  const int base = static_cast<int>(mesh.vertices.size());
  mesh.vertices.push_back(far);
  mesh.vertices.push_back(far + Vector3d(0.01, 0, 0));
  mesh.vertices.push_back(far + Vector3d(0, 0.01, 0));
  mesh.triangles.push_back({base, base + 1, base + 2});
  const std::string noisy = ::testing::TempDir() + "/noisy_elephant.obj";
  writeObjFile(noisy, mesh);

  ScanRecipe recipe;
  recipe.input = noisy;
  const ScanResult scan = runScanPipeline(recipe);
  const ScanReport& r = scan.report;
  EXPECT_FALSE(r.point_cloud);
  EXPECT_EQ(r.input_faces, faces + 1);
  // the stray triangle goes as a small piece, and nothing of it is enclosed; no real vertex goes
  EXPECT_EQ(r.small_pieces_dropped, 1);
  EXPECT_EQ(r.outliers_dropped, 0);
  // what the parts enclose: the mesh's vertices and the samples on its large triangles
  EXPECT_GT(r.surface_samples, 0);
  EXPECT_EQ(r.cleaned_points, r.input_points - 3 + r.surface_samples);
  for (const Vector3d& v : scan.cleaned.vertices) EXPECT_GT((v - far).norm(), 0.5 * box.diagonal().norm());
  EXPECT_EQ(r.cleaned_faces, faces);
  EXPECT_EQ(uncoveredPoints(scan.parts, scan.cleaned.vertices), 0);
}

TEST(ScanPipelineTest, BadRecipesAreRejectedBeforeAnyWork) {
  auto message = [](const ScanRecipe& r) {
    try {
      runScanPipeline(r);
    } catch (const InputError& e) {
      return std::string(e.what());
    }
    return std::string("no error");
  };
  ScanRecipe r;
  r.input = "/nonexistent/scan.off";
  EXPECT_NE(message(r).find("/nonexistent/scan.off"), std::string::npos);
  r.scale = 0.0;
  EXPECT_NE(message(r).find("scale"), std::string::npos);
  r.scale = 1.0;
  r.decomposition.max_parts = 0;
  EXPECT_NE(message(r).find("parts"), std::string::npos);
  r.decomposition.max_parts = 8;
  r.outliers.sigmas = -1;
  EXPECT_NE(message(r).find("sigmas"), std::string::npos);
  r.outliers.sigmas = 3;
  r.up = 'x';
  EXPECT_NE(message(r).find("up"), std::string::npos);
}

}  // namespace
}  // namespace glissade
