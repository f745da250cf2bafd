#include "glissade/geometry/convex_decomposition.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <random>
#include <string>
#include <vector>

#include <Eigen/Geometry>
#include <gtest/gtest.h>

#include "enclosure_check.h"
#include "glissade/io/input_error.h"

namespace glissade {
namespace {

using Eigen::Vector3d;

// The box [lo, hi] as 12 triangles, counter-clockwise seen from outside.
TriangleSoup boxSoup(const Vector3d& lo, const Vector3d& hi, TriangleSoup soup = {}) {
  const int base = static_cast<int>(soup.vertices.size());
  for (int i = 0; i < 8; ++i) {
    soup.vertices.emplace_back(i & 1 ? hi.x() : lo.x(), i & 2 ? hi.y() : lo.y(),
                               i & 4 ? hi.z() : lo.z());
  }
  const int quads[6][4] = {{0, 2, 3, 1}, {4, 5, 7, 6}, {0, 1, 5, 4},
                           {2, 6, 7, 3}, {0, 4, 6, 2}, {1, 3, 7, 5}};
  for (const auto& q : quads) {
    soup.triangles.push_back({base + q[0], base + q[1], base + q[2]});
    soup.triangles.push_back({base + q[0], base + q[2], base + q[3]});
  }
  return soup;
}

// Reads a triangulated OFF file; returns an empty soup when it cannot.
TriangleSoup readOff(const std::string& path) {
  TriangleSoup soup;
  std::ifstream in(path);
  std::string magic;
  int nv = 0, nf = 0, ne = 0;
  if (!(in >> magic >> nv >> nf >> ne) || magic != "OFF") return {};
  for (int i = 0; i < nv; ++i) {
    Vector3d p;
    in >> p.x() >> p.y() >> p.z();
    soup.vertices.push_back(p);
  }
  for (int f = 0; f < nf; ++f) {
    int n = 0;
    in >> n;
    std::vector<int> idx(n);
    for (int& i : idx) in >> i;
    for (int k = 1; k + 1 < n; ++k) soup.triangles.push_back({idx[0], idx[k], idx[k + 1]});
  }
  if (!in) return {};
  return soup;
}

// The Stanford bunny shipped in CGAL's data, extracted into the test's temporary directory.
TriangleSoup loadBunny() {
  const std::string dir = ::testing::TempDir() + "/glissade_bunny";
  const std::string command = "mkdir -p '" + dir + "' && tar xzf /usr/share/doc/libcgal-dev/data.tar.gz -C '" +
                              dir + "' data/meshes/bunny00.off";
  if (std::system(command.c_str()) != 0) return {};
  return readOff(dir + "/data/meshes/bunny00.off");
}

double diagonal(const TriangleSoup& soup) {
  Eigen::AlignedBox3d box;
  for (const Vector3d& v : soup.vertices) box.extend(v);
  return box.diagonal().norm();
}

TEST(ConvexDecompositionTest, BunnyIsEnclosedByFewSmallConvexParts) {
  const TriangleSoup bunny = loadBunny();
  ASSERT_GT(bunny.triangles.size(), 10000u) << "could not read CGAL's bunny00.off";
  const DecompositionOptions options;
  DecompositionReport report;
  std::vector<double> fractions;
  const auto start = std::chrono::steady_clock::now();
  const std::vector<ConvexPart> parts =
      decomposeConvex(bunny, options, &report, [&](double f) { fractions.push_back(f); });
  const double seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();

  // sizes
  ASSERT_FALSE(parts.empty());
  EXPECT_LE(static_cast<int>(parts.size()), options.max_parts);
  double max_margin = 0.0;
  int vertices = 0;
  for (const ConvexPart& part : parts) {
    EXPECT_LE(static_cast<int>(part.points.size()), options.max_hull_vertices);
    EXPECT_GE(part.margin, 0.0);
    max_margin = std::max(max_margin, part.margin);
    vertices += static_cast<int>(part.points.size());
  }
  const double diag = diagonal(bunny);
  EXPECT_LT(max_margin, 0.02 * diag);
  EXPECT_EQ(report.parts, static_cast<int>(parts.size()));
  EXPECT_EQ(report.output_vertices, vertices);
  EXPECT_EQ(report.input_vertices, static_cast<int>(bunny.vertices.size()));
  EXPECT_LE(report.decimated_triangles, options.decimate_to_triangles + 2);
  EXPECT_LE(report.max_outside_distance, max_margin + 1e-12);
  EXPECT_GE(report.hull_volume, 0.95 * report.mesh_volume);
  EXPECT_GT(report.mesh_volume, 0.0);
  ASSERT_FALSE(fractions.empty());
  EXPECT_EQ(fractions.front(), 0.0);
  EXPECT_EQ(fractions.back(), 1.0);
  EXPECT_TRUE(std::is_sorted(fractions.begin(), fractions.end()));

  // every input vertex inside some part's hull grown by its margin, checked independently
  std::vector<SupportCheck> checks;
  for (const ConvexPart& part : parts) checks.emplace_back(part);
  const double tolerance = 1e-9 * diag;
  int uncovered = 0;
  for (const Vector3d& p : bunny.vertices) {
    if (!someCovers(checks, p, tolerance)) ++uncovered;
  }
  EXPECT_EQ(uncovered, 0);

  // the check can fail: a point beyond the top of the bunny by more than any margin
  Vector3d top = bunny.vertices[0];
  for (const Vector3d& p : bunny.vertices) {
    if (p.z() > top.z()) top = p;
  }
  EXPECT_FALSE(someCovers(checks, top + Vector3d(0, 0, max_margin + 0.01 * diag), tolerance));

  std::printf(
      "bunny: %d vertices, %d triangles -> %d decimated, %d parts (%d dropped inside), "
      "%d hull vertices, max margin %.3g m (%.3g%% of the diagonal), hull/mesh volume %.3f; "
      "decimate %.2f s, decompose %.2f s, reduce %.2f s, total %.2f s\n",
      report.input_vertices, report.input_triangles, report.decimated_triangles, report.parts,
      report.dropped_inside_parts, report.output_vertices, max_margin, 100.0 * max_margin / diag,
      report.hull_volume / report.mesh_volume, report.seconds_decimate, report.seconds_decompose,
      report.seconds_reduce, seconds);
}

TEST(ConvexDecompositionTest, CubeGivesOnePartEqualToTheCube) {
  const TriangleSoup cube = boxSoup(Vector3d(0, 0, 0), Vector3d(1, 2, 3));
  DecompositionReport report;
  const std::vector<ConvexPart> parts = decomposeConvex(cube, {}, &report);
  ASSERT_EQ(parts.size(), 1u);
  EXPECT_EQ(parts[0].points.size(), 8u);
  for (const Vector3d& corner : cube.vertices) {
    const bool found = std::any_of(parts[0].points.begin(), parts[0].points.end(),
                                   [&](const Vector3d& p) { return (p - corner).norm() < 1e-12; });
    EXPECT_TRUE(found) << corner.transpose();
  }
  EXPECT_LT(parts[0].margin, 1e-12);
  EXPECT_NEAR(report.mesh_volume, 6.0, 1e-12);
  EXPECT_NEAR(report.hull_volume, 6.0, 1e-9);
  EXPECT_NEAR(convexHullVolume(parts[0].points), 6.0, 1e-9);
  EXPECT_EQ(report.dropped_inside_parts, 0);
}

TEST(ConvexDecompositionTest, TwoDisjointBoxesGiveTwoParts) {
  const TriangleSoup boxes =
      boxSoup(Vector3d(3, 0, 0), Vector3d(4, 1, 1), boxSoup(Vector3d(0, 0, 0), Vector3d(1, 1, 1)));
  DecompositionReport report;
  const std::vector<ConvexPart> parts = decomposeConvex(boxes, {}, &report);
  ASSERT_EQ(parts.size(), 2u);
  for (const ConvexPart& part : parts) {
    EXPECT_EQ(part.points.size(), 8u);
    EXPECT_LT(part.margin, 1e-12);
    EXPECT_NEAR(convexHullVolume(part.points), 1.0, 1e-9);
  }
  EXPECT_NEAR(report.hull_volume, 2.0, 1e-9);
}

TEST(ConvexDecompositionTest, BoxInsideABoxIsDropped) {
  const TriangleSoup nested = boxSoup(Vector3d(4, 4, 4), Vector3d(6, 6, 6),
                                      boxSoup(Vector3d(0, 0, 0), Vector3d(10, 10, 10)));
  DecompositionReport report;
  const std::vector<ConvexPart> parts = decomposeConvex(nested, {}, &report);
  ASSERT_EQ(parts.size(), 1u);
  EXPECT_EQ(report.dropped_inside_parts, 1);
  EXPECT_NEAR(convexHullVolume(parts[0].points), 1000.0, 1e-6);
}

TEST(ConvexDecompositionTest, PointsInsideAWallSlabFromARoomScanHaveNoMargin) {
  // a part of a noise-free room scan's wall (x = 0) as partHull made it, a slab 2 cm thick:
  // Bullet's facet loops for it fan into triangles that do not all face outwards, and the inside
  // test then gave points inside a margin (and the free-space check found no inside at all)
  const std::vector<Vector3d> slab = {
      {-0.0065157824874739548, 4.9977172712335598, 0.029740519311195462},
      {0.013099053911407321, 0.011973454723507262, 2.4374139663564698},
      {0.013303609302302713, 4.9999414462084451, 2.4791579814471345},
      {-0.0068934995151870848, 0.2993222869568492, 2.498613491445878},
      {-0.0067158426021899364, 0.13901030499569389, -5.4052314027599196e-07},
      {0.013482787328099982, 4.9114684387497727, 0.00046099466563456401},
      {-0.0066963906259445271, 4.9999422787517647, 2.4791565059871918},
      {0.013284157326057304, 0.13900947245237516, 9.3493680252456033e-07},
      {-0.0067573271838999843, 0.00034128128838098047, 0.48408150149171925},
      {0.013275853589720296, 0.042676447363837688, 0.058201979399512424},
      {-0.006900946016839919, 0.011974287266825992, 2.4374124908965271},
      {-0.0069023838861175706, 0.062278287326680414, 2.4852874907904519},
      {0.013484217440773286, 4.9977164386902402, 0.029741994771138262},
      {-0.0067241463385269446, 0.042677279907156418, 0.058200503939569617},
      {0.013106500413060156, 0.29932145441353047, 2.4986149669058206},
      {0.013242672744347256, 0.00034044874506225075, 0.48408297695166203},
      {0.013097616042129671, 0.062277454783361684, 2.4852889662503945},
      {0.013286656415129987, 4.6259774469141464, 2.4979429801964694},
      {-0.0065172126001472579, 4.9114692712930923, 0.00045951920569176346},
      {-0.0067133435131172536, 4.625978279457466, 2.4979415047365268},
      {0.013298970966340508, 4.9120474464015267, 2.4924359811049506},
      {-0.0067010289619067335, 4.9120482789448463, 2.4924345056450079},
      {-0.0068947132940565493, 0.0057752870073754055, 2.3494294913563341},
      {0.01310528663419069, 0.0057744544640566759, 2.3494309668162767},
      {0.013456224628199055, 4.9999996765475681, 0.41047557323276129},
      {-0.0065437753000481859, 5.0000005090908877, 0.41047409777281851},
      {-0.0068996648880510908, 0.13788928721349625, 2.4910954909910403},
      {0.01310033504019615, 0.13788845467017752, 2.491096966450983},
      {-0.006736807890094185, 0.025115280434220927, 0.21991950300548901},
      {0.013263192038153055, 0.025114447890902197, 0.21992097846543179},
      {0.013186014736485684, 2.2112394511035744, 2.4996099727718311},
      {-0.0068139851917615553, 2.2112402836468932, 2.4996084973118884},
      {0.013290893649459215, 4.7256054467377622, 2.4967229805090629},
      {-0.0067091062787880251, 4.7256062792810818, 2.4967215050491203},
      {-0.0065292174407732845, 4.6222635613097598, -9.9477113826255682e-07},
      {0.013470782487473956, 4.6222627287664402, 4.8068880453799547e-07},
      {0.013354802233816743, 4.9999995878992873, 1.7852657303380846}};
  ASSERT_EQ(slab.size(), 37u);
  std::mt19937 rng(5);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  std::vector<Vector3d> inside = slab;
  for (int k = 0; k < 500; ++k) {
    Vector3d p = Vector3d::Zero();
    double total = 0.0;
    for (const Vector3d& q : slab) {
      const double w = std::pow(u(rng), 4.0);
      p += w * q;
      total += w;
    }
    inside.push_back(p / total);
  }
  const std::vector<ConvexPart> parts = decomposeConvex(TriangleSoup{slab, {}}, inside, {}, nullptr);
  ASSERT_EQ(parts.size(), 1u);
  EXPECT_LT(parts[0].margin, 1e-9);
}

// A floor as an exactly planar grid of 0.1 m cells over [0, 6] x [0, 5] without the quarter
// [3, 6] x [2.5, 5] (an L, 4,500 triangles), and a 1 m box standing on it, apart.
TriangleSoup lShapedFloorWithABox() {
  TriangleSoup soup;
  const int nx = 60, ny = 50;
  auto index = [&](int i, int j) { return j * (nx + 1) + i; };
  for (int j = 0; j <= ny; ++j) {
    for (int i = 0; i <= nx; ++i) soup.vertices.emplace_back(0.1 * i, 0.1 * j, 0.0);
  }
  for (int j = 0; j < ny; ++j) {
    for (int i = 0; i < nx; ++i) {
      if (i >= 30 && j >= 25) continue;  // the notch
      soup.triangles.push_back({index(i, j), index(i + 1, j), index(i + 1, j + 1)});
      soup.triangles.push_back({index(i, j), index(i + 1, j + 1), index(i, j + 1)});
    }
  }
  // without the notch's vertices, which no triangle uses
  return boxSoup(Vector3d(1, 1, 0.01), Vector3d(2, 2, 1.01),
                 keepTriangles(soup, std::vector<bool>(soup.triangles.size(), true)));
}

TEST(ConvexDecompositionTest, AnLShapedFloorIsSplitAndItsNotchStaysFree) {
  // the floor is one large planar region, clustered apart from the box: its parts are slabs
  // that enclose every vertex, and none covers the notch (the L's convex hull would)
  const TriangleSoup floor = lShapedFloorWithABox();
  DecompositionOptions options;
  options.max_margin = 0.02;
  options.slab_thickness = 0.02;
  options.planar_regions_apart = true;
  DecompositionReport report;
  const std::vector<ConvexPart> parts = decomposeConvex(floor, options, &report);
  ASSERT_GE(parts.size(), 3u);  // the box and at least two pieces of the L
  EXPECT_LE(static_cast<int>(parts.size()), options.max_parts);
  EXPECT_GE(report.slab_parts, 2);
  std::vector<SupportCheck> checks;
  for (const ConvexPart& part : parts) {
    EXPECT_LE(part.margin, options.max_margin);
    checks.emplace_back(part);
  }
  int uncovered = 0;
  for (const Vector3d& p : floor.vertices) uncovered += someCovers(checks, p, 1e-9) ? 0 : 1;
  EXPECT_EQ(uncovered, 0);
  for (const Vector3d& notch : {Vector3d(4.5, 3.75, 0.0), Vector3d(3.5, 3.0, 0.0), Vector3d(5.5, 4.5, 0.0)}) {
    EXPECT_FALSE(someCovers(checks, notch, 1e-9)) << notch.transpose();
  }
  // and the floor is not lifted: nothing covers a point 0.1 m above its middle, beside the box
  EXPECT_FALSE(someCovers(checks, Vector3d(1.5, 4.0, 0.1), 1e-9));
}

TEST(ConvexDecompositionTest, RejectsAnIndexOutOfRange) {
  TriangleSoup soup = boxSoup(Vector3d(0, 0, 0), Vector3d(1, 1, 1));
  soup.triangles[3][1] = 42;
  EXPECT_THROW(decomposeConvex(soup, {}, nullptr), InputError);
  EXPECT_THROW(decomposeConvex(TriangleSoup{}, {}, nullptr), InputError);
}

}  // namespace
}  // namespace glissade
