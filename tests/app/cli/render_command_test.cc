// `glissade render` and `glissade run --render-every`: PNG frames headless, and bad arguments
// rejected with exit code 2 and a message naming the argument and the value.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <string>

#include <nlohmann/json.hpp>

#include "app/run_glissade.h"
#include "app/test_files.h"

namespace glissade {
namespace {

TEST(RenderCommand, WritesAFrameOfTheAskedSize) {
  const std::string dir = testing::testDirectory("render_");
  const auto [code, err] = testing::runGlissade("render --scene ch3-forearm --q 3.34,-1.5,1.8,-0.3,0.2,0 "
                                                "--width 400 --height 300 --out " + dir + "/f.png");
  ASSERT_EQ(code, 0) << err;
  EXPECT_EQ(testing::pngSize(dir + "/f.png"), std::make_pair(400, 300));
}

TEST(RenderCommand, RejectsAWrongNumberOfJointsNamingIt) {
  const std::string dir = testing::testDirectory("render_");
  const auto [code, err] = testing::runGlissade("render --scene ch3-zones --q 0.1,0.2 --out " + dir + "/f.png");
  EXPECT_EQ(code, 2);
  EXPECT_NE(err.find("--q"), std::string::npos) << err;
  EXPECT_NE(err.find("6 joint positions"), std::string::npos) << err;
  EXPECT_FALSE(std::filesystem::exists(dir + "/f.png"));
}

TEST(RenderCommand, RejectsAnOutputInAMissingDirectory) {
  const std::string dir = testing::testDirectory("render_");
  const auto [code, err] = testing::runGlissade("render --scene ch3-zones --out " + dir + "/no/such/f.png");
  EXPECT_EQ(code, 2);
  EXPECT_NE(err.find(dir + "/no/such/f.png"), std::string::npos) << err;
}

TEST(RenderCommand, RejectsAnUnknownScene) {
  const std::string dir = testing::testDirectory("render_");
  const auto [code, err] = testing::runGlissade("render --scene no-such-scene --out " + dir + "/f.png");
  EXPECT_EQ(code, 2);
  EXPECT_NE(err.find("no-such-scene"), std::string::npos) << err;
}

TEST(RunCommand, RenderEveryWritesOneFrameEveryNTicksAndTheStart) {
  const std::string dir = testing::testDirectory("render_");
  const auto [code, err] = testing::runGlissade("run --scene ch1-waypoints --duration 0.5 --render-every 100 "
                                                "--render-width 320 --render-height 240 --out " + dir);
  ASSERT_EQ(code, 0) << err;
  // 0.5 s at 500 Hz is 250 ticks: frames at ticks 0 (the start), 100 and 200
  int frames = 0;
  for (const auto& entry : std::filesystem::directory_iterator(dir + "/frames")) {
    EXPECT_EQ(testing::pngSize(entry.path().string()), std::make_pair(320, 240)) << entry.path();
    ++frames;
  }
  EXPECT_EQ(frames, 3);
  EXPECT_TRUE(std::filesystem::exists(dir + "/frames/0000100.png"));
  std::ifstream summary_file(dir + "/summary.json");
  const nlohmann::json summary = nlohmann::json::parse(summary_file);
  EXPECT_EQ(summary["frames"], 3);
  // which OpenGL drew: EGL, the default
  EXPECT_EQ(summary["gl"]["backend"].get<std::string>().rfind("egl-", 0), 0u) << summary["gl"];
  EXPECT_FALSE(summary["gl"]["renderer"].get<std::string>().empty());
}

TEST(RenderCommand, SaysWhichOpenGlDrewTheFrame) {
  const std::string dir = testing::testDirectory("render_");
  const auto [code, out] = testing::runGlissadeOut("render --scene ch3-zones --width 200 --height 150 "
                                                   "--out " + dir + "/f.png");
  ASSERT_EQ(code, 0);
  EXPECT_NE(out.find("wrote " + dir + "/f.png (200x150, drawn by egl-"), std::string::npos) << out;
}

// glvnd's libEGL with no vendor library: EGL is there but opens no display
const std::string kNoEglVendor = "__EGL_VENDOR_LIBRARY_FILENAMES=/nonexistent/glissade-test.json ";

TEST(RenderCommand, FallsBackToOsmesaAndSaysWhyWhenEglCannotStart) {
  const std::string dir = testing::testDirectory("render_");
  const auto [code, out] = testing::runShell(kNoEglVendor + GLISSADE_BINARY +
                                             " render --scene ch3-zones --out " + dir + "/f.png 2>&1");
  ASSERT_EQ(code, 0) << out;
  EXPECT_NE(out.find("drawn by osmesa"), std::string::npos) << out;
  EXPECT_NE(out.find("EGL could not start: "), std::string::npos) << out;
  EXPECT_EQ(testing::pngSize(dir + "/f.png"), std::make_pair(640, 480));
}

TEST(RenderCommand, WithGlEglFailsClearlyWhenEglCannotStart) {
  const std::string dir = testing::testDirectory("render_");
  const auto [code, err] = testing::runShell(kNoEglVendor + GLISSADE_BINARY +
                                             " render --gl egl --scene ch3-zones --out " + dir +
                                             "/f.png 2>&1 >/dev/null");
  EXPECT_EQ(code, 2);
  EXPECT_NE(err.find("--gl egl): EGL could not start: "), std::string::npos) << err;
  EXPECT_FALSE(std::filesystem::exists(dir + "/f.png"));
}

TEST(RenderCommand, RejectsAnUnknownGl) {
  const std::string dir = testing::testDirectory("render_");
  const auto [code, err] = testing::runGlissade("render --gl glx --out " + dir + "/f.png");
  EXPECT_EQ(code, 2);
  EXPECT_NE(err.find("--gl: glx: expected auto (EGL, else OSMesa), egl or osmesa"), std::string::npos) << err;
}

TEST(RunCommand, RenderEveryRejectsANegativeCount) {
  const std::string dir = testing::testDirectory("render_");
  const auto [code, err] = testing::runGlissade("run --scene ch1-waypoints --duration 0.1 --render-every -3 --out " + dir);
  EXPECT_EQ(code, 2);
  EXPECT_NE(err.find("--render-every: -3"), std::string::npos) << err;
  EXPECT_FALSE(std::filesystem::exists(dir + "/trace.csv"));  // rejected before any output
}

}  // namespace
}  // namespace glissade
