// `glissade scan` on files as the world makes them (generated here): a binary STL triangle soup
// and a part in millimetres become scenes that load; bad files and scans in the wrong units
// exit with code 2, say why, and leave nothing written; without a terminal, progress is one line
// per stage.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <regex>
#include <sstream>
#include <string>

#include "app/run_glissade.h"
#include "app/test_files.h"
#include "engine/io/mesh_fixtures.h"
#include "glissade/scan/obstacle_limits.h"
#include "glissade/scene/scene.h"
#include "glissade/scene/scene_scans.h"

namespace glissade {
namespace {

void writeBytes(const std::string& path, const std::string& bytes) {
  std::ofstream(path, std::ios::binary) << bytes;
}

// The files of `dir`, by name
std::vector<std::string> filesIn(const std::string& dir) {
  std::vector<std::string> names;
  for (const auto& entry : std::filesystem::directory_iterator(dir)) names.push_back(entry.path().filename().string());
  std::sort(names.begin(), names.end());
  return names;
}

TEST(ScanFiles, AMillimetrePartInBinaryStlBecomesASceneThatLoads) {
  const std::string dir = testing::testDirectory("scan_files_");
  // a torus 229 mm across, exported as binary STL, beside the UR5 of ch3-zones
  writeBytes(dir + "/part.stl", testing::binaryStlBytes(testing::torusMesh(80.0, 34.5, 64, 32)));
  auto [code, err] = testing::runGlissade("scan " + dir + "/part.stl --units mm --translate 0.5,-0.4,0.2 "
                                          "--replace-obstacles --quiet --out " + dir + "/part.yaml");
  ASSERT_EQ(code, 0) << err;
  const Scene scene = loadSceneWithScans(dir + "/part.yaml");
  ASSERT_GE(scene.obstacles.size(), 2u);
  for (const ObstacleModel& o : scene.obstacles) {
    EXPECT_EQ(o.shape, ObstacleShape::kHull);
    EXPECT_LE(o.margin, 0.02);
    EXPECT_TRUE(hullSpansVolume(o.points));
    for (const Eigen::Vector3d& p : o.points) EXPECT_LT((p - Eigen::Vector3d(0.5, -0.4, 0.2)).norm(), 0.2);
  }
  // no file but the scene and its scan mesh (the pending scene took the output's name)
  EXPECT_EQ(filesIn(dir), (std::vector<std::string>{"part.scan.obj", "part.stl", "part.yaml"}));

  // the same part without its units: refused at once, naming the size and the scale
  std::tie(code, err) = testing::runGlissade("scan " + dir + "/part.stl --replace-obstacles --quiet --out " +
                                             dir + "/wrong.yaml");
  EXPECT_EQ(code, 2);
  EXPECT_NE(err.find("part.stl: size: "), std::string::npos) << err;
  EXPECT_NE(err.find("--scale 0.001 (--units mm"), std::string::npos) << err;
  // --units and --scale that disagree
  std::tie(code, err) = testing::runGlissade("scan " + dir + "/part.stl --units mm --scale 0.01 --quiet --out " +
                                             dir + "/wrong.yaml");
  EXPECT_EQ(code, 2);
  EXPECT_NE(err.find("--units: mm with --scale"), std::string::npos) << err;
  EXPECT_EQ(filesIn(dir), (std::vector<std::string>{"part.scan.obj", "part.stl", "part.yaml"}));
}

TEST(ScanFiles, BadMeshFilesExitWithCodeTwoNamingTheFileAndWriteNothing) {
  const std::string dir = testing::testDirectory("scan_files_");
  const std::string good = testing::binaryStlBytes(testing::torusMesh(0.1, 0.03, 16, 8));
  std::string nan = good;
  nan.replace(84 + 12, 4, std::string("\x00\x00\xc0\x7f", 4));  // a quiet NaN, little-endian
  const std::vector<std::pair<std::string, std::string>> cases = {
      {"empty.stl", good.substr(0, 80) + std::string(4, '\0')},
      {"truncated.stl", good.substr(0, good.size() - 30)},
      {"nan.stl", nan},
      {"ascii-empty.stl", "solid nothing\nendsolid nothing\n"},
  };
  for (const auto& [name, bytes] : cases) {
    writeBytes(dir + "/" + name, bytes);
    const auto [code, err] = testing::runGlissade("scan " + dir + "/" + name + " --quiet --out " + dir + "/out.yaml");
    EXPECT_EQ(code, 2) << name << ": " << err;
    EXPECT_NE(err.find(dir + "/" + name + ":"), std::string::npos) << err;
    EXPECT_NE(err.find("expected "), std::string::npos) << err;
  }
  EXPECT_FALSE(std::filesystem::exists(dir + "/out.yaml"));
  EXPECT_FALSE(std::filesystem::exists(dir + "/out.scan.obj"));
  EXPECT_EQ(filesIn(dir).size(), cases.size());
}

TEST(ScanFiles, APartOverTheMarginBoundExitsWithCodeTwoBeforeAnyFileIsWritten) {
  const std::string dir = testing::testDirectory("scan_files_");
  writeBytes(dir + "/torus.stl", testing::binaryStlBytes(testing::torusMesh(0.15, 0.05, 48, 24)));
  const auto [code, err] = testing::runGlissade("scan " + dir + "/torus.stl --parts 2 --part-budget 3 "
                                                "--max-vertices 8 --max-margin 0.0001 --quiet --out " + dir + "/t.yaml");
  EXPECT_EQ(code, 2);
  EXPECT_NE(err.find("): margin "), std::string::npos) << err;
  EXPECT_NE(err.find("--part-budget 3"), std::string::npos) << err;
  EXPECT_EQ(filesIn(dir), (std::vector<std::string>{"torus.stl"}));
}

TEST(ScanFiles, WithoutATerminalProgressIsOneLinePerStage) {
  const std::string dir = testing::testDirectory("scan_files_");
  writeBytes(dir + "/torus.stl", testing::binaryStlBytes(testing::torusMesh(0.15, 0.05, 32, 16)));
  // standard error is a pipe here: no carriage returns, each line a stage and its time
  const auto [code, err] = testing::runGlissade("scan " + dir + "/torus.stl --replace-obstacles --out " + dir + "/t.yaml");
  ASSERT_EQ(code, 0) << err;
  EXPECT_EQ(err.find('\r'), std::string::npos);
  std::istringstream lines(err);
  std::vector<std::string> stages;
  for (std::string line; std::getline(lines, line);) {
    std::smatch match;
    ASSERT_TRUE(std::regex_match(line, match, std::regex("([a-z]+) ([0-9]+\\.[0-9]{2}) s"))) << line;
    stages.push_back(match[1]);
  }
  EXPECT_EQ(stages, (std::vector<std::string>{"reading", "cleaning", "decomposing"}));
}

}  // namespace
}  // namespace glissade
