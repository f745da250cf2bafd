// The GUI's control thread: exact tick counts to the stop time, the command reaching the arm,
// pause and single step, settings and resets taking effect, and the trace it writes.
#include "gui/control_loop.h"

#include <gtest/gtest.h>

#include <chrono>
#include <cerrno>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <functional>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

#include "glissade/io/input_error.h"
#include "glissade/scene/scene.h"
#include "glissade/scene/scene_scans.h"
#include "test_directory.h"

namespace glissade {
namespace {

using namespace std::chrono_literals;

constexpr double kPeriod = 0.002;  // ch3-zones runs at 500 Hz [s]

// A fresh directory for the running test (ctest runs tests in parallel).
using glissade::testing::freshTestDirectory;

// The scene every test runs, integrated exactly (no Bullet dynamics) for determinism.
Scene zones() { return loadSceneWithScans(resolveScenePath("ch3-zones")); }

SimulationOptions kinematic(FilterMode mode = FilterMode::kTrTr) {
  SimulationOptions options;
  options.dynamics = Dynamics::kKinematic;
  options.mode = mode;
  return options;
}

ControlStats statsOf(const ControlLoop& loop) {
  ControlStats stats;
  loop.read(nullptr, nullptr, nullptr, &stats);
  return stats;
}

// Polls the loop's statistics until `done` holds; false after a generous timeout (a waiting
// bound, not a timing assertion).
bool waitFor(const ControlLoop& loop, const std::function<bool(const ControlStats&)>& done) {
  const auto deadline = std::chrono::steady_clock::now() + 10s;
  while (std::chrono::steady_clock::now() < deadline) {
    if (done(statsOf(loop))) return true;
    std::this_thread::sleep_for(1ms);
  }
  return done(statsOf(loop));
}

// Pauses the loop and waits until the loop reports it holds (no tick is then in flight).
void pauseAndSettle(ControlLoop* loop) {
  loop->setPaused(true);
  ASSERT_TRUE(waitFor(*loop, [](const ControlStats& s) { return s.paused; }));
}

// trace.csv as a header and rows of fields.
struct Csv {
  std::vector<std::string> header;
  std::vector<std::vector<std::string>> rows;

  int column(const std::string& name) const {
    for (std::size_t i = 0; i < header.size(); ++i) {
      if (header[i] == name) return static_cast<int>(i);
    }
    ADD_FAILURE() << "no column " << name;
    return 0;
  }
  double number(std::size_t row, const std::string& name) const {
    return std::stod(rows.at(row).at(column(name)));
  }
  std::string text(std::size_t row, const std::string& name) const {
    return rows.at(row).at(column(name));
  }
};

std::vector<std::string> splitFields(const std::string& line) {
  std::vector<std::string> fields;
  std::stringstream in(line);
  std::string field;
  while (std::getline(in, field, ',')) fields.push_back(field);
  return fields;
}

Csv readCsv(const std::string& path) {
  Csv csv;
  std::ifstream in(path);
  EXPECT_TRUE(in) << path;
  std::string line;
  if (std::getline(in, line)) csv.header = splitFields(line);
  while (std::getline(in, line)) {
    if (line.empty()) continue;
    csv.rows.push_back(splitFields(line));
    EXPECT_EQ(csv.rows.back().size(), csv.header.size()) << path << " row " << csv.rows.size();
  }
  return csv;
}

TEST(ControlLoop, RunsExactlyToTheStopTime) {
  const std::string trace = freshTestDirectory() + "/trace.csv";
  {
    ControlLoop loop(zones(), kinematic(), trace, 0.4);
    loop.start();
    ASSERT_TRUE(waitFor(loop, [](const ControlStats& s) { return s.finished; }));
    loop.stop();
    loop.stop();  // idempotent

    ViewSnapshot view;
    PanelSnapshot panel;
    ControlStats stats;
    loop.read(&view, &panel, nullptr, &stats);
    EXPECT_TRUE(stats.finished);
    EXPECT_EQ(stats.ticks, 200);
    EXPECT_EQ(stats.attempts, 1);
    // the last tick's state is what the view and panel show
    EXPECT_NEAR(view.t, 0.4, 1e-9);
    EXPECT_NEAR(panel.t, 0.4, 1e-9);
    EXPECT_EQ(panel.ticks, 200);

    const nlohmann::json summary = loop.summary();
    EXPECT_EQ(summary["ticks"], 200);
    EXPECT_NEAR(summary["simulated_time_s"].get<double>(), 0.4, 1e-9);
    EXPECT_NEAR(summary["control_period_s"].get<double>(), kPeriod, 1e-15);
    EXPECT_EQ(summary["attempts"], 1);
    EXPECT_EQ(summary["mode"], "tr-tr");
    EXPECT_EQ(summary["scene"], "ch3-zones");
  }
  // the trace is complete once the loop is gone: one row per tick, none skipped
  const Csv csv = readCsv(trace);
  ASSERT_FALSE(csv.header.empty());
  EXPECT_EQ(csv.header.front(), "t");
  EXPECT_EQ(csv.header.back(), "mode");
  ASSERT_EQ(csv.rows.size(), 200u);
  for (std::size_t k = 0; k < csv.rows.size(); ++k) {
    EXPECT_NEAR(csv.number(k, "t"), (k + 1) * kPeriod, 1e-9) << "row " << k;
  }
  EXPECT_NEAR(csv.number(199, "t"), 0.4, 1e-9);
}

TEST(ControlLoop, TraceIsCompleteOnceStopped) {
  // a stopped loop's outputs are final: summary() and trace.csv agree before the loop is gone
  const std::string trace = freshTestDirectory() + "/trace.csv";
  ControlLoop loop(zones(), kinematic(), trace, 0.4);
  loop.start();
  ASSERT_TRUE(waitFor(loop, [](const ControlStats& s) { return s.finished; }));
  loop.stop();
  const Csv csv = readCsv(trace);
  EXPECT_EQ(csv.rows.size(), 200u);
  if (!csv.rows.empty()) {
    EXPECT_NEAR(std::stod(csv.rows.back().front()), 0.4, 1e-9);
  }
}

TEST(ControlLoop, ATraceThatCannotBeWrittenIsReportedByStop) {
  // trace.csv on a full disk (/dev/full): stop() names the file and the error, once
  const std::string dir = freshTestDirectory();
  const std::string trace = dir + "/trace.csv";
  std::filesystem::create_symlink("/dev/full", trace);
  ControlLoop loop(zones(), kinematic(), trace, 0.4);
  loop.start();
  ASSERT_TRUE(waitFor(loop, [](const ControlStats& s) { return s.finished; }));
  try {
    loop.stop();
    ADD_FAILURE() << "stop() did not report the trace";
  } catch (const std::runtime_error& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find(trace), std::string::npos) << what;
    EXPECT_NE(what.find(std::strerror(ENOSPC)), std::string::npos) << what;
  }
  EXPECT_NO_THROW(loop.stop());  // reported once
  EXPECT_EQ(statsOf(loop).ticks, 200);
}

TEST(ControlLoop, CommandMovesTheToolAlongIt) {
  const std::string trace = freshTestDirectory() + "/trace.csv";
  Vector6d V_W_user = Vector6d::Zero();
  V_W_user[0] = 0.05;  // +x [m/s]
  Eigen::Vector3d p_W_start, p_W_end;
  {
    // in lock-step, so that the one command given stays valid however the threads run
    ControlLoop loop(zones(), kinematic(), trace, 0.2, true);
    ViewSnapshot view;
    loop.read(&view, nullptr, nullptr, nullptr);
    p_W_start = view.X_W_E.translation();
    loop.setCommand(V_W_user);
    loop.setHorizon(1.0);
    loop.start();
    ASSERT_TRUE(waitFor(loop, [](const ControlStats& s) { return s.finished; }));
    loop.stop();
    loop.read(&view, nullptr, nullptr, nullptr);
    p_W_end = view.X_W_E.translation();
    EXPECT_EQ(view.V_W_user, V_W_user);
  }
  // 0.2 s at 5 cm/s: about 1 cm along +x, little elsewhere
  const Eigen::Vector3d d = p_W_end - p_W_start;
  EXPECT_GT(d.x(), 0.5 * 0.01) << d.transpose();
  EXPECT_LT(d.x(), 1.5 * 0.01) << d.transpose();
  EXPECT_LT(std::abs(d.y()), 0.2 * d.x()) << d.transpose();
  EXPECT_LT(std::abs(d.z()), 0.2 * d.x()) << d.transpose();

  // the trace says the same: every tick had the command, and the tool went along +x
  const Csv csv = readCsv(trace);
  ASSERT_EQ(csv.rows.size(), 100u);
  for (std::size_t k = 0; k < csv.rows.size(); ++k) {
    ASSERT_EQ(csv.number(k, "user_vx"), 0.05) << "row " << k;
    ASSERT_EQ(csv.number(k, "user_vy"), 0.0) << "row " << k;
  }
  EXPECT_NEAR(csv.number(99, "ee_x"), p_W_end.x(), 1e-6);
  EXPECT_GT(csv.number(99, "ee_x"), csv.number(0, "ee_x"));
}

TEST(ControlLoop, PauseStopsTheClockAndSingleStepRunsOneTick) {
  ControlLoop loop(zones(), kinematic(), "", 0.0);
  loop.start();
  ASSERT_TRUE(waitFor(loop, [](const ControlStats& s) { return s.ticks >= 20; }));
  pauseAndSettle(&loop);

  // paused: the simulated time and the tick count stand still
  const ControlStats a = statsOf(loop);
  const double t_a = loop.summary()["simulated_time_s"].get<double>();
  std::this_thread::sleep_for(50ms);
  const ControlStats b = statsOf(loop);
  const double t_b = loop.summary()["simulated_time_s"].get<double>();
  EXPECT_TRUE(a.paused);
  EXPECT_EQ(a.ticks, b.ticks);
  EXPECT_EQ(t_a, t_b);
  EXPECT_NEAR(t_a, a.ticks * kPeriod, 1e-9);

  // each single step runs exactly one tick of one period
  long ticks = b.ticks;
  double t = t_b;
  for (int i = 0; i < 7; ++i) {
    loop.singleStep();
    ASSERT_TRUE(waitFor(loop, [&](const ControlStats& s) { return s.ticks > ticks; })) << i;
    std::this_thread::sleep_for(20ms);  // and no more follow
    const ControlStats s = statsOf(loop);
    EXPECT_EQ(s.ticks, ticks + 1) << i;
    EXPECT_TRUE(s.paused) << i;
    const nlohmann::json summary = loop.summary();
    EXPECT_NEAR(summary["simulated_time_s"].get<double>(), t + kPeriod, 1e-12) << i;
    EXPECT_EQ(summary["ticks"], ticks + 1) << i;
    ticks = s.ticks;
    t = summary["simulated_time_s"].get<double>();
  }

  // resumed: the clock runs again
  loop.setPaused(false);
  EXPECT_TRUE(waitFor(loop, [&](const ControlStats& s) { return s.ticks >= ticks + 20; }));
  EXPECT_FALSE(statsOf(loop).paused);
  loop.stop();
}

TEST(ControlLoop, SnapshotsShowTheTickASingleStepRan) {
  // stepping through a pause is for looking at each tick: the view and the panel must show
  // the tick just run, not the last one that happened to fall on the 100 Hz publishing rate
  ControlLoop loop(zones(), kinematic(), "", 0.0);
  loop.start();
  ASSERT_TRUE(waitFor(loop, [](const ControlStats& s) { return s.ticks >= 20; }));
  pauseAndSettle(&loop);
  for (int i = 0; i < 5; ++i) {
    const long before = statsOf(loop).ticks;
    loop.singleStep();
    ASSERT_TRUE(waitFor(loop, [&](const ControlStats& s) { return s.ticks > before; })) << i;
    ViewSnapshot view;
    PanelSnapshot panel;
    loop.read(&view, &panel, nullptr, nullptr);
    const nlohmann::json summary = loop.summary();
    EXPECT_NEAR(view.t, summary["simulated_time_s"].get<double>(), 1e-12) << "step " << i;
    EXPECT_NEAR(panel.t, summary["simulated_time_s"].get<double>(), 1e-12) << "step " << i;
    EXPECT_EQ(panel.ticks, summary["ticks"].get<long>()) << "step " << i;
  }
  // a reset applied by a single step shows the new attempt's first tick
  loop.reset();
  loop.singleStep();
  ASSERT_TRUE(waitFor(loop, [](const ControlStats& s) { return s.attempts == 2; }));
  std::this_thread::sleep_for(20ms);
  ViewSnapshot view;
  PanelHistory history(zones().robot.dof());
  loop.read(&view, nullptr, &history, nullptr);
  EXPECT_NEAR(view.t, kPeriod, 1e-12);
  EXPECT_EQ(history.clearance().size(), 1u);
  loop.stop();
}

TEST(ControlLoop, SettingsTakeEffectOnTheNextTicks) {
  const std::string trace = freshTestDirectory() + "/trace.csv";
  {
    ControlLoop loop(zones(), kinematic(FilterMode::kTrTr), trace, 0.0);
    EXPECT_EQ(loop.settings().mode, FilterMode::kTrTr);
    loop.start();
    ASSERT_TRUE(waitFor(loop, [](const ControlStats& s) { return s.ticks >= 10; }));
    ControlSettings settings = loop.settings();
    settings.mode = FilterMode::kVsd;
    loop.setSettings(settings);
    EXPECT_EQ(loop.settings(), settings);
    const long at = statsOf(loop).ticks;
    ASSERT_TRUE(waitFor(loop, [&](const ControlStats& s) { return s.ticks >= at + 20; }));
    loop.stop();
    EXPECT_EQ(loop.summary()["mode"], "vsd");
    PanelSnapshot panel;
    loop.read(nullptr, &panel, nullptr, nullptr);
    EXPECT_EQ(panel.mode, FilterMode::kVsd);
  }
  // the trace switches once, from tr-tr to vsd
  const Csv csv = readCsv(trace);
  ASSERT_GE(csv.rows.size(), 30u);
  EXPECT_EQ(csv.text(0, "mode"), "tr-tr");
  EXPECT_EQ(csv.text(csv.rows.size() - 1, "mode"), "vsd");
  int switches = 0;
  for (std::size_t k = 1; k < csv.rows.size(); ++k) {
    if (csv.text(k, "mode") != csv.text(k - 1, "mode")) ++switches;
  }
  EXPECT_EQ(switches, 1);
}

TEST(ControlLoop, ResetStartsANewAttemptAndKeepsTheOldTrace) {
  const std::string trace = freshTestDirectory() + "/trace.csv";
  long first_attempt_ticks = 0;
  {
    ControlLoop loop(zones(), kinematic(), trace, 0.0);
    ControlSettings settings = loop.settings();
    settings.mode = FilterMode::kVsd;
    loop.setSettings(settings);
    loop.start();
    ASSERT_TRUE(waitFor(loop, [](const ControlStats& s) { return s.ticks >= 100; }));
    // a reset applied by a single step, so that the new attempt's time is exact
    pauseAndSettle(&loop);
    first_attempt_ticks = statsOf(loop).ticks;
    EXPECT_NEAR(loop.summary()["simulated_time_s"].get<double>(), first_attempt_ticks * kPeriod,
                1e-9);
    loop.reset();
    loop.singleStep();
    ASSERT_TRUE(waitFor(loop, [&](const ControlStats& s) {
      return s.ticks > first_attempt_ticks;
    }));
    std::this_thread::sleep_for(20ms);
    const ControlStats stats = statsOf(loop);
    EXPECT_EQ(stats.attempts, 2);
    EXPECT_EQ(stats.ticks, first_attempt_ticks + 1);  // counted over all attempts
    const nlohmann::json summary = loop.summary();
    EXPECT_EQ(summary["attempts"], 2);
    EXPECT_EQ(summary["ticks"], 1);
    EXPECT_NEAR(summary["simulated_time_s"].get<double>(), kPeriod, 1e-12);
    // the panel's settings survive the reset
    EXPECT_EQ(summary["mode"], "vsd");
    EXPECT_EQ(loop.settings().mode, FilterMode::kVsd);

    // and the new attempt runs on when resumed
    loop.setPaused(false);
    ASSERT_TRUE(waitFor(loop, [&](const ControlStats& s) {
      return s.ticks >= first_attempt_ticks + 10;
    }));
    loop.stop();
  }
  // the first attempt's trace is kept beside the new one
  ASSERT_TRUE(std::filesystem::exists(trace + ".attempt1"));
  const Csv first = readCsv(trace + ".attempt1");
  ASSERT_EQ(first.rows.size(), static_cast<std::size_t>(first_attempt_ticks));
  EXPECT_NEAR(first.number(first.rows.size() - 1, "t"), first_attempt_ticks * kPeriod, 1e-9);
  const Csv second = readCsv(trace);
  EXPECT_EQ(second.header, first.header);
  ASSERT_GE(second.rows.size(), 10u);
  EXPECT_NEAR(second.number(0, "t"), kPeriod, 1e-9);
  EXPECT_EQ(second.text(0, "mode"), "vsd");
}

TEST(ControlLoop, ResetWhileRunningRestartsTheClock) {
  ControlLoop loop(zones(), kinematic(), "", 0.0);
  loop.start();
  ASSERT_TRUE(waitFor(loop, [](const ControlStats& s) { return s.ticks >= 200; }));
  loop.reset();
  ASSERT_TRUE(waitFor(loop, [](const ControlStats& s) { return s.attempts == 2; }));
  const long at_reset = statsOf(loop).ticks;
  ASSERT_TRUE(waitFor(loop, [&](const ControlStats& s) { return s.ticks >= at_reset + 10; }));
  pauseAndSettle(&loop);
  // the new attempt's clock counts only its own ticks
  const ControlStats stats = statsOf(loop);
  const nlohmann::json summary = loop.summary();
  EXPECT_EQ(summary["attempts"], 2);
  EXPECT_LE(summary["ticks"].get<long>(), stats.ticks - 200);
  EXPECT_NEAR(summary["simulated_time_s"].get<double>(),
              summary["ticks"].get<long>() * kPeriod, 1e-9);
  loop.stop();
}

TEST(ControlLoop, StopWithoutStartAndDestroyWhileRunning) {
  {
    ControlLoop loop(zones(), kinematic(), "", 0.0);
    loop.stop();  // never started
    EXPECT_EQ(statsOf(loop).ticks, 0);
    ViewSnapshot view;
    loop.read(&view, nullptr, nullptr, nullptr);
    EXPECT_EQ(view.t, 0.0);
    EXPECT_EQ(view.q.size(), zones().robot.dof());
  }
  {
    ControlLoop loop(zones(), kinematic(), "", 0.0);
    loop.start();
    loop.start();  // a second start is ignored
    ASSERT_TRUE(waitFor(loop, [](const ControlStats& s) { return s.ticks >= 5; }));
  }  // the destructor stops the thread
}

}  // namespace
}  // namespace glissade

namespace glissade {
namespace {

TEST(ControlLoop, LockStepTicksExactlyToTheHorizonAndWaits) {
  ControlLoop loop(zones(), kinematic(), "", 0.0, true);
  loop.start();
  // nothing runs before the first horizon
  std::this_thread::sleep_for(30ms);
  EXPECT_EQ(statsOf(loop).ticks, 0);
  loop.setHorizon(0.1);
  ASSERT_TRUE(loop.waitForHorizon(10s));
  ViewSnapshot view;
  loop.read(&view, nullptr, nullptr, nullptr);
  EXPECT_NEAR(view.t, 0.1, 1e-9);  // published where it stands
  std::this_thread::sleep_for(30ms);
  EXPECT_EQ(statsOf(loop).ticks, 50);  // and waits there
  loop.setHorizon(0.15);
  ASSERT_TRUE(loop.waitForHorizon(10s));
  EXPECT_EQ(statsOf(loop).ticks, 75);
  loop.stop();
}

TEST(ControlLoop, ACommandNotRenewedIsHeldStill) {
  const std::string trace = freshTestDirectory() + "/trace.csv";
  Vector6d V_W_user = Vector6d::Zero();
  V_W_user[0] = 0.05;
  ControlLoop loop(zones(), kinematic(), trace, 0.5);
  loop.setCommand(V_W_user);  // once, then never again: as if the main thread had stalled
  loop.start();
  ASSERT_TRUE(waitFor(loop, [](const ControlStats& s) { return s.finished; }));
  loop.stop();
  EXPECT_GT(statsOf(loop).stale_ticks, 0);
  // the last ticks, long after the command's time ran out, commanded nothing
  const Csv csv = readCsv(trace);
  ASSERT_EQ(csv.rows.size(), 250u);
  EXPECT_EQ(csv.number(249, "user_vx"), 0.0);
  EXPECT_EQ(csv.number(249, "exec_vx"), 0.0);
}

TEST(ControlLoop, AFailureOnTheControlThreadReachesStopNotTerminate) {
  const std::string dir = freshTestDirectory();
  ControlLoop loop(zones(), kinematic(), dir + "/trace.csv", 0.0);
  loop.start();
  ASSERT_TRUE(waitFor(loop, [](const ControlStats& s) { return s.ticks > 10; }));
  // the output directory goes away: the reset cannot keep the old trace
  std::filesystem::remove_all(dir);
  loop.reset();
  ASSERT_TRUE(waitFor(loop, [](const ControlStats& s) { return s.finished; }));
  try {
    loop.stop();
    FAIL() << "stop() did not report the failure";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find(dir + "/trace.csv"), std::string::npos) << e.what();
  }
  loop.stop();  // reported once; stopping again is quiet
}

}  // namespace
}  // namespace glissade
