// The adversarial sweep, small: the sliding and QP modes show none of the violations over seeded
// episodes that push into every kind of limitation (with dynamics), and the same sweep does find
// them where there is no filter, so it can fail. The report is the same whatever the threads.
// An arm of one's own (a URDF with a lift and a two-finger gripper) is swept the same way.
#include "stress/stress_sweep.h"

#include <gtest/gtest.h>

#include <fstream>
#include <string>

#include "glissade/io/input_error.h"
#include "glissade/scene/robot_file.h"
#include "test_directory.h"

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
  // the worst cases name their episodes, which give them again when run alone: exactly, on one
  // thread as the sweep was (on several threads Bullet's contacts can change a worst case's
  // digits; docs/large-runs.md)
  StressOptions single = options;
  single.modes = {FilterMode::kOff};
  single.threads = 1;
  const ModeStress worst = runStress(single).modes[0];
  alone.threads = 1;
  ASSERT_GE(worst.worst_penetration_episode, 0);
  alone.first_episode = worst.worst_penetration_episode;
  EXPECT_EQ(runStress(alone).modes[0].worst_penetration, worst.worst_penetration);
  ASSERT_GE(worst.worst_joint_excess_episode, 0);
  alone.first_episode = worst.worst_joint_excess_episode;
  EXPECT_EQ(runStress(alone).modes[0].worst_joint_excess, worst.worst_joint_excess);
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

// A 4-joint arm as a description package has it: a turning column, a prismatic lift, two
// revolute joints, collision cylinders and boxes on every link, and below the hand two fingers on
// prismatic joints (one a mimic), carried as fixed geometry of the tip.
constexpr char kLiftArmUrdf[] = R"(<robot name="lift_arm">
  <link name="base"><collision><origin xyz="0 0 0.05"/><geometry><cylinder radius="0.08" length="0.1"/></geometry></collision></link>
  <link name="column"><collision><origin xyz="0 0 0.2"/><geometry><cylinder radius="0.05" length="0.3"/></geometry></collision></link>
  <link name="carriage"><collision><geometry><box size="0.12 0.12 0.08"/></geometry></collision></link>
  <link name="upper"><collision><origin xyz="0.15 0 0" rpy="0 1.5708 0"/><geometry><cylinder radius="0.04" length="0.3"/></geometry></collision></link>
  <link name="fore"><collision><origin xyz="0.12 0 0"/><geometry><box size="0.24 0.05 0.05"/></geometry></collision></link>
  <link name="hand"><collision><geometry><box size="0.04 0.08 0.04"/></geometry></collision></link>
  <link name="left"><collision><origin xyz="0.03 0 0"/><geometry><box size="0.05 0.01 0.02"/></geometry></collision></link>
  <link name="right"><collision><origin xyz="0.03 0 0"/><geometry><box size="0.05 0.01 0.02"/></geometry></collision></link>
  <joint name="turn" type="revolute"><parent link="base"/><child link="column"/><origin xyz="0 0 0.1"/>
    <axis xyz="0 0 1"/><limit lower="-2.5" upper="2.5" velocity="1.5" effort="80"/></joint>
  <joint name="lift" type="prismatic"><parent link="column"/><child link="carriage"/><origin xyz="0 0 0.3"/>
    <axis xyz="0 0 1"/><limit lower="0" upper="0.3" velocity="0.3" effort="400"/></joint>
  <joint name="shoulder" type="revolute"><parent link="carriage"/><child link="upper"/><origin xyz="0.06 0 0"/>
    <axis xyz="0 1 0"/><limit lower="-1.4" upper="1.4" velocity="1.5" effort="60"/></joint>
  <joint name="elbow" type="revolute"><parent link="upper"/><child link="fore"/><origin xyz="0.3 0 0"/>
    <axis xyz="0 1 0"/><limit lower="-2.2" upper="2.2" velocity="2" effort="30"/></joint>
  <joint name="wrist" type="fixed"><parent link="fore"/><child link="hand"/><origin xyz="0.26 0 0"/></joint>
  <joint name="finger_l" type="prismatic"><parent link="hand"/><child link="left"/><origin xyz="0.02 0.02 0"/>
    <axis xyz="0 1 0"/><limit lower="0" upper="0.03" velocity="0.1" effort="20"/></joint>
  <joint name="finger_r" type="prismatic"><parent link="hand"/><child link="right"/><origin xyz="0.02 -0.02 0"/>
    <axis xyz="0 -1 0"/><limit lower="0" upper="0.03" velocity="0.1" effort="20"/><mimic joint="finger_l"/></joint>
</robot>
)";

TEST(StressSweep, AnArmOfOnesOwnIsSweptAndTheReportNamesIt) {
  const std::string dir = glissade::testing::freshTestDirectory();
  const std::string urdf = dir + "/lift_arm.urdf";
  std::ofstream(urdf) << kLiftArmUrdf;
  UrdfOptions chain;
  chain.tip_link = "hand";
  chain.task_space = TaskSpace::kTranslation;
  StressOptions options;
  options.robots = {loadRobotFile(urdf, chain)};
  options.episodes = 30;
  options.seed = 11;
  options.episode_s = 0.6;
  options.modes = {FilterMode::kTrTr, FilterMode::kQp, FilterMode::kOff};
  const StressReport r = runStress(options);
  std::printf("%s", stressTable(r).c_str());
  EXPECT_EQ(r.robots, "lift_arm (4 joints, column to fore)");
  EXPECT_EQ(stressJson(r)["sweep"]["robots"], r.robots);
  EXPECT_NE(stressTable(r).find("robots: lift_arm (4 joints"), std::string::npos);
  for (FilterMode mode : {FilterMode::kTrTr, FilterMode::kQp}) {
    const ModeStress& m = modeOf(r, mode);
    EXPECT_EQ(m.episodes, 30);
    EXPECT_EQ(m.violations(), 0) << toString(mode) << ": worst penetration " << m.worst_penetration
                                 << " m, joint " << m.worst_joint_excess << ", speed " << m.worst_speed_excess;
    EXPECT_GT(m.limited_ticks, m.ticks / 3) << toString(mode);
    EXPECT_EQ(m.inside_recovered, m.inside_starts) << toString(mode);
  }
  // the same episodes without a filter run into the obstacles and past the limits, the lift's too
  const ModeStress& off = modeOf(r, FilterMode::kOff);
  EXPECT_GT(off.penetrations + off.joint_limit_violations, 3);

  // an arm whose only capsules are on the first link of its chain leaves nothing to place
  // obstacles beside: refused, naming it
  std::ofstream(dir + "/stub.urdf") << R"(<robot name="stub">
  <link name="base"/><link name="a"><collision><geometry><box size="0.1 0.1 0.1"/></geometry></collision></link>
  <link name="b"/><link name="tool"/>
  <joint name="j1" type="revolute"><parent link="base"/><child link="a"/><axis xyz="0 0 1"/>
    <limit lower="-1" upper="1" velocity="1" effort="10"/></joint>
  <joint name="j2" type="revolute"><parent link="a"/><child link="b"/><origin xyz="0 0 0.2"/><axis xyz="0 1 0"/>
    <limit lower="-1" upper="1" velocity="1" effort="10"/></joint>
  <joint name="j3" type="revolute"><parent link="b"/><child link="tool"/><origin xyz="0.2 0 0"/><axis xyz="0 1 0"/>
    <limit lower="-1" upper="1" velocity="1" effort="10"/></joint>
</robot>
)";
  StressOptions stub = options;
  stub.robots = {loadRobotFile(dir + "/stub.urdf", [] {
    UrdfOptions o;
    o.task_space = TaskSpace::kTranslation;
    return o;
  }())};
  try {
    runStress(stub);
    ADD_FAILURE() << "a robot with nothing to place obstacles beside was swept";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("stub: expected capsules on a link past the first"), std::string::npos)
        << e.what();
  }
}

}  // namespace
}  // namespace glissade
