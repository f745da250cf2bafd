// The trial's measures from hand-made ticks: the clock, target times, contacts, activations,
// stuck time and path length, each against the numbers the ticks imply.
#include "study/trial_meter.h"

#include <gtest/gtest.h>

namespace glissade::study {
namespace {

SimulationStep tick(double t, double x, double command, double executed, int target,
                    FilterStatus status = FilterStatus::kFree, int contacts = 0) {
  SimulationStep s;
  s.t = t;
  s.v_user = VectorT::Zero(3);
  s.v_user[0] = command;
  s.v_executed = VectorT::Zero(3);
  s.v_executed[0] = executed;
  s.X_W_E.translation() = Eigen::Vector3d(x, 0, 0);
  s.target = target;
  s.status = status;
  s.contact_onsets = contacts;
  return s;
}

TEST(TrialMeterTest, TheClockRunsFromTheFirstCommandToTheLastTarget) {
  const double dt = 0.002;
  TrialMeter meter(2);
  // 0.1 s of waiting: no command, the clock does not run
  double t = 0, x = 0.3;
  for (int i = 0; i < 50; ++i) EXPECT_FALSE(meter.observe(tick(t += dt, x, 0, 0, 0), dt).clock_started);
  EXPECT_FALSE(meter.measures().started);
  // then 1 s at 0.1 m/s, reaching target 0 at 0.4 s and target 1 at 1.0 s
  const double t0 = t;
  bool started = false;
  for (int i = 1; i <= 500; ++i) {
    t += dt;
    x += 0.1 * dt;
    const int target = i >= 500 ? 2 : i >= 200 ? 1 : 0;
    const TrialTickEvents e = meter.observe(tick(t, x, 0.1, 0.1, target), dt);
    if (i == 1) started = e.clock_started;
    if (i == 200) {
      EXPECT_EQ(e.targets_reached, 1);
    }
    if (i == 500) {
      EXPECT_TRUE(e.completed);
    }
  }
  EXPECT_TRUE(started);
  const TrialMeasures& m = meter.measures();
  EXPECT_TRUE(m.completed);
  EXPECT_NEAR(m.t_start, t0, 1e-12);
  EXPECT_NEAR(m.completion_time, 1.0, 1e-9);
  ASSERT_EQ(m.target_times.size(), 2u);
  EXPECT_NEAR(m.target_times[0], 0.4, 1e-9);
  EXPECT_NEAR(m.target_times[1], 1.0, 1e-9);
  EXPECT_NEAR(m.path_length, 0.1, 1e-9);  // 1 s at 0.1 m/s (the first tick's move included)
  EXPECT_EQ(m.stuck_time, 0.0);
  // after the end nothing more counts
  meter.observe(tick(t + dt, x + 1.0, 0.1, 0.0, 2, FilterStatus::kSliding, 1), dt);
  EXPECT_EQ(meter.measures().contacts, 0);
  EXPECT_NEAR(meter.measures().path_length, 0.1, 1e-9);
}

TEST(TrialMeterTest, StuckTimeActivationsAndContacts) {
  const double dt = 0.01;
  TrialMeter meter(1);
  double t = 0;
  // 0.5 s free, 0.3 s held by a limitation and barely moving (stuck), 0.2 s sliding at half speed
  for (int i = 0; i < 50; ++i) meter.observe(tick(t += dt, 0, 0.1, 0.1, 0), dt);
  for (int i = 0; i < 30; ++i) {
    meter.observe(tick(t += dt, 0, 0.1, 0.005, 0, FilterStatus::kSliding, i == 0 ? 1 : 0), dt);
  }
  for (int i = 0; i < 20; ++i) meter.observe(tick(t += dt, 0, 0.1, 0.05, 0, FilterStatus::kSliding), dt);
  // let go for one tick and held again: the same activation (debounced)...
  meter.observe(tick(t += dt, 0, 0.1, 0.1, 0), dt);
  EXPECT_FALSE(meter.observe(tick(t += dt, 0, 0.1, 0.1, 0, FilterStatus::kSliding), dt).activation_onset);
  // ...free for 0.2 s, then held again: a second activation
  for (int i = 0; i < 20; ++i) meter.observe(tick(t += dt, 0, 0.1, 0.1, 0), dt);
  const TrialTickEvents again = meter.observe(tick(t += dt, 0, 0.1, 0.1, 0, FilterStatus::kBlocked), dt);
  EXPECT_TRUE(again.activation_onset);
  const TrialMeasures& m = meter.measures();
  EXPECT_NEAR(m.stuck_time, 0.3, 1e-9);
  EXPECT_EQ(m.activations, 2);
  EXPECT_EQ(m.contacts, 1);
  EXPECT_FALSE(m.completed);
  EXPECT_LT(m.completion_time, 0.0);
  // a slow command is not "stuck": it asks for almost nothing
  TrialMeter slow(1);
  for (int i = 0; i < 10; ++i) slow.observe(tick(0.01 * (i + 1), 0, 0.005, 0.0, 0), dt);
  EXPECT_EQ(slow.measures().stuck_time, 0.0);
}

}  // namespace
}  // namespace glissade::study
