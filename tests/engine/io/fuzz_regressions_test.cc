// The inputs the fuzz targets (tests/fuzz/) once crashed on, replayed through the same readers in
// the ordinary suite: each must now be read or refused with an error, never crash.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>

#include "glissade/io/input_error.h"
#include "glissade/io/mesh_file.h"
#include "glissade/scan/point_cloud.h"
#include "glissade/scene/robot_file.h"
#include "glissade/scene/urdf_robot.h"

namespace glissade {
namespace {

const std::string kRegressions = std::string(GLISSADE_TEST_ASSET_DIR) + "/../tests/fuzz/regressions";

std::string readBytes(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  return std::string(std::istreambuf_iterator<char>(in), {});
}

TEST(FuzzRegressions, MeshAndPointCloudInputsAreReadOrRefused) {
  // as fuzz_mesh: the first byte picks the format, the rest is the file
  static const char* const kNames[] = {"scan.ply", "scan.obj", "scan.stl", "scan.off", "cloud.xyz", "cloud.ply"};
  int replayed = 0;
  for (const auto& entry : std::filesystem::directory_iterator(kRegressions + "/mesh")) {
    const std::string bytes = readBytes(entry.path());
    ASSERT_FALSE(bytes.empty()) << entry.path();
    const int kind = static_cast<unsigned char>(bytes[0]) % 6;
    const std::string path = ::testing::TempDir() + "/fuzz_regression_" + kNames[kind];
    std::ofstream(path, std::ios::binary) << bytes.substr(1);
    try {
      if (kind >= 4) {
        readPointCloudFile(path);
      } else {
        readMeshFile(path, true);
      }
    } catch (const InputError& e) {
      // refused, naming the file
      EXPECT_NE(std::string(e.what()).find(path), std::string::npos) << e.what();
    }
    ++replayed;
  }
  EXPECT_GE(replayed, 1);
}

TEST(FuzzRegressions, RobotFilesAreReadOrRefusedPromptly) {
  // as fuzz_robot: the bytes are the file (one ran for minutes: a capsule millions of spacings long)
  int replayed = 0;
  for (const auto& entry : std::filesystem::directory_iterator(kRegressions + "/robot")) {
    try {
      parseRobot(readBytes(entry.path()), "fuzz.yaml");
    } catch (const InputError& e) {
      EXPECT_NE(std::string(e.what()).find("fuzz.yaml"), std::string::npos) << e.what();
    }
    ++replayed;
  }
  EXPECT_GE(replayed, 1);
}

TEST(FuzzRegressions, UrdfFilesAreReadOrRefused) {
  // as fuzz_urdf: the bytes are the file (one made TinyXML read past its buffer, which only a
  // sanitized build, as the asan preset's, sees)
  int replayed = 0;
  for (const auto& entry : std::filesystem::directory_iterator(kRegressions + "/urdf")) {
    const std::string path = ::testing::TempDir() + "/fuzz_regression.urdf";
    std::ofstream(path, std::ios::binary) << readBytes(entry.path());
    try {
      loadUrdfRobot(path);
    } catch (const InputError& e) {
      EXPECT_NE(std::string(e.what()).find(path), std::string::npos) << e.what();
    }
    ++replayed;
  }
  EXPECT_GE(replayed, 1);
}

}  // namespace
}  // namespace glissade
