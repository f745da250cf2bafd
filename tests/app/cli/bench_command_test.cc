// `glissade bench --json`: every scene docs/performance.md's table reports is measured,
// including ch3-zones with the scanned tabletop (its table split by the scan pipeline's
// decomposition into hull obstacles). No timing is asserted: the figures depend on the machine.
#include <gtest/gtest.h>

#include <string>

#include <nlohmann/json.hpp>

#include "app/run_glissade.h"

namespace glissade {
namespace {

TEST(BenchCommand, MeasuresEveryReportedSceneIncludingTheScannedTabletop) {
  const auto [code, out] = testing::runGlissadeOut("bench --duration 0.2 --json");
  ASSERT_EQ(code, 0) << out;
  const nlohmann::json r = nlohmann::json::parse(out);
  for (const char* scene : {"ch3-zones", "ch3-zones+100far", "ch3-zones+scan", "ch3-zones+scan+100far",
                            "ch1-waypoints", "ch1-waypoints+100far"}) {
    ASSERT_TRUE(r["tick_us"].contains(scene)) << scene;
    const nlohmann::json& t = r["tick_us"][scene];
    EXPECT_GT(t["ticks"].get<int>(), 50) << scene;  // 0.2 s at 500 Hz: 100 ticks
    EXPECT_GT(t["p50"].get<double>(), 0.0) << scene;
    EXPECT_LE(t["p50"].get<double>(), t["p99"].get<double>()) << scene;
  }
  // the table became many convex parts (HACD), which replaced it among the scene's obstacles
  const nlohmann::json& scan = r["scanned_tabletop"];
  EXPECT_GE(scan["parts"].get<int>(), 8);
  EXPECT_LE(scan["parts"].get<int>(), 32);
  EXPECT_EQ(scan["obstacles"].get<int>(), scan["parts"].get<int>() + 2);  // with the crate and the bottle
  EXPECT_GT(r["realtime_factor"].get<double>(), 0.0);
  EXPECT_GT(r["realtime_factor_traced"].get<double>(), 0.0);
  EXPECT_GT(r["far_obstacles_ratio"].get<double>(), 0.0);
}

}  // namespace
}  // namespace glissade
