// The scan pipeline on scans made the way the world makes them (generated here, not tidied): a
// binary STL triangle soup, a room-sized LiDAR cloud in metres, a flat table top seen from one
// side, a mesh in millimetres. Each is checked against an independent computation: every
// cleaned point inside some part's hull grown by its margin (support functions,
// enclosure_check.h), every margin within the bound, every part a volume the scene reader takes.
#include "glissade/scan/scan_pipeline.h"

#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "enclosure_check.h"
#include "engine/file_check.h"
#include "engine/io/mesh_fixtures.h"
#include "engine/scan/scan_fixtures.h"
#include "glissade/io/input_error.h"
#include "glissade/scan/obstacle_limits.h"
#include "glissade/scan/point_cloud.h"

namespace glissade {
namespace {

using Eigen::Vector3d;

// The points of `points` that no part covers (the independent support-function check)
int pointsOutsideParts(const std::vector<ConvexPart>& parts, const std::vector<Vector3d>& points) {
  std::vector<SupportCheck> checks;
  for (const ConvexPart& part : parts) checks.emplace_back(part);
  int outside = 0;
  for (const Vector3d& p : points) outside += someCovers(checks, p, 1e-9) ? 0 : 1;
  return outside;
}

// The thinnest width of a part's points along the normals of their triples, and their largest
// extent [m] (brute force: the width of a polytope is taken across one of its facets)
std::pair<double, double> widthAndExtent(const ConvexPart& part) {
  double width = 1e300, extent = 0.0;
  const auto& p = part.points;
  for (std::size_t i = 0; i < p.size(); ++i) {
    for (std::size_t j = i + 1; j < p.size(); ++j) {
      extent = std::max(extent, (p[j] - p[i]).norm());
      for (std::size_t k = j + 1; k < p.size(); ++k) {
        const Vector3d n = (p[j] - p[i]).cross(p[k] - p[i]);
        if (n.norm() < 1e-15) continue;
        double lo = 1e300, hi = -1e300;
        for (const Vector3d& q : p) lo = std::min(lo, n.normalized().dot(q)), hi = std::max(hi, n.normalized().dot(q));
        width = std::min(width, hi - lo);
      }
    }
  }
  return {width, extent};
}

// The smallest over the parts of (thinnest width / largest extent): a part that spans a volume
// has it well above 0
double thinnestPartRatio(const std::vector<ConvexPart>& parts) {
  double thinnest = 1e300;
  for (const ConvexPart& part : parts) {
    const auto [width, extent] = widthAndExtent(part);
    thinnest = std::min(thinnest, width / std::max(extent, 1e-300));
  }
  return thinnest;
}

std::string pipelineRefusal(const ScanRecipe& recipe) {
  try {
    runScanPipeline(recipe);
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

TEST(ScanFixtures, ABinaryStlSoupIsOneConnectedMeshEnclosedWithinTheMarginBound) {
  // a torus exported as binary STL: every triangle with its own corners
  const TriangleSoup torus = testing::torusMesh(0.15, 0.05, 48, 24);
  ScanRecipe recipe;
  recipe.input = testing::writeTempFile("torus.stl", testing::binaryStlBytes(torus));
  const ScanResult scan = runScanPipeline(recipe);
  const ScanReport& r = scan.report;
  EXPECT_FALSE(r.point_cloud);
  EXPECT_EQ(r.input_points, static_cast<int>(torus.vertices.size()));  // welded on reading
  EXPECT_EQ(r.small_pieces_dropped, 0);                              // one piece, not 2304
  EXPECT_EQ(r.cleaned_faces, static_cast<int>(torus.triangles.size()));
  ASSERT_GE(scan.parts.size(), 2u);  // a torus is not convex
  for (const ConvexPart& part : scan.parts) {
    EXPECT_LE(part.margin, recipe.max_margin);
    EXPECT_TRUE(hullSpansVolume(part.points));
  }
  EXPECT_EQ(pointsOutsideParts(scan.parts, scan.cleaned.vertices), 0);
}

TEST(ScanFixtures, ARoomSizedCloudInMetresBecomesPartsWithinTheMarginBound) {
  // 100,000 points over a 6 x 5 x 2.5 m room; hulls of at most 32 vertices keep the
  // independent check quick
  const std::vector<Vector3d> room = testing::roomCloud(100000, 7);
  ScanRecipe recipe;
  recipe.input = testing::writeTempFile("room.xyz", testing::xyzText(room));
  recipe.decomposition.max_hull_vertices = 32;
  const ScanResult scan = runScanPipeline(recipe);
  const ScanReport& r = scan.report;
  EXPECT_TRUE(r.point_cloud);
  EXPECT_EQ(r.input_points, static_cast<int>(room.size()));
  EXPECT_NEAR(r.size, std::sqrt(6.0 * 6.0 + 5.0 * 5.0 + 2.5 * 2.5), 0.05);
  EXPECT_GT(r.outliers_dropped, 0);  // the stray returns
  EXPECT_LE(r.reconstructed_points, kMostReconstructedPoints);
  EXPECT_EQ(r.cleaned_points, r.input_points - r.outliers_dropped);
  EXPECT_LE(static_cast<int>(scan.parts.size()), recipe.part_budget);
  double largest = 0.0;
  for (const ConvexPart& part : scan.parts) {
    largest = std::max(largest, part.margin);
    EXPECT_LE(static_cast<int>(part.points.size()), 32);
  }
  EXPECT_LE(largest, recipe.max_margin);
  EXPECT_GT(thinnestPartRatio(scan.parts), 1e-4);
  // every cleaned point: the file's points (as read) that the outlier test keeps
  const std::vector<Vector3d> as_read = readPointCloudFile(recipe.input);
  const std::vector<bool> inlier = statisticalInliers(as_read, recipe.outliers);
  std::vector<Vector3d> cleaned;
  for (std::size_t i = 0; i < as_read.size(); ++i) {
    if (inlier[i]) cleaned.push_back(as_read[i]);
  }
  ASSERT_EQ(static_cast<int>(cleaned.size()), r.cleaned_points);
  EXPECT_EQ(pointsOutsideParts(scan.parts, cleaned), 0);
  // the room's air stays free: its middle, above the table, beside the cabinet
  std::vector<SupportCheck> checks;
  for (const ConvexPart& part : scan.parts) checks.emplace_back(part);
  for (const Vector3d& air : {Vector3d(3.0, 2.5, 1.25), Vector3d(2.6, 1.9, 1.0), Vector3d(4.5, 3.5, 1.0)}) {
    EXPECT_FALSE(someCovers(checks, air, 1e-9)) << air.transpose();
  }
}

TEST(ScanFixtures, ANoiseFreeRoomCloudFromACadModelIsEnclosedWithinTheMarginBound) {
  // 60,000 points exactly on the room's planes, as sampled from a CAD model: its floor and walls
  // are large planar regions, clustered apart (such clouds took HACD up to 37 s in one graph)
  const std::vector<Vector3d> room = testing::roomCloud(60000, 11, 0.0, false);
  ScanRecipe recipe;
  recipe.input = testing::writeTempFile("cad_room.xyz", testing::xyzText(room));
  recipe.decomposition.max_hull_vertices = 32;
  recipe.outliers.neighbours = 0;  // every point is kept, and must be enclosed
  const ScanResult scan = runScanPipeline(recipe);
  EXPECT_EQ(scan.report.cleaned_points, static_cast<int>(room.size()));
  EXPECT_LE(static_cast<int>(scan.parts.size()), recipe.part_budget);
  EXPECT_GE(scan.report.decomposition.slab_parts, 1);
  for (const ConvexPart& part : scan.parts) {
    EXPECT_LE(part.margin, recipe.max_margin);
    EXPECT_TRUE(hullSpansVolume(part.points));
  }
  EXPECT_EQ(pointsOutsideParts(scan.parts, readPointCloudFile(recipe.input)), 0);
  // the room's air stays free: the middle of the room, and above the table
  std::vector<SupportCheck> checks;
  for (const ConvexPart& part : scan.parts) checks.emplace_back(part);
  for (const Vector3d& air : {Vector3d(3.0, 2.5, 1.25), Vector3d(2.6, 1.9, 1.0), Vector3d(4.5, 3.5, 1.0)}) {
    EXPECT_FALSE(someCovers(checks, air, 1e-9)) << air.transpose();
  }
}

TEST(ScanFixtures, ARoomMeshFromCadLeavesTheRoomsAirFreeWhicheverWayItsNormalsPoint) {
  // the room's CAD model as binary STL: 36 large triangles, no vertex inside a wall. Drawn as a
  // solid box (normals out of the room), HACD took the whole room for one solid and its one
  // part covered all of the air; the free-space check on samples of the triangles splits it
  const std::vector<Vector3d> air = testing::roomAirPoints(2000, 5);
  for (const bool outward : {false, true}) {
    SCOPED_TRACE(outward ? "normals out of the room" : "normals into the room");
    const TriangleSoup room = testing::roomMesh(outward);
    ScanRecipe recipe;
    recipe.input = testing::writeTempFile("cad_room.stl", testing::binaryStlBytes(room));
    const ScanResult scan = runScanPipeline(recipe);
    const ScanReport& r = scan.report;
    EXPECT_FALSE(r.point_cloud);
    EXPECT_GT(r.surface_samples, 10000);  // about 90 m^2 at 3.2 cm
    EXPECT_EQ(r.cleaned_points, r.input_points + r.surface_samples);
    EXPECT_LE(static_cast<int>(scan.parts.size()), recipe.part_budget);
    EXPECT_EQ(r.decomposition.free_space_parts, 0);
    for (const ConvexPart& part : scan.parts) {
      EXPECT_LE(part.margin, recipe.max_margin);
      EXPECT_TRUE(hullSpansVolume(part.points));
    }
    EXPECT_EQ(pointsOutsideParts(scan.parts, scan.cleaned.vertices), 0);
    std::vector<SupportCheck> checks;
    for (const ConvexPart& part : scan.parts) checks.emplace_back(part);
    int covered = 0;
    for (const Vector3d& p : air) covered += someCovers(checks, p, 1e-9) ? 1 : 0;
    EXPECT_EQ(covered, 0);
  }
}

TEST(ScanFixtures, AFlatTableTopSeenFromOneSideBecomesSlabs) {
  // noisy coplanar points (0.5 mm of noise on 1.2 x 0.8 m) and exactly coplanar ones, through
  // which no surface can be made
  for (const double noise : {0.0005, 0.0}) {
    SCOPED_TRACE(noise);
    const std::vector<Vector3d> table = testing::tableTopCloud(6000, noise, 3);
    ScanRecipe recipe;
    recipe.input = testing::writeTempFile("table.xyz", testing::xyzText(table));
    recipe.outliers.neighbours = 0;  // every point is kept, and must be enclosed
    const ScanResult scan = runScanPipeline(recipe);
    ASSERT_GE(scan.parts.size(), 1u);
    EXPECT_GE(scan.report.decomposition.slab_parts, 1);
    for (const ConvexPart& part : scan.parts) {
      EXPECT_LE(part.margin, recipe.max_margin);
      EXPECT_TRUE(hullSpansVolume(part.points));
      // thin: no thicker than the margin bound's slab (a small part of the surface through
      // noisy points need not lie level, nor be a slab); of exactly coplanar points, each part
      // is a slab that thick
      const double width = widthAndExtent(part).first;
      EXPECT_LE(width, recipe.max_margin + 10 * noise + 1e-9);
      if (noise == 0.0) {
        EXPECT_GE(width, 0.99 * recipe.max_margin);
      }
    }
    EXPECT_EQ(pointsOutsideParts(scan.parts, readPointCloudFile(recipe.input)), 0);
  }
}

TEST(ScanFixtures, AMeshInMillimetresIsRefusedAtOnceNamingTheScaleThenFitsWithIt) {
  // a torus 229 units across, as a part modelled in millimetres
  const TriangleSoup torus = testing::torusMesh(80.0, 34.5, 48, 24);
  ScanRecipe recipe;
  recipe.input = testing::writeTempFile("part-mm.stl", testing::binaryStlBytes(torus));
  const std::string refusal = pipelineRefusal(recipe);
  EXPECT_NE(refusal.find("part-mm.stl: size: 331.1 m across (the bounding box's diagonal at scale 1): "
                         "expected a scan at most 20 m across (--max-size, max_size in a scan "
                         "recipe), the size of a robot's surroundings"),
            std::string::npos) << refusal;
  EXPECT_NE(refusal.find("--scale 0.001 (--units mm"), std::string::npos) << refusal;
  // in metres it is 0.229 m across, and enclosed within the bound
  recipe.scale = 0.001;
  const ScanResult scan = runScanPipeline(recipe);
  EXPECT_NEAR(scan.report.size, 0.3312, 1e-3);
  for (const ConvexPart& part : scan.parts) EXPECT_LE(part.margin, recipe.max_margin);
  EXPECT_EQ(pointsOutsideParts(scan.parts, scan.cleaned.vertices), 0);
}

TEST(ScanFixtures, APartOverTheMarginBoundAtThePartBudgetIsAnErrorNamingItAndTheOptions) {
  // a fine torus that 2 parts of 8 vertices cannot hold within 0.1 mm
  const TriangleSoup torus = testing::torusMesh(0.15, 0.05, 48, 24);
  ScanRecipe recipe;
  recipe.input = testing::writeTempFile("torus.stl", testing::binaryStlBytes(torus));
  recipe.decomposition.max_parts = 2;
  recipe.decomposition.max_hull_vertices = 8;
  recipe.part_budget = 3;
  recipe.max_margin = 0.0001;
  const std::string refusal = pipelineRefusal(recipe);
  EXPECT_NE(refusal.find("torus.stl: part "), std::string::npos) << refusal;
  EXPECT_NE(refusal.find(" (obstacle scan_"), std::string::npos) << refusal;
  EXPECT_NE(refusal.find("): margin "), std::string::npos) << refusal;
  EXPECT_NE(refusal.find("expected a margin within --max-margin 0.0001 m"), std::string::npos) << refusal;
  for (const char* option : {"--part-budget 3", "--max-vertices (8)", "a larger --max-margin", "--scale or --units"}) {
    EXPECT_NE(refusal.find(option), std::string::npos) << option << " in " << refusal;
  }
}

TEST(ScanFixtures, TheSharedLimitsRefuseARecipeOutsideThem) {
  ScanRecipe recipe;
  recipe.input = "scan.stl";
  recipe.max_margin = 0.15;  // more than a scene's hull may have
  EXPECT_NE(pipelineRefusal(recipe).find("max_margin: 0.150000: expected a margin in (0, 0.1] m"), std::string::npos)
      << pipelineRefusal(recipe);
  recipe.max_margin = kDefaultScanMargin;
  recipe.max_size = 0.0;
  EXPECT_NE(pipelineRefusal(recipe).find("max_size"), std::string::npos);
  recipe.max_size = kDefaultScanSize;
  recipe.part_budget = 0;
  EXPECT_NE(pipelineRefusal(recipe).find("part_budget"), std::string::npos);
  // the flatness the reader refuses, and what it takes
  EXPECT_FALSE(hullSpansVolume({{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {1, 1, 0}}));
  EXPECT_TRUE(hullSpansVolume({{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {1, 1, 1e-3}}));
  EXPECT_FALSE(hullSpansVolume({{0, 0, 0}, {1, 0, 0}, {0, 1, 0}}));
}

}  // namespace
}  // namespace glissade
