// Shared helpers for tests: the robots of assets/robots and seeded random configurations.
#pragma once

#include <random>
#include <string>

#include "glissade/kinematics/kinematics.h"
#include "glissade/scene/robot_file.h"

namespace glissade::testing {

// Loads assets/robots/NAME.yaml from the source tree.
inline RobotModel loadAssetRobot(const std::string& name) {
  return loadRobotFile(std::string(GLISSADE_TEST_ASSET_DIR) + "/robots/" + name + ".yaml");
}

// A uniformly random configuration within the joint limits (continuous joints in [-pi, pi]).
inline VectorQ randomConfiguration(const RobotModel& robot, std::mt19937* rng,
                                   double inset = 0.0) {
  VectorQ q(robot.dof());
  for (int i = 0; i < robot.dof(); ++i) {
    const JointModel& j = robot.joints[i];
    const double lo = j.continuous ? -M_PI : j.q_min + inset;
    const double hi = j.continuous ? M_PI : j.q_max - inset;
    q[i] = std::uniform_real_distribution<double>(lo, hi)(*rng);
  }
  return q;
}

}  // namespace glissade::testing
