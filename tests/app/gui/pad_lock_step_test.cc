// The control loop in lock-step with a virtual-gamepad script: each horizon is the script's next
// row or a frame's worth (1/60 s) past the loop's time, whichever comes first; the loop ticks
// exactly to it; the row taken there is the script's state at the next tick; and a loop that
// finished short of its horizon has a row due only when asked for.
#include "gui/pad_lock_step.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <chrono>
#include <fstream>
#include <memory>
#include <string>
#include <vector>

#include "glissade/scene/scene.h"
#include "glissade/scene/scene_scans.h"
#include "test_directory.h"

namespace glissade {
namespace {

// A script of rows closer together than a frame (0.05 and 0.052 s), and further apart (0.2 s).
PadLockStep lockStepOverRows(PadLockStep::WhenFinished when_finished) {
  const std::string path = glissade::testing::freshTestDirectory() + "/rows.csv";
  std::ofstream(path) << "t,leftx\n"
                         "0.0,0\n"
                         "0.05,0.5\n"
                         "0.052,-0.5\n"
                         "0.2,1\n";
  return PadLockStep(VirtualGamepadScript::load(path), when_finished);
}

// ch3-zones (500 Hz) integrated exactly, in lock-step, stopping at `stop_at` (0: never).
std::unique_ptr<ControlLoop> lockStepLoop(double stop_at) {
  SimulationOptions options;
  options.dynamics = Dynamics::kKinematic;
  return std::make_unique<ControlLoop>(loadSceneWithScans(resolveScenePath("ch3-zones")), options, "",
                                       stop_at, true);
}

// Calls reachHorizon() until a row is due or the loop has finished (a waiting bound of 10 s,
// not a timing assertion); returns whether a row is due.
bool reachHorizonPatiently(PadLockStep* lock_step, ControlLoop* loop, ViewSnapshot* view,
                           ControlStats* stats) {
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(10);
  while (!lock_step->reachHorizon(loop, view, stats)) {
    if (stats->finished || std::chrono::steady_clock::now() > deadline) return false;
  }
  return true;
}

TEST(PadLockStep, HorizonsStopAtEachRowAndNeverRunMoreThanAFrameAhead) {
  PadLockStep lock_step = lockStepOverRows(PadLockStep::WhenFinished::kSkipRow);
  std::unique_ptr<ControlLoop> loop = lockStepLoop(0.0);
  const double period = loop->scene().period();
  lock_step.restart();
  loop->start();
  ViewSnapshot view;
  ControlStats stats;
  std::vector<double> horizons;
  double previous = 0.0;
  while (horizons.empty() || horizons.back() < 0.25) {
    ASSERT_TRUE(reachHorizonPatiently(&lock_step, loop.get(), &view, &stats));
    // the loop ticked exactly up to the horizon: to the first tick at or past it (within
    // half a period), none beyond
    EXPECT_GE(view.t + 0.5 * period, previous);
    EXPECT_LT(view.t, previous + 0.5 * period);
    // the row taken is the script's state at the next tick
    EXPECT_EQ(lock_step.row().axis(PadAxis::kLeftX),
              lock_step.script().at(view.t + 0.5 * period).axis(PadAxis::kLeftX));
    lock_step.advanceHorizon(loop.get());
    const double next_row = lock_step.script().nextRowAfter(view.t + 0.5 * period);
    EXPECT_DOUBLE_EQ(lock_step.horizon(), std::min(view.t + PadLockStep::kMaxAdvance, next_row));
    EXPECT_GT(lock_step.horizon(), view.t);
    EXPECT_LE(lock_step.horizon() - view.t, 1.0 / 60.0 + 1e-12);
    previous = lock_step.horizon();
    horizons.push_back(previous);
  }
  loop->stop();
  // every row's time is a horizon of its own, so that each row takes effect at its tick
  for (double row : {0.05, 0.052, 0.2}) {
    EXPECT_NE(std::find(horizons.begin(), horizons.end(), row), horizons.end()) << row;
  }
  // and at most a frame apart in between: 0.2 s from 0.052 s in 1/60 s steps
  EXPECT_GE(horizons.size(), 3u + 9u);
}

TEST(PadLockStep, AFinishedLoopShortOfItsHorizonHasARowDueOnlyWhenAsked) {
  for (const PadLockStep::WhenFinished when :
       {PadLockStep::WhenFinished::kSkipRow, PadLockStep::WhenFinished::kApplyRow}) {
    PadLockStep lock_step = lockStepOverRows(when);
    // stopping at 0.01 s, short of the first horizon (1/60 s)
    std::unique_ptr<ControlLoop> loop = lockStepLoop(0.01);
    lock_step.restart();
    EXPECT_FALSE(lock_step.due());
    EXPECT_EQ(lock_step.horizon(), 0.0);
    loop->start();
    ViewSnapshot view;
    ControlStats stats;
    ASSERT_TRUE(reachHorizonPatiently(&lock_step, loop.get(), &view, &stats));
    EXPECT_EQ(view.t, 0.0);
    lock_step.advanceHorizon(loop.get());
    EXPECT_DOUBLE_EQ(lock_step.horizon(), 1.0 / 60.0);
    const bool due = reachHorizonPatiently(&lock_step, loop.get(), &view, &stats);
    EXPECT_TRUE(stats.finished);
    EXPECT_NEAR(view.t, 0.01, 1e-9);
    EXPECT_EQ(due, when == PadLockStep::WhenFinished::kApplyRow);
    EXPECT_EQ(lock_step.due(), due);
    // not due: the horizon stays; due: it moves on from the loop's time
    lock_step.advanceHorizon(loop.get());
    EXPECT_DOUBLE_EQ(lock_step.horizon(), due ? std::min(view.t + 1.0 / 60.0, 0.05) : 1.0 / 60.0);
    loop->stop();
    // a new loop: no row due, the horizon back at 0
    lock_step.restart();
    EXPECT_FALSE(lock_step.due());
    EXPECT_EQ(lock_step.horizon(), 0.0);
  }
}

}  // namespace
}  // namespace glissade
