// `glissade scan` on a real scan no one here made (the Stanford bunny from Debian's
// libcgal-demo): at most 32 parts of at most 64 vertices in a scene that loads, the sliding modes
// keep their clearance when the tool is driven into it (without a filter it is hit), and bad
// arguments exit with code 2.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>

#include <nlohmann/json.hpp>

#include "cgal_data.h"
#include "glissade/scene/scene.h"
#include "glissade/scene/scene_scans.h"
#include "app/run_glissade.h"
#include "app/test_files.h"

namespace glissade {
namespace {

// The bunny (37,706 vertices) from the package's data archive.
std::string bunny() { return testing::cgalDataFile("data/meshes/bunny00.off"); }

nlohmann::json summary(const std::string& dir) {
  std::ifstream in(dir + "/summary.json");
  return nlohmann::json::parse(in);
}

TEST(ScanCommand, TheBunnyBelowTheToolBecomesASafeObstacle) {
  const std::string dir = testing::testDirectory("scan_");
  // 20 cm tall, y up in the file, its top 2.5 cm below the UR5's tool at the start of ch3-zones
  const auto [code, err] = testing::runGlissade(
      "scan " + bunny() + " --up y --scale 0.2 --translate 0.33,0.44,0.09 --replace-obstacles "
      "--base-scene ch3-zones --quiet --out " + dir + "/bunny.yaml");
  ASSERT_EQ(code, 0) << err;

  // the scene loads: at most 32 hulls of at most 64 vertices, each with its stated margin
  const Scene scene = loadSceneWithScans(dir + "/bunny.yaml");
  ASSERT_GE(scene.obstacles.size(), 1u);
  EXPECT_LE(scene.obstacles.size(), 32u);
  for (const ObstacleModel& o : scene.obstacles) {
    EXPECT_EQ(o.shape, ObstacleShape::kHull);
    EXPECT_LE(o.points.size(), 64u);
    EXPECT_GE(o.margin, 0.0);
    EXPECT_LT(o.margin, 0.01);  // the bunny is 0.2 m: margins stay small
  }

  // the cleaned scan is kept beside the scene, and the view can draw it under the hulls
  ASSERT_EQ(scene.scan_meshes.size(), 1u);
  EXPECT_EQ(scene.scan_meshes[0], dir + "/bunny.scan.obj");
  ASSERT_EQ(testing::runGlissade("render --scene " + dir + "/bunny.yaml --no-panel --out " + dir + "/hulls.png").first, 0);
  ASSERT_EQ(testing::runGlissade("render --scene " + dir + "/bunny.yaml --no-panel --show-scan --out " + dir + "/scan.png").first, 0);
  auto bytes = [](const std::string& path) {
    std::ifstream in(path, std::ios::binary);
    return std::string(std::istreambuf_iterator<char>(in), {});
  };
  EXPECT_NE(bytes(dir + "/hulls.png"), bytes(dir + "/scan.png"));

  // the tool driven straight down into it for 3 s: the sliding modes keep clear...
  std::ofstream(dir + "/down.csv") << "t,vx,vy,vz,wx,wy,wz\n0,0,0,-0.1,0,0,0\n3,0,0,0,0,0,0\n";
  for (const char* mode : {"tr-tr", "tt-rr", "qp"}) {
    const std::string out = dir + "/" + mode;
    const auto [run_code, run_err] = testing::runGlissade(
        "run --scene " + dir + "/bunny.yaml --mode " + mode + " --input " + dir + "/down.csv --out " + out);
    ASSERT_EQ(run_code, 0) << run_err;
    const nlohmann::json s = summary(out);
    EXPECT_EQ(s["contacts"], 0) << mode;
    EXPECT_GE(s["min_clearance_m"].get<double>(), 0.0) << mode;
  }
  // ...and without a filter the arm hits it: the scan is really in the way
  const auto [off_code, off_err] = testing::runGlissade(
      "run --scene " + dir + "/bunny.yaml --mode off --input " + dir + "/down.csv --out " + dir + "/off");
  ASSERT_EQ(off_code, 0) << off_err;
  EXPECT_GE(summary(dir + "/off")["contacts"].get<int>(), 1);
}

TEST(ScanCommand, BadArgumentsExitWithCodeTwoAndSayWhich) {
  const std::string dir = testing::testDirectory("scan_");
  auto [code, err] = testing::runGlissade("scan " + dir + "/missing.ply --out " + dir + "/s.yaml");
  EXPECT_EQ(code, 2);
  EXPECT_NE(err.find(dir + "/missing.ply"), std::string::npos) << err;

  const std::string mesh = bunny();
  std::tie(code, err) = testing::runGlissade("scan " + mesh + " --up x --out " + dir + "/s.yaml");
  EXPECT_EQ(code, 2);
  EXPECT_NE(err.find("--up: x"), std::string::npos) << err;

  std::tie(code, err) = testing::runGlissade("scan " + mesh + " --crop 5,5,5,6,6,6 --quiet --out " + dir + "/s.yaml");
  EXPECT_EQ(code, 2);
  EXPECT_NE(err.find("crop: nothing left after clean-up"), std::string::npos) << err;
  EXPECT_FALSE(std::filesystem::exists(dir + "/s.yaml"));

  // a cloud file that is not one
  std::ofstream(dir + "/bad.xyz") << "0 0 0\n1 1 1\nnot a point\n";
  std::tie(code, err) = testing::runGlissade("scan " + dir + "/bad.xyz --quiet --out " + dir + "/s.yaml");
  EXPECT_EQ(code, 2);
  EXPECT_NE(err.find(dir + "/bad.xyz"), std::string::npos) << err;
  std::tie(code, err) = testing::runGlissade("scan " + mesh + " --outlier-sigmas 0 --out " + dir + "/s.yaml");
  EXPECT_EQ(code, 2);
  EXPECT_NE(err.find("--outlier-sigmas"), std::string::npos) << err;
}

TEST(ScanCommand, APointCloudBecomesAFragmentAnotherSceneIncludes) {
  const std::string dir = testing::testDirectory("scan_");
  // CGAL's hippo point cloud (PLY, no faces), 0.3 m across, beside the UR5 in ch3-zones
  const std::string hippo = testing::cgalDataFile("data/points_3/hippo1.ply");
  const auto [code, out] = testing::runGlissadeOut(
      "scan " + hippo + " --scale 0.3 --translate 0.5,-0.3,0.2 --parts 12 --fragment --quiet --out " +
      dir + "/hippo.yaml");
  ASSERT_EQ(code, 0) << out;
  EXPECT_NE(out.find("point cloud of 6104 points"), std::string::npos) << out;
  EXPECT_NE(out.find("fragment   " + dir + "/hippo.yaml"), std::string::npos) << out;
  EXPECT_TRUE(std::filesystem::exists(dir + "/hippo.scan.obj"));

  // a scene of the user's that includes it
  std::ofstream(dir + "/room.yaml") << "name: room\nrobot: ur5\nstart: [0, -1.9, 1.9, -1.57, -1.57, 0]\n"
                                       "include: [hippo.yaml]\n"
                                       "obstacles:\n  - {name: post, shape: sphere, radius: 0.05, pose: {xyz: [-0.5, 0, 0.3]}}\n";
  const Scene scene = loadSceneWithScans(dir + "/room.yaml");
  // the fragment's parts (HACD's 12 at most, then split off free space) and the post
  const std::size_t at = out.find("output     ");
  ASSERT_NE(at, std::string::npos) << out;
  const std::size_t parts = std::stoul(out.substr(at + 11));
  EXPECT_GE(parts, 1u);
  EXPECT_EQ(scene.obstacles.size(), parts + 1);
  EXPECT_EQ(scene.obstacles.back().name, "post");
  EXPECT_EQ(scene.fragments.size(), 1u);
  ASSERT_EQ(scene.scan_meshes.size(), 1u);
  EXPECT_EQ(scene.scan_meshes[0], dir + "/hippo.scan.obj");
  // run, inspect and render take it
  const auto [inspect_code, inspect_out] = testing::runGlissadeOut("inspect --scene " + dir + "/room.yaml");
  ASSERT_EQ(inspect_code, 0) << inspect_out;
  const nlohmann::json inspected = nlohmann::json::parse(inspect_out);
  EXPECT_EQ(inspected["surroundings"]["fragments"][0], dir + "/hippo.yaml");
  EXPECT_EQ(inspected["surroundings"]["obstacles"], scene.obstacles.size());
  std::ofstream(dir + "/still.csv") << "t,vx,vy,vz,wx,wy,wz\n0,0,0,0,0,0,0\n0.1,0,0,0,0,0,0\n";
  EXPECT_EQ(testing::runGlissade("run --scene " + dir + "/room.yaml --mode tr-tr --input " + dir +
                                 "/still.csv --out " + dir + "/run").first, 0);
  EXPECT_EQ(testing::runGlissade("render --scene " + dir + "/room.yaml --no-panel --show-scan --out " + dir +
                                 "/room.png").first, 0);
}

}  // namespace
}  // namespace glissade
