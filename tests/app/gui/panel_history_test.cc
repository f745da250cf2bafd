// The panel's plots: one sample per interval of simulated time, a bounded buffer, oldest first.
#include "gui/panel_history.h"

#include <gtest/gtest.h>

#include <cmath>

namespace glissade {
namespace {

// A snapshot of a 2-joint arm at time t [s] whose joint values encode `value`.
PanelSnapshot snapshotAt(double t, double value, double clearance = 0.1) {
  PanelSnapshot s;
  s.t = t;
  s.q = VectorQ::Zero(2);
  s.q[0] = value;
  s.q[1] = -value;
  s.min_clearance = clearance;
  return s;
}

TEST(PanelHistory, SamplesOncePerInterval) {
  // the control thread publishes every 2 ms for 1 s; the plot keeps one sample per 20 ms
  PanelHistory history(2, 600, 0.02);
  for (int k = 0; k <= 500; ++k) history.add(snapshotAt(k * 0.002, k));
  const int n = static_cast<int>(history.clearance().size());
  EXPECT_NEAR(n, 51, 1);
  ASSERT_EQ(history.joint(0).size(), history.clearance().size());
  ASSERT_EQ(history.joint(1).size(), history.clearance().size());
  // the samples are 20 ms (10 ticks) apart, and the first is the first snapshot
  EXPECT_FLOAT_EQ(history.joint(0).front(), 0.0f);
  for (int i = 1; i < n; ++i) {
    EXPECT_NEAR(history.joint(0)[i] - history.joint(0)[i - 1], 10.0f, 1.0f) << i;
    EXPECT_FLOAT_EQ(history.joint(1)[i], -history.joint(0)[i]) << i;
  }
}

TEST(PanelHistory, CapacityDropsTheOldestFirst) {
  PanelHistory history(2, 5, 0.02);
  for (int k = 0; k < 12; ++k) history.add(snapshotAt(k * 0.02, k));
  ASSERT_EQ(history.joint(0).size(), 5u);
  ASSERT_EQ(history.clearance().size(), 5u);
  // oldest first: samples 7..11, the last one last
  for (int i = 0; i < 5; ++i) EXPECT_FLOAT_EQ(history.joint(0)[i], 7.0f + i) << i;
  EXPECT_FLOAT_EQ(history.joint(0).back(), 11.0f);
  EXPECT_FLOAT_EQ(history.joint(1).back(), -11.0f);
}

TEST(PanelHistory, ClearEmptiesAndSamplesTheNextSnapshot) {
  PanelHistory history(2, 600, 0.02);
  for (int k = 0; k < 10; ++k) history.add(snapshotAt(0.5 + k * 0.02, k));
  history.clear();
  EXPECT_TRUE(history.clearance().empty());
  EXPECT_TRUE(history.joint(0).empty());
  EXPECT_TRUE(history.joint(1).empty());
  EXPECT_EQ(history.dof(), 2);
  // the first snapshot after clear() is sampled, whatever its time
  history.add(snapshotAt(0.002, 42.0));
  ASSERT_EQ(history.clearance().size(), 1u);
  EXPECT_FLOAT_EQ(history.joint(0).back(), 42.0f);
}

TEST(PanelHistory, ClearanceIsCappedForThePlot) {
  PanelHistory history(2, 600, 0.02);
  history.add(snapshotAt(0.00, 0.0, 1e9));   // nothing near
  history.add(snapshotAt(0.02, 0.0, 0.25));  // at the cap
  history.add(snapshotAt(0.04, 0.0, 0.1));
  history.add(snapshotAt(0.06, 0.0, -0.01));  // penetrating
  ASSERT_EQ(history.clearance().size(), 4u);
  EXPECT_FLOAT_EQ(history.clearance()[0], 0.25f);
  EXPECT_FLOAT_EQ(history.clearance()[1], 0.25f);
  EXPECT_FLOAT_EQ(history.clearance()[2], 0.1f);
  EXPECT_FLOAT_EQ(history.clearance()[3], -0.01f);
}

TEST(PanelHistory, TimeGoingBackwardsIsSampledAgainWithoutClear) {
  // a reset restarts the simulated time; even if nobody calls clear() the plot goes on
  PanelHistory history(2, 600, 0.02);
  for (int k = 0; k <= 50; ++k) history.add(snapshotAt(k * 0.02, k));  // to t = 1 s
  const std::size_t before = history.clearance().size();
  ASSERT_EQ(before, 51u);
  for (int k = 0; k <= 500; ++k) history.add(snapshotAt(k * 0.002, 1000.0 + k));
  // the restart's first snapshot and then one every 20 ms again, not silence until t > 1 s
  const std::size_t after = history.clearance().size() - before;
  EXPECT_NEAR(static_cast<double>(after), 51.0, 1.0);
  EXPECT_FLOAT_EQ(history.joint(0)[before], 1000.0f);
  EXPECT_FLOAT_EQ(history.joint(0).back(), 1500.0f);
}

TEST(PanelHistory, TimeGoingBackwardsAfterClearStartsAFreshSeries) {
  // the session's reset path: clear(), then the new attempt from t = 0
  PanelHistory history(2, 600, 0.02);
  for (int k = 0; k <= 50; ++k) history.add(snapshotAt(k * 0.02, k));
  history.clear();
  for (int k = 0; k <= 500; ++k) history.add(snapshotAt(k * 0.002, 1000.0 + k));
  EXPECT_NEAR(static_cast<double>(history.clearance().size()), 51.0, 1.0);
  EXPECT_FLOAT_EQ(history.joint(0).front(), 1000.0f);
  EXPECT_FLOAT_EQ(history.joint(0).back(), 1500.0f);
}

}  // namespace
}  // namespace glissade
