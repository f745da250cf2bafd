// Robot files: the shipped robots load; every mistake names file, line, field, value, expectation.
#include "glissade/scene/robot_file.h"

#include <gtest/gtest.h>

#include <cmath>

#include "engine/test_robots.h"
#include "glissade/io/input_error.h"
#include "test_text.h"

namespace glissade {
namespace {

using glissade::testing::replaced;

const char* kMinimal = R"(name: tiny
task_space: translation
kinematics: dh
joints:
  - {name: a, dh: {d: 0.1, a: 0.0, alpha: 90 deg}, continuous: true, speed_limit: 1, torque_limit: 10}
  - {name: b, dh: {d: 0.0, a: 0.3, alpha: 0}, limits: {lower: -1, upper: 1}, speed_limit: 1, torque_limit: 10}
  - {name: c, dh: {d: 0.0, a: 0.2, alpha: 0}, limits: {lower: -2, upper: 2}, speed_limit: 1, torque_limit: 10}
links:
  - {name: l1, mass: 1, capsules: [{from: [0, 0, 0], to: [0, 0, 0.1], radius: 0.05}]}
  - {name: l2, mass: 1, capsules: [{from: [0, 0, 0], to: [0.3, 0, 0], radius: 0.04}]}
  - {name: l3, mass: 1, capsules: [{from: [0, 0, 0], to: [0.2, 0, 0], radius: 0.03}]}
collision_points: {spacing: 0.03}
)";

// Parses `text` and returns the error message (empty if it parsed).
std::string robotErrorOf(const std::string& text) {
  try {
    parseRobot(text, "robot.yaml");
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

TEST(RobotFile, ShippedRobotsLoad) {
  const RobotModel ur5 = testing::loadAssetRobot("ur5");
  EXPECT_EQ(ur5.dof(), 6);
  EXPECT_EQ(ur5.task_space, TaskSpace::kTwist);
  EXPECT_EQ(ur5.singularities.size(), 3u);
  EXPECT_NEAR(ur5.joints[0].qd_max, M_PI, 1e-12);
  EXPECT_DOUBLE_EQ(ur5.links[1].mass, 8.393);
  EXPECT_DOUBLE_EQ(ur5.joints[3].torque_max, 28.0);
  EXPECT_DOUBLE_EQ(ur5.joints[3].qdd_max, 50.0);
  const RobotModel jaco = testing::loadAssetRobot("jaco3");
  EXPECT_EQ(jaco.dof(), 3);
  EXPECT_EQ(jaco.task_space, TaskSpace::kTranslation);
  EXPECT_NEAR(jaco.joints[1].q_min, 47 * M_PI / 180, 1e-12);
  EXPECT_NEAR(jaco.joints[2].q_max, 341 * M_PI / 180, 1e-12);
  EXPECT_TRUE(jaco.joints[0].continuous);
  EXPECT_TRUE(std::isinf(jaco.joints[0].qdd_max));  // no acceleration limit: a step at once
}

TEST(RobotFile, CollisionPointsCoverEveryCapsule) {
  for (const char* name : {"ur5", "jaco3"}) {
    const RobotModel robot = testing::loadAssetRobot(name);
    for (int i = 0; i < robot.dof(); ++i) {
      for (const CapsuleModel& cap : robot.links[i].capsules) {
        // every point of the capsule axis is within one radius of a collision point's centre
        for (double t = 0; t <= 1.0; t += 0.01) {
          const Eigen::Vector3d p = cap.p_L_a + t * (cap.p_L_b - cap.p_L_a);
          double nearest = 1e9;
          for (const CollisionPointModel& s : robot.points) {
            if (s.link == i) nearest = std::min(nearest, (s.p_L - p).norm());
          }
          EXPECT_LE(nearest, 0.5 * cap.radius + 1e-12) << name << " link " << i;
        }
      }
    }
  }
}

TEST(RobotFile, MinimalParses) {
  EXPECT_EQ(robotErrorOf(kMinimal), "");
}

TEST(RobotFile, MistakesNameFileLineFieldValueAndExpectation) {
  // wrong type, on line 6
  EXPECT_EQ(robotErrorOf(replaced(kMinimal, "lower: -1", "lower: low")),
            "robot.yaml:6: joints[1].limits.lower: low: expected a number");
  // reversed limits
  EXPECT_EQ(robotErrorOf(replaced(kMinimal, "upper: 1}", "upper: -3}")),
            "robot.yaml:6: joints[1].limits.upper: -3: expected an upper limit above the lower limit");
  // unknown field (a typo must not be ignored)
  EXPECT_NE(robotErrorOf(replaced(kMinimal, "speed_limit: 1, torque_limit: 10}\n  - {name: b",
                             "speed_limt: 1, torque_limit: 10}\n  - {name: b"))
                .find("robot.yaml:5: joints[0].speed_limt: speed_limt: expected one of the known fields"),
            std::string::npos);
  // an acceleration limit must be positive
  EXPECT_EQ(robotErrorOf(replaced(kMinimal, "torque_limit: 10}\n  - {name: b",
                             "torque_limit: 10, acceleration_limit: 0}\n  - {name: b")),
            "robot.yaml:5: joints[0].acceleration_limit: 0: expected an acceleration limit in "
            "[1e-3, 1e5] rad/s^2");
  // missing field
  EXPECT_EQ(robotErrorOf(replaced(kMinimal, "task_space: translation\n", "")),
            "robot.yaml:1: task_space: (missing): expected a value");
  // out of range
  EXPECT_EQ(robotErrorOf(replaced(kMinimal, "radius: 0.04", "radius: -0.04")),
            "robot.yaml:10: links[1].capsules[0].radius: -0.04: expected a radius in [1e-4, 1] m");
  // spacing larger than a link radius leaves gaps between the spheres
  EXPECT_NE(robotErrorOf(replaced(kMinimal, "spacing: 0.03", "spacing: 0.05"))
                .find("robot.yaml:12: collision_points.spacing: 0.05: expected a spacing no larger "
                      "than every link radius"),
            std::string::npos);
  // a capsule longer than 10,000 spacings would take spheres without bound
  EXPECT_NE(robotErrorOf(replaced(kMinimal, "to: [0.2, 0, 0], radius: 0.03", "to: [1e6, 0, 0], radius: 0.03"))
                .find("robot.yaml:12: collision_points.spacing: 0.03: expected a spacing that puts at "
                      "most 10,000 spheres along each capsule (link l3's is 1000000.000000 m long)"),
            std::string::npos);
  // one link per joint
  EXPECT_NE(robotErrorOf(replaced(kMinimal, "  - {name: l3, mass: 1, capsules: [{from: [0, 0, 0], to: [0.2, 0, 0], radius: 0.03}]}\n", ""))
                .find("expected one link per joint (3)"),
            std::string::npos);
  // a YAML syntax error keeps its line
  EXPECT_NE(robotErrorOf("name: [unclosed\n").find("robot.yaml:"), std::string::npos);
  // non-finite numbers are refused
  EXPECT_NE(robotErrorOf(replaced(kMinimal, "mass: 1, capsules: [{from: [0, 0, 0], to: [0.3",
                             "mass: nan, capsules: [{from: [0, 0, 0], to: [0.3"))
                .find("links[1].mass: nan: expected a finite number"),
            std::string::npos);
}

TEST(RobotFile, SingularityFieldsAreValidated) {
  const std::string base = std::string(kMinimal) + "singularities:\n";
  EXPECT_EQ(robotErrorOf(base + "  - {name: s, kind: joint_value, joint: 7, values: [0], tolerance: 0.1}\n"),
            "robot.yaml:14: singularities[0].joint: 7: expected a joint number in 1..3");
  EXPECT_EQ(robotErrorOf(base + "  - {name: s, kind: bogus, joint: 1, values: [0], tolerance: 0.1}\n"),
            "robot.yaml:14: singularities[0].kind: bogus: expected joint_value or point_plane");
  EXPECT_EQ(robotErrorOf(base + "  - {name: s, kind: joint_value, joint: 2, values: [0], tolerance: 0}\n"),
            "robot.yaml:14: singularities[0].tolerance: 0: expected a positive tolerance");
}

TEST(RobotFile, MissingFileIsAnInputError) {
  try {
    loadRobotFile("/nonexistent/robot.yaml");
    FAIL() << "expected an InputError";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("/nonexistent/robot.yaml"), std::string::npos);
  }
}

}  // namespace
}  // namespace glissade
