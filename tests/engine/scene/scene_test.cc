// Scene files: the shipped scenes load; mistakes are reported with file, line, field, value.
#include "glissade/scene/scene.h"
#include "glissade/scene/scene_scans.h"

#include <gtest/gtest.h>

#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>

#include "glissade/io/input_error.h"
#include "test_directory.h"
#include "test_text.h"

namespace glissade {
namespace {

using glissade::testing::replaced;

std::string assetScenePath(const std::string& name) {
  return std::string(GLISSADE_TEST_ASSET_DIR) + "/scenes/" + name + ".yaml";
}

using glissade::testing::testDirectory;

// Writes `text` to a temporary scene file and returns the load error (empty if it loaded).
std::string sceneErrorOf(const std::string& text) {
  const std::string path = testDirectory() + "/scene_under_test.yaml";
  std::ofstream(path) << text;
  try {
    loadScene(path);
  } catch (const InputError& e) {
    const std::string what = e.what();
    return what.substr(what.find("scene_under_test.yaml"));
  }
  return "";
}

const char* kScene = R"(name: tiny
robot: jaco3
start: [0, 4.0, 1.1]
obstacles:
  - {name: box, shape: box, size: [0.1, 0.1, 0.1], pose: {xyz: [0.4, 0, 0.1]}}
  - {name: post, shape: cylinder, radius: 0.01, length: 0.3, protected: false}
task:
  - {name: a, position: [0.3, 0.0, 0.3], tolerance: 0.02}
)";

TEST(Scene, ShippedScenesLoad) {
  for (const char* name : {"ch1-waypoints", "ch1-corridor", "ch3-zones", "ch3-partial"}) {
    const Scene s = loadScene(assetScenePath(name));
    EXPECT_EQ(s.name, name);
    EXPECT_FALSE(s.task.empty()) << name;
    EXPECT_DOUBLE_EQ(s.control_rate, 500.0);
  }
  const Scene wp = loadScene(assetScenePath("ch1-waypoints"));
  int unprotected = 0;
  for (const ObstacleModel& o : wp.obstacles) unprotected += o.is_protected ? 0 : 1;
  EXPECT_EQ(unprotected, 4);  // the four thin cylinders of Fig. 1.5
  EXPECT_EQ(wp.task.size(), 4u);
  EXPECT_EQ(loadScene(assetScenePath("ch3-zones")).task.size(), 3u);
  EXPECT_EQ(loadScene(assetScenePath("ch3-partial")).task.size(), 1u);
}

TEST(Scene, MinimalLoads) { EXPECT_EQ(sceneErrorOf(kScene), ""); }

TEST(Scene, MistakesAreReportedWithLineAndField) {
  EXPECT_EQ(sceneErrorOf(replaced(kScene, "shape: box", "shape: blob")),
            "scene_under_test.yaml:5: obstacles[0].shape: blob: expected box, sphere, cylinder, capsule or hull");
  EXPECT_EQ(sceneErrorOf(replaced(kScene, "start: [0, 4.0, 1.1]", "start: [0, 9.0, 1.1]")),
            "scene_under_test.yaml:3: start[1]: 9.0: expected a position within joint 2's limits "
            "[0.820305, 5.462881] rad");
  EXPECT_EQ(sceneErrorOf(replaced(kScene, "start: [0, 4.0, 1.1]", "start: [0, 4.0]")),
            "scene_under_test.yaml:3: start: (a sequence): expected a list of 3 numbers");
  EXPECT_EQ(sceneErrorOf(replaced(kScene, "robot: jaco3", "robot: nope")),
            "scene_under_test.yaml:2: robot: nope: expected a robot name in assets/robots/ or a robot file");
  EXPECT_EQ(sceneErrorOf(replaced(kScene, "radius: 0.01", "radius: -1")),
            "scene_under_test.yaml:6: obstacles[1].radius: -1: expected a positive radius in metres");
  EXPECT_EQ(sceneErrorOf(replaced(kScene, "name: post", "name: box")),
            "scene_under_test.yaml:6: obstacles[1].name: box: expected a name no other obstacle has");
  EXPECT_NE(sceneErrorOf(replaced(kScene, "tolerance: 0.02}", "tolerance: 0.02, colour: red}"))
                .find("task[0].colour: colour: expected one of the known fields"),
            std::string::npos);
  EXPECT_EQ(sceneErrorOf(std::string(kScene) + "control_rate: 5\n"),
            "scene_under_test.yaml:9: control_rate: 5: expected a rate in [10, 10000] Hz");
  // a translation-only robot cannot be asked for an orientation
  EXPECT_EQ(sceneErrorOf(replaced(kScene, "tolerance: 0.02}", "tolerance: 0.02, orientation: {rpy: [0, 0, 0]}, angle_tolerance: 0.1}")),
            "scene_under_test.yaml:8: task[0].orientation: (a mapping): expected no orientation for a translation-only robot");
}

TEST(Scene, MoreMistakes) {
  // a looping path must close, or the obstacle would jump
  EXPECT_EQ(sceneErrorOf(replaced(kScene, "protected: false}", "protected: false, path: {loop: true, keyframes: [{t: 0, xyz: [0, 0, 0]}, {t: 1, xyz: [1, 0, 0]}]}}")),
            "scene_under_test.yaml:6: obstacles[1].path.keyframes[1]: (a mapping): expected a last keyframe equal to the first on a looping path");
  // a zone needs positive extents
  EXPECT_EQ(sceneErrorOf(std::string(kScene) + "zones:\n  - {name: z, region: box, half_extents: [0.1, -0.1, 0.1], forbid: [wx]}\n"),
            "scene_under_test.yaml:10: zones[0].half_extents: (a sequence): expected positive extents");
  // a hull must span a volume
  EXPECT_NE(sceneErrorOf(replaced(kScene, "shape: box, size: [0.1, 0.1, 0.1]", "shape: hull, points: [[0, 0, 0], [1, 0, 0], [0, 1, 0], [1, 1, 0]]"))
                .find("expected at least 4 points spanning a volume (these are coplanar)"),
            std::string::npos);
  // a key that is not a plain name
  EXPECT_NE(sceneErrorOf(std::string(kScene) + "{a: 1}: 2\n").find("expected a plain key"), std::string::npos);
}

TEST(Scene, ZonesAndPaths) {
  const Scene s = loadScene([] {
    const std::string path = testDirectory() + "/scene_zones.yaml";
    std::ofstream(path) << kScene
                        << "zones:\n  - {name: upright, region: sphere, radius: 0.2, forbid: [vx, wz]}\n";
    return path;
  }());
  ASSERT_EQ(s.zones.size(), 1u);
  EXPECT_EQ(s.zones[0].normals.size(), 4u);  // +-vx and +-wz
  ObstaclePath path;
  path.times = {0.0, 2.0};
  Eigen::Isometry3d a = Eigen::Isometry3d::Identity(), b = a;
  b.translation() = Eigen::Vector3d(1.0, 0.0, 0.0);
  path.poses = {a, b};
  EXPECT_NEAR(path.poseAt(1.0).translation().x(), 0.5, 1e-12);
  EXPECT_NEAR(path.velocityAt(1.0).x(), 0.5, 1e-9);
  EXPECT_NEAR(path.poseAt(5.0).translation().x(), 1.0, 1e-12);
  path.loop = true;
  EXPECT_NEAR(path.poseAt(3.0).translation().x(), 0.5, 1e-12);
}

// Writes `text` as `name` in the test's directory and returns its path.
std::string writeIn(const std::string& dir, const std::string& name, const std::string& text) {
  const std::string path = dir + "/" + name;
  std::filesystem::create_directories(std::filesystem::path(path).parent_path());
  std::ofstream(path) << text;
  return path;
}

std::string loadError(const std::string& path) {
  try {
    loadSceneWithScans(path, ::testing::TempDir() + "/scene_test_cache");
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

TEST(Scene, FragmentsAddTheirObstaclesZonesAndFragments) {
  const std::string dir = testDirectory();
  writeIn(dir, "parts/table.yaml", R"(fragment: table
description: a table top and what is on it
include: [cup.yaml]
obstacles:
  - {name: top, shape: box, size: [0.6, 0.8, 0.02], pose: {xyz: [0.5, 0, 0.1]}}
zones:
  - {name: no-roll, region: sphere, radius: 0.2, forbid: [wx]}
)");
  writeIn(dir, "parts/cup.yaml", R"(fragment: cup
obstacles:
  - {name: cup, shape: cylinder, radius: 0.04, length: 0.1, pose: {xyz: [0.45, 0.1, 0.16]},
     path: {keyframes: [{t: 0, xyz: [0.45, 0.1, 0.16]}, {t: 2, xyz: [0.45, -0.1, 0.16]}]}}
)");
  const std::string scene = writeIn(dir, "room.yaml", replaced(kScene, "task:", "include: [parts/table.yaml]\ntask:"));
  const Scene s = loadScene(scene);
  ASSERT_EQ(s.obstacles.size(), 4u);
  // fragments first, in include order, then the scene's own
  EXPECT_EQ(s.obstacles[0].name, "cup");
  EXPECT_EQ(s.obstacles[1].name, "top");
  EXPECT_EQ(s.obstacles[2].name, "box");
  ASSERT_EQ(s.paths.size(), 1u);
  EXPECT_EQ(s.paths[0].obstacle, 0);  // the cup's path follows the cup
  ASSERT_EQ(s.zones.size(), 1u);
  ASSERT_EQ(s.fragments.size(), 2u);
  EXPECT_EQ(s.fragments[0], dir + "/parts/table.yaml");
  EXPECT_EQ(s.fragments[1], dir + "/parts/cup.yaml");
}

TEST(Scene, FragmentMistakesNameTheFragment) {
  const std::string dir = testDirectory();
  std::filesystem::remove(dir + "/a.yaml");  // from an earlier run
  const std::string scene = writeIn(dir, "room.yaml", replaced(kScene, "task:", "include: [a.yaml]\ntask:"));
  // missing
  EXPECT_NE(loadError(scene).find("room.yaml:7: include[0]: a.yaml: expected a fragment file"), std::string::npos)
      << loadError(scene);
  // a mistake inside it names its own file and line
  writeIn(dir, "a.yaml", "obstacles:\n  - {name: b, shape: blob}\n");
  EXPECT_NE(loadError(scene).find("a.yaml:2: obstacles[0].shape: blob: expected box"), std::string::npos)
      << loadError(scene);
  // a scene's keys that fragments do not have
  writeIn(dir, "a.yaml", "robot: ur5\n");
  EXPECT_NE(loadError(scene).find("a.yaml:1: robot"), std::string::npos) << loadError(scene);
  // the same obstacle name in a fragment and the scene
  writeIn(dir, "a.yaml", "obstacles:\n  - {name: box, shape: sphere, radius: 0.1}\n");
  EXPECT_NE(loadError(scene).find("room.yaml:5: obstacles[0].name: box: expected a name no other obstacle has"),
            std::string::npos)
      << loadError(scene);
  // a cycle
  writeIn(dir, "a.yaml", "include: [b.yaml]\n");
  writeIn(dir, "b.yaml", "include: [a.yaml]\n");
  EXPECT_NE(loadError(scene).find("b.yaml:1: include[0]: a.yaml: expected a fragment that does not include itself"),
            std::string::npos)
      << loadError(scene);
}

TEST(Scene, ScansByRecipeAreDecomposedOnceThenReadFromTheCache) {
  const std::string dir = testDirectory();
  const std::string cache = dir + "/cache";
  std::filesystem::remove_all(cache);
  const std::string tar = "tar xzf /usr/share/doc/libcgal-dev/data.tar.gz -C '" + dir + "' data/meshes/cactus.off";
  ASSERT_EQ(std::system(tar.c_str()), 0) << "libcgal-demo's data.tar.gz is missing";
  const std::string scene = writeIn(dir, "room.yaml", replaced(kScene, "task:", R"(scans:
  - {name: cactus, input: data/meshes/cactus.off, scale: 0.2, translate: [0.5, 0.3, 0.1], parts: 6}
task:)"));
  const Scene first = loadSceneWithScans(scene, cache);
  ASSERT_EQ(first.scans.size(), 1u);
  const SceneScan& scan = first.scans[0];
  EXPECT_FALSE(scan.report.from_cache);
  EXPECT_GE(scan.obstacle_count, 1);
  EXPECT_LE(scan.obstacle_count, 6);
  EXPECT_EQ(scan.first_obstacle, 2);  // after the scene's own two
  ASSERT_EQ(static_cast<int>(first.obstacles.size()), 2 + scan.obstacle_count);
  EXPECT_EQ(first.obstacles[2].name, "cactus_0");
  EXPECT_EQ(first.obstacles[2].shape, ObstacleShape::kHull);
  ASSERT_EQ(first.scan_meshes.size(), 1u);
  EXPECT_TRUE(std::filesystem::exists(first.scan_meshes[0]));
  // placed as asked: every hull point near the moved, scaled cactus
  for (int i = 0; i < scan.obstacle_count; ++i) {
    for (const Eigen::Vector3d& p : first.obstacles[2 + i].points) EXPECT_LT((p - Eigen::Vector3d(0.5, 0.3, 0.1)).norm(), 0.5);
  }
  const Scene second = loadSceneWithScans(scene, cache);
  EXPECT_TRUE(second.scans[0].report.from_cache);
  ASSERT_EQ(second.obstacles.size(), first.obstacles.size());
  for (std::size_t i = 0; i < first.obstacles.size(); ++i) {
    EXPECT_EQ(second.obstacles[i].points, first.obstacles[i].points);
    EXPECT_EQ(second.obstacles[i].margin, first.obstacles[i].margin);
  }
  // recipe mistakes are the scene's, with its line
  const std::string bad = writeIn(dir, "bad.yaml", replaced(kScene, "task:", R"(scans:
  - {name: cactus, input: data/meshes/cactus.off, parts: 0}
task:)"));
  EXPECT_NE(loadError(bad).find("bad.yaml:8: scans[0].parts: 0: expected an integer in [1, 10000]"), std::string::npos)
      << loadError(bad);
  const std::string missing = writeIn(dir, "missing.yaml", replaced(kScene, "task:", R"(scans:
  - {name: cactus, input: nothere.off}
task:)"));
  EXPECT_NE(loadError(missing).find("missing.yaml:8: scans[0].input: nothere.off: expected a scan file"), std::string::npos)
      << loadError(missing);
}

// Reading a scene reads files only: a scan recipe stays a recipe (no decomposition, no cache
// written) until resolveScans, which puts the parts where the recipe stood, before the obstacles
// read after it, whose scripted paths follow them.
TEST(Scene, LoadingReadsFilesOnlyAndResolvingScansPutsThemWhereTheyStood) {
  const std::string dir = testDirectory();
  const std::string cache = dir + "/cache";
  std::filesystem::remove_all(cache);
  const std::string tar = "tar xzf /usr/share/doc/libcgal-dev/data.tar.gz -C '" + dir + "' data/meshes/cactus.off";
  ASSERT_EQ(std::system(tar.c_str()), 0) << "libcgal-demo's data.tar.gz is missing";
  writeIn(dir, "plants.yaml", R"(fragment: plants
scans:
  - {name: cactus, input: data/meshes/cactus.off, scale: 0.2, translate: [0.5, 0.3, 0.1], parts: 4}
)");
  const std::string scene = writeIn(dir, "room.yaml", replaced(replaced(kScene, "task:", "include: [plants.yaml]\ntask:"),
      "protected: false}", "protected: false, path: {keyframes: [{t: 0, xyz: [0, 0, 0]}, {t: 1, xyz: [0.1, 0, 0]}]}}"));
  const Scene read = loadScene(scene);
  EXPECT_FALSE(std::filesystem::exists(cache));
  ASSERT_EQ(read.scans.size(), 1u);
  EXPECT_FALSE(read.scans[0].resolved);
  EXPECT_EQ(read.scans[0].obstacle_count, 0);
  ASSERT_EQ(read.obstacles.size(), 2u);
  ASSERT_EQ(read.paths.size(), 1u);
  EXPECT_EQ(read.obstacles[read.paths[0].obstacle].name, "post");
  EXPECT_TRUE(read.scan_meshes.empty());

  Scene resolved = read;
  resolveScans(&resolved, cache);
  const SceneScan& scan = resolved.scans[0];
  EXPECT_TRUE(scan.resolved);
  EXPECT_FALSE(scan.report.from_cache);
  ASSERT_GE(scan.obstacle_count, 1);
  EXPECT_EQ(scan.first_obstacle, 0);  // the fragment is read before the scene's own obstacles
  ASSERT_EQ(static_cast<int>(resolved.obstacles.size()), 2 + scan.obstacle_count);
  EXPECT_EQ(resolved.obstacles[0].name, "cactus_0");
  EXPECT_EQ(resolved.obstacles[scan.obstacle_count].name, "box");
  EXPECT_EQ(resolved.obstacles[resolved.paths[0].obstacle].name, "post");
  EXPECT_EQ(resolved.scan_meshes.size(), 1u);
  // resolving again changes nothing; loadSceneWithScans is the two steps, now from the cache
  const std::size_t count = resolved.obstacles.size();
  resolveScans(&resolved, cache);
  EXPECT_EQ(resolved.obstacles.size(), count);
  const Scene both = loadSceneWithScans(scene, cache);
  EXPECT_TRUE(both.scans[0].report.from_cache);
  ASSERT_EQ(both.obstacles.size(), count);
  for (std::size_t i = 0; i < count; ++i) EXPECT_EQ(both.obstacles[i].name, resolved.obstacles[i].name);
  // a clash between a part's name and an obstacle's is the recipe's error, with its line
  const std::string clash = writeIn(dir, "clash.yaml", replaced(replaced(kScene, "task:", "include: [plants.yaml]\ntask:"),
      "name: post", "name: cactus_0"));
  Scene clashing = loadScene(clash);
  try {
    resolveScans(&clashing, cache);
    ADD_FAILURE() << "a part named like an obstacle was taken";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("plants.yaml:3: scans[0].name: cactus: expected a name such that no other obstacle is called cactus_0"),
              std::string::npos) << e.what();
  }
}

TEST(Scene, TargetsCheckPositionAndOrientation) {
  TaskTarget t;
  t.p_W = Eigen::Vector3d(0.3, 0.0, 0.2);
  t.tolerance = 0.02;
  Eigen::Isometry3d X = Eigen::Isometry3d::Identity();
  X.translation() = Eigen::Vector3d(0.31, 0.01, 0.2);
  EXPECT_TRUE(t.reachedBy(X));
  X.translation() = Eigen::Vector3d(0.33, 0.0, 0.2);
  EXPECT_FALSE(t.reachedBy(X));
  X.translation() = t.p_W;
  t.has_orientation = true;
  t.angle_tolerance = 0.1;
  X.linear() = Eigen::AngleAxisd(0.05, Eigen::Vector3d::UnitX()).toRotationMatrix();
  EXPECT_TRUE(t.reachedBy(X));
  X.linear() = Eigen::AngleAxisd(0.2, Eigen::Vector3d::UnitX()).toRotationMatrix();
  EXPECT_FALSE(t.reachedBy(X));
}

}  // namespace
}  // namespace glissade
