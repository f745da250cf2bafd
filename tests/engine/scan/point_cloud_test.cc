#include "glissade/scan/point_cloud.h"

#include <algorithm>
#include <cmath>
#include <fstream>
#include <random>
#include <sstream>
#include <string>
#include <vector>

#include <Eigen/Geometry>
#include <gtest/gtest.h>

#include "cgal_data.h"
#include "glissade/io/input_error.h"

namespace glissade {
namespace {

using Eigen::Vector3d;

// The first three numbers of every line of an XYZ file, read without CGAL.
std::vector<Vector3d> parseXyz(const std::string& path) {
  std::vector<Vector3d> points;
  std::ifstream in(path);
  std::string line;
  while (std::getline(in, line)) {
    std::istringstream fields(line);
    Vector3d p;
    if (fields >> p.x() >> p.y() >> p.z()) points.push_back(p);
  }
  return points;
}

std::string writeFile(const std::string& name, const std::string& text) {
  const std::string path = ::testing::TempDir() + "/" + name;
  std::ofstream(path) << text;
  return path;
}

// The statistical outlier test computed the slow way: every pair's distance.
std::vector<bool> bruteForceInliers(const std::vector<Vector3d>& points, int k, double sigmas) {
  const std::size_t n = points.size();
  std::vector<double> mean(n);
  for (std::size_t i = 0; i < n; ++i) {
    std::vector<double> d;
    for (std::size_t j = 0; j < n; ++j) {
      if (j != i) d.push_back((points[i] - points[j]).norm());
    }
    std::partial_sort(d.begin(), d.begin() + k, d.end());
    double sum = 0.0;
    for (int m = 0; m < k; ++m) sum += d[m];
    mean[i] = sum / k;
  }
  double mu = 0.0;
  for (double m : mean) mu += m / n;
  double var = 0.0;
  for (double m : mean) var += (m - mu) * (m - mu) / (n - 1);
  std::vector<bool> keep(n);
  for (std::size_t i = 0; i < n; ++i) keep[i] = mean[i] <= mu + sigmas * std::sqrt(var);
  return keep;
}

TEST(PointCloudTest, ReadsTheKittenXyzAsItsTextSays) {
  const std::string path = testing::cgalDataFile("data/points_3/kitten.xyz");
  const std::vector<Vector3d> points = readPointCloudFile(path);
  const std::vector<Vector3d> expected = parseXyz(path);
  ASSERT_EQ(points.size(), 5210u);
  ASSERT_EQ(points.size(), expected.size());
  for (std::size_t i = 0; i < points.size(); ++i) {
    ASSERT_LT((points[i] - expected[i]).norm(), 1e-12) << "point " << i;
  }
  EXPECT_TRUE(isPointCloudPath(path));
  EXPECT_FALSE(isPointCloudPath("scan.ply"));
}

TEST(PointCloudTest, ReadsABinaryPlyCloud) {
  const std::string path = testing::cgalDataFile("data/points_3/hippo1.ply");
  const std::vector<Vector3d> points = readPointCloudFile(path);
  ASSERT_EQ(points.size(), 6104u);  // the header's "element vertex 6104"
  Eigen::AlignedBox3d box;
  for (const Vector3d& p : points) {
    ASSERT_TRUE(p.allFinite());
    box.extend(p);
  }
  EXPECT_GT(box.diagonal().norm(), 0.0);
}

TEST(PointCloudTest, BadFilesAreClearErrors) {
  auto message = [](const std::string& path) {
    try {
      readPointCloudFile(path);
    } catch (const InputError& e) {
      return std::string(e.what());
    }
    return std::string("no error");
  };
  EXPECT_NE(message("/nonexistent/cloud.xyz").find("/nonexistent/cloud.xyz"), std::string::npos);
  EXPECT_NE(message(writeFile("cloud.txt", "0 0 0\n")).find("expected a point cloud: .xyz, .pwn or .ply"),
            std::string::npos);
  EXPECT_NE(message(writeFile("empty.xyz", "")).find("expected"), std::string::npos);
  const std::string nan = message(writeFile("nan.xyz", "0 0 0\n1 2 3\nnan 0 0\n"));
  EXPECT_NE(nan.find("nan.xyz"), std::string::npos) << nan;
  EXPECT_NE(nan.find("expected"), std::string::npos) << nan;
}

TEST(PointCloudTest, OutlierTestEqualsTheBruteForceOne) {
  std::vector<Vector3d> points = readPointCloudFile(testing::cgalDataFile("data/points_3/kitten.xyz"));
  points.resize(700);
  // a few stray points around the scan
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> u(-0.6, 0.6);
  for (int i = 0; i < 12; ++i) points.emplace_back(u(rng), u(rng), u(rng));
  for (const OutlierOptions options : {OutlierOptions{8, 1.0}, OutlierOptions{16, 3.0}}) {
    const std::vector<bool> keep = statisticalInliers(points, options);
    const std::vector<bool> expected = bruteForceInliers(points, options.neighbours, options.sigmas);
    EXPECT_EQ(keep, expected) << "k = " << options.neighbours;
  }
}

TEST(PointCloudTest, StrayPointsAroundTheKittenAreDroppedAndTheKittenIsKept) {
  std::vector<Vector3d> points = readPointCloudFile(testing::cgalDataFile("data/points_3/kitten.xyz"));
  const std::size_t real = points.size();
  Eigen::AlignedBox3d box;
  for (const Vector3d& p : points) box.extend(p);
  // 25 points scattered in a shell 0.2 to 0.5 diagonals away from the kitten's centre
  std::mt19937 rng(11);
  std::normal_distribution<double> g(0.0, 1.0);
  std::uniform_real_distribution<double> r(0.2, 0.5);
  const double diagonal = box.diagonal().norm();
  for (int i = 0; i < 25; ++i) {
    const Vector3d direction = Vector3d(g(rng), g(rng), g(rng)).normalized();
    points.push_back(box.center() + (0.5 * diagonal + r(rng) * diagonal) * direction);
  }
  const std::vector<bool> keep = statisticalInliers(points, OutlierOptions{});
  for (std::size_t i = real; i < points.size(); ++i) EXPECT_FALSE(keep[i]) << "stray point " << i - real;
  const auto kept_real = std::count(keep.begin(), keep.begin() + real, true);
  EXPECT_GE(kept_real, static_cast<long>(0.99 * real));
  // no removal asked for: everything stays
  const std::vector<bool> all = statisticalInliers(points, OutlierOptions{0, 3.0});
  EXPECT_EQ(std::count(all.begin(), all.end(), true), static_cast<long>(points.size()));
}

TEST(PointCloudTest, TheKittenGetsAClosedLookingSurfaceThroughItsPoints) {
  const std::vector<Vector3d> points = readPointCloudFile(testing::cgalDataFile("data/points_3/kitten.xyz"));
  const TriangleSoup surface = reconstructSurface(points);
  ASSERT_EQ(surface.vertices.size(), points.size());
  for (std::size_t i = 0; i < points.size(); ++i) ASSERT_EQ(surface.vertices[i], points[i]);
  // a closed surface of genus 0 through V points has 2V - 4 triangles
  EXPECT_GT(surface.triangles.size(), 1.8 * points.size());
  std::vector<int> uses(points.size(), 0);
  for (const auto& t : surface.triangles) {
    for (int v : t) {
      ASSERT_GE(v, 0);
      ASSERT_LT(v, static_cast<int>(points.size()));
      ++uses[v];
    }
  }
  EXPECT_GE(std::count_if(uses.begin(), uses.end(), [](int n) { return n > 0; }),
            static_cast<long>(0.98 * points.size()));
  // it encloses a volume, and less than the points' convex hull does
  const double volume = std::abs(meshVolume(surface));
  EXPECT_GT(volume, 0.3 * convexHullVolume(points));
  EXPECT_LT(volume, convexHullVolume(points));
}

TEST(PointCloudTest, NoSurfaceThroughTooFewPoints) {
  EXPECT_THROW(reconstructSurface({Vector3d(0, 0, 0), Vector3d(1, 0, 0), Vector3d(0, 1, 0)}),
               InputError);
}

}  // namespace
}  // namespace glissade
