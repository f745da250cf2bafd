// The adversarial sweep, small: the sliding and QP modes show none of the violations over seeded
// episodes that push into every kind of limitation (with dynamics), and the same sweep does find
// them where there is no filter, so it can fail. The report is the same whatever the threads.
#include "stress/stress_sweep.h"

#include <gtest/gtest.h>

namespace glissade {
namespace {

const ModeStress& modeOf(const StressReport& r, FilterMode mode) {
  for (const ModeStress& m : r.modes) {
    if (m.mode == mode) return m;
  }
  throw std::logic_error("mode not in the report");
}

TEST(StressSweep, TheSlidingAndQpModesNeverViolateAndTheSweepCanFail) {
  StressOptions options;
  options.episodes = 60;
  options.seed = 7;
  options.modes = {FilterMode::kTrTr, FilterMode::kTtRr, FilterMode::kQp, FilterMode::kStop,
                   FilterMode::kVsd, FilterMode::kOff};
  const StressReport r = runStress(options);
  std::printf("%s", stressTable(r).c_str());
  for (FilterMode mode : {FilterMode::kTrTr, FilterMode::kTtRr, FilterMode::kQp}) {
    const ModeStress& m = modeOf(r, mode);
    EXPECT_EQ(m.episodes, 60);
    EXPECT_EQ(m.penetrations, 0) << toString(mode) << ": worst " << m.worst_penetration << " m";
    EXPECT_EQ(m.joint_limit_violations, 0) << toString(mode) << ": worst " << m.worst_joint_excess << " rad";
    EXPECT_EQ(m.nan, 0) << toString(mode);
    EXPECT_EQ(m.speed_excess_ticks, 0) << toString(mode) << ": worst " << m.worst_speed_excess;
    EXPECT_EQ(m.garbage_moved, 0) << toString(mode);
    // starts inside an obstacle get out when told to
    EXPECT_GT(m.inside_starts, 0);
    EXPECT_EQ(m.inside_recovered, m.inside_starts) << toString(mode);
    // the episodes do push: a limitation shapes most ticks
    EXPECT_GT(m.limited_ticks, m.ticks / 2) << toString(mode);
  }
  EXPECT_GT(modeOf(r, FilterMode::kQp).past_limit_starts, 0);
  // without a filter the same commands run into the obstacles and past the limits
  const ModeStress& off = modeOf(r, FilterMode::kOff);
  EXPECT_GT(off.penetrations + off.joint_limit_violations, 5);
  ASSERT_FALSE(off.violating.empty());
  // an episode the sweep names violates again when run alone
  StressOptions alone = options;
  alone.episodes = 1;
  alone.first_episode = off.violating.back();
  alone.modes = {FilterMode::kOff};
  const ModeStress again = runStress(alone).modes[0];
  EXPECT_GT(again.penetrations + again.joint_limit_violations + again.speed_excess_ticks, 0)
      << "episode " << alone.first_episode;
  EXPECT_EQ(again.violating, std::vector<int>{alone.first_episode});
  for (FilterMode mode : {FilterMode::kTrTr, FilterMode::kTtRr, FilterMode::kQp}) {
    EXPECT_TRUE(modeOf(r, mode).violating.empty()) << toString(mode);
  }
  // the spring-damper adds its own push: faster than the command on some ticks
  EXPECT_GT(modeOf(r, FilterMode::kVsd).speed_excess_ticks, 0);
  // every mode holds still on NaN, infinite and huge commands
  for (const ModeStress& m : r.modes) EXPECT_EQ(m.garbage_moved, 0) << toString(m.mode);
}

TEST(StressSweep, TheReportDoesNotDependOnTheThreads) {
  StressOptions options;
  options.episodes = 8;
  options.seed = 3;
  options.modes = {FilterMode::kTrTr};
  options.threads = 1;
  nlohmann::json one = stressJson(runStress(options));
  options.threads = 3;
  nlohmann::json three = stressJson(runStress(options));
  one["sweep"].erase("wall_s");
  three["sweep"].erase("wall_s");
  EXPECT_EQ(one.dump(), three.dump());
  EXPECT_EQ(one["modes"]["tr-tr"]["episodes"], 8);
}

}  // namespace
}  // namespace glissade
