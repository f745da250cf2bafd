// The synthetic operator's randomness is the documented stream: standard normals
// (glissade/sim/portable_random.h) from a RandomEngine seeded with the operator's seed, three per
// tick for the noise, and at a detour three for its direction (and three for its rotation axis
// on a 6-D robot) before that tick's noise. tests/portable_seeds/ prints that stream for the
// synthetic study's operators and compares it across standard libraries.
#include "glissade/sim/synthetic_operator.h"

#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "engine/test_robots.h"
#include "glissade/kinematics/kinematics.h"
#include "glissade/sim/portable_random.h"

namespace glissade {
namespace {

// The robot at its zero pose, 100 Hz, one target 20 cm from the end effector.
Scene oneTargetScene(const std::string& robot_name) {
  Scene scene;
  scene.robot = testing::loadAssetRobot(robot_name);
  scene.q_start = VectorQ::Zero(scene.robot.dof());
  scene.control_rate = 100.0;
  KinematicsData data(scene.robot);
  forwardKinematics(scene.robot, scene.q_start, &data);
  TaskTarget target;
  target.name = "t";
  target.p_W = data.X_W_E.translation() + Eigen::Vector3d(0.2, 0.0, 0.0);
  scene.task.push_back(target);
  return scene;
}

Eigen::Isometry3d startPose(const Scene& scene) {
  KinematicsData data(scene.robot);
  forwardKinematics(scene.robot, scene.q_start, &data);
  return data.X_W_E;
}

// The first `count` draws of an operator seeded `seed`.
std::vector<double> normals(unsigned seed, int count) {
  RandomEngine engine(seed);
  std::vector<double> out;
  for (int i = 0; i < count; ++i) out.push_back(standardNormal(engine));
  return out;
}

TEST(SyntheticOperator, ItsNoiseIsThePortableNormalsThreeATick) {
  for (const char* robot : {"ur5", "jaco3"}) {
    const Scene scene = oneTargetScene(robot);
    // no pursuit and no detour: the command is the noise alone, and with a correlation time
    // far below the period and a unit deviation, the noise is each tick's draws themselves
    OperatorParameters params;
    params.gain = 0.0;
    params.angular_gain = 0.0;
    params.stall_time = 1e6;
    params.noise = 1.0;
    params.noise_correlation = 1e-9;
    const unsigned seed = 20240611;
    SyntheticOperator person(scene, params, seed);
    const int ticks = 200;
    const std::vector<double> expected = normals(seed, 3 * ticks + 3);
    const Eigen::Isometry3d X_W_E = startPose(scene);
    for (int k = 0; k < ticks; ++k) {
      const VectorT v = person.command(k * scene.period(), X_W_E, 0);
      for (int i = 0; i < 3; ++i) EXPECT_EQ(v[i], expected[3 * k + i]) << robot << " tick " << k << " axis " << i;
      for (int i = 3; i < v.size(); ++i) EXPECT_EQ(v[i], 0.0) << robot << " tick " << k;
    }
    // past the last target, or given up: no command, and nothing drawn
    const VectorT none = VectorT::Zero(scene.robot.task_dim());
    EXPECT_EQ(person.command(ticks * scene.period(), X_W_E, 1), none) << robot;
    EXPECT_EQ(person.command(params.timeout, X_W_E, 0), none) << robot;
    const VectorT next = person.command(ticks * scene.period(), X_W_E, 0);
    for (int i = 0; i < 3; ++i) EXPECT_EQ(next[i], expected[3 * ticks + i]) << robot;
  }
}

TEST(SyntheticOperator, ADetourDrawsItsDirectionThenItsAxisBeforeTheTicksNoise) {
  for (const char* robot : {"ur5", "jaco3"}) {
    const Scene scene = oneTargetScene(robot);
    const bool six_d = scene.robot.task_dim() == 6;
    // the arm held still: no progress, so a detour starts once stall_time has been seen; no
    // pursuit and no noise in the command (the noise is still drawn), so the detour is all of it
    OperatorParameters params;
    params.gain = 0.0;
    params.angular_gain = 0.0;
    params.noise = 0.0;
    params.reaction_delay = 0.0;
    params.stall_time = 0.1;
    const unsigned seed = 7;
    SyntheticOperator person(scene, params, seed);
    const Eigen::Isometry3d X_W_E = startPose(scene);
    const std::vector<double> stream = normals(seed, 200);
    int detour_tick = -1;
    for (int k = 0; k < 50 && detour_tick < 0; ++k) {
      const VectorT v = person.command(k * scene.period(), X_W_E, 0);
      if (v.isZero(0.0)) continue;
      detour_tick = k;
      // the k ticks before drew their noise, three each; then the detour its direction and axis
      const int first = 3 * k;
      const Eigen::Vector3d to_goal = (scene.task[0].p_W - X_W_E.translation()).normalized();
      Eigen::Vector3d side(stream[first], stream[first + 1], stream[first + 2]);
      side -= side.dot(to_goal) * to_goal;
      const Eigen::Vector3d linear = params.detour_speed * side.normalized() - params.detour_back_off * to_goal;
      EXPECT_LT((v.head<3>() - linear).norm(), 1e-12) << robot;
      if (six_d) {
        const Eigen::Vector3d axis(stream[first + 3], stream[first + 4], stream[first + 5]);
        EXPECT_LT((v.tail<3>() - params.detour_angular_speed * axis.normalized()).norm(), 1e-12) << robot;
      }
    }
    // 0.1 s at 100 Hz: the tenth observation fills the window
    EXPECT_EQ(detour_tick, 9) << robot;
  }
}

}  // namespace
}  // namespace glissade
