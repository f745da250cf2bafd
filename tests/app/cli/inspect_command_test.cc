// `glissade inspect`: the JSON a user reads, and exit code 2 with a clear message on bad input.
#include "cli/inspect_command.h"

#include <gtest/gtest.h>

#include <array>
#include <cstdio>
#include <string>

#include "app/run_glissade.h"
#include "glissade/io/input_error.h"

namespace glissade {
namespace {

TEST(Inspect, ReportsTheRequiredKeysInSiUnits) {
  InspectOptions options;
  options.robot = "ur5";
  options.q = {0.2, -1.2, 1.6, -1.5, 0.16, 0.0};
  const nlohmann::json j = inspect(options);
  ASSERT_TRUE(j.contains("ee"));
  EXPECT_EQ(j["ee"]["position"].size(), 3u);
  EXPECT_EQ(j["ee"]["quaternion"].size(), 4u);
  const auto& quat = j["ee"]["quaternion"];
  double norm2 = 0;
  for (const auto& c : quat) norm2 += c.get<double>() * c.get<double>();
  EXPECT_NEAR(norm2, 1.0, 1e-12);
  ASSERT_TRUE(j["points"].is_array());
  EXPECT_GT(j["points"].size(), 20u);
  for (const char* key : {"link", "position", "radius", "obstacle", "distance", "normal"}) {
    EXPECT_TRUE(j["points"][0].contains(key)) << key;
  }
  // theta5 = 0.16 is 0.01 rad outside the wrist band: a singularity limitation
  ASSERT_TRUE(j["limitations"].is_array());
  bool wrist = false;
  for (const auto& l : j["limitations"]) {
    wrist = wrist || (l["source"] == "singularity" && l["vector"].size() == 6);
  }
  EXPECT_TRUE(wrist);
  EXPECT_GT(j["condition_number"].get<double>(), 1.0);
}

TEST(Inspect, FiltersACommandIntoTheWristSingularity) {
  InspectOptions options;
  options.robot = "ur5";
  options.q = {0.2, -1.2, 1.6, -1.5, 0.16, 0.0};
  options.command = {0.05, 0, 0, 0, 0.3, 0};
  options.mode = "tr-tr";
  const nlohmann::json j = inspect(options);
  EXPECT_EQ(j["command"]["status"], "sliding");
  EXPECT_GE(j["command"]["qd"][4].get<double>(), -1e-9);  // theta5 > 0 does not decrease
}

TEST(Inspect, JacoTranslationOnly) {
  InspectOptions options;
  options.robot = "jaco3";
  options.q = {0.0, 3.0, 3.1};
  const nlohmann::json j = inspect(options);
  for (const auto& l : j["limitations"]) EXPECT_EQ(l["vector"].size(), 3u);
  EXPECT_EQ(j["joints"].size(), 3u);
}

TEST(Inspect, BadOptionsAreInputErrors) {
  InspectOptions options;
  options.q = {0.1, 0.2};
  EXPECT_THROW(inspect(options), InputError);
  options.q.clear();
  options.mode = "sliding";
  EXPECT_THROW(inspect(options), InputError);
  options.mode = "tr-tr";
  options.robot = "no_such_robot";
  EXPECT_THROW(inspect(options), InputError);
}

using testing::runGlissade;

TEST(InspectCli, BadArgumentsExitWithCode2AndSayWhy) {
  auto [code, err] = runGlissade("inspect --robot ur5 --q 1,2");
  EXPECT_EQ(code, 2);
  EXPECT_NE(err.find("--q: 2 values: expected 6 joint positions for ur5"), std::string::npos) << err;
  std::tie(code, err) = runGlissade("inspect --robot ur5 --q a,b,c,d,e,f");
  EXPECT_EQ(code, 2);
  EXPECT_FALSE(err.empty());
  std::tie(code, err) = runGlissade("inspect --mode bogus");
  EXPECT_EQ(code, 2);
  EXPECT_NE(err.find("--mode: bogus: expected"), std::string::npos) << err;
  std::tie(code, err) = runGlissade("inspect --robot ur5 --q nan,0,0,0,0,0");
  EXPECT_EQ(code, 2);
  EXPECT_NE(err.find("expected a finite joint position"), std::string::npos) << err;
  std::tie(code, err) = runGlissade("frobnicate");
  EXPECT_EQ(code, 2);
  std::tie(code, err) = runGlissade("inspect --robot ur5");
  EXPECT_EQ(code, 0) << err;
}

}  // namespace
}  // namespace glissade
