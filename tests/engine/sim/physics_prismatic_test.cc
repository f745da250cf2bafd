// Prismatic joints in Bullet's multibody: its link frames are the kinematics' (a slide of
// sign * q + offset along the joint's z), and its motors follow a speed in metres per second.
#include "glissade/sim/physics_world.h"

#include <gtest/gtest.h>

#include <random>

#include "engine/test_robots.h"

namespace glissade {
namespace {

// The UR5 with its second joint a lift (sign +1) and its fifth a slide (sign -1, offset 5 cm).
RobotModel ur5WithSlides() {
  RobotModel robot = testing::loadAssetRobot("ur5");
  for (int i : {1, 4}) {
    robot.joints[i].type = JointType::kPrismatic;
    robot.joints[i].q_min = -0.2;
    robot.joints[i].q_max = 0.3;
    robot.joints[i].qd_max = 0.25;
    robot.joints[i].torque_max = 500.0;  // N
  }
  robot.joints[4].sign = -1.0;
  robot.joints[4].offset = 0.05;
  return robot;
}

TEST(PhysicsWorldPrismatic, MultibodyLinkFramesMatchTheKinematics) {
  const RobotModel robot = ur5WithSlides();
  PhysicsWorld physics(robot, {}, 0.002, 4);
  KinematicsData data(robot);
  std::mt19937 rng(21);
  for (int k = 0; k < 200; ++k) {
    const VectorQ q = testing::randomConfiguration(robot, &rng);
    physics.setState(q, VectorQ::Zero(robot.dof()));
    forwardKinematics(robot, q, &data);
    EXPECT_LT((physics.q() - q).cwiseAbs().maxCoeff(), 1e-12);
    for (int i = 0; i < robot.dof(); ++i) {
      const Eigen::Isometry3d X = physics.linkPose(i);
      EXPECT_LT((X.translation() - data.X_W_L[i].translation()).norm(), 1e-9) << "link " << i;
      EXPECT_LT((X.linear() - data.X_W_L[i].linear()).norm(), 1e-9) << "link " << i;
    }
  }
}

TEST(PhysicsWorldPrismatic, MotorsFollowASpeedInMetresPerSecond) {
  const RobotModel robot = ur5WithSlides();
  PhysicsWorld physics(robot, {}, 0.002, 4);
  VectorQ q0(6);
  q0 << 0.3, 0.0, 1.4, -1.5, 0.1, 0.2;
  physics.setState(q0, VectorQ::Zero(6));
  VectorQ qd = VectorQ::Zero(6);
  qd[1] = 0.1;    // m/s
  qd[4] = -0.05;  // m/s
  for (int k = 0; k < 500; ++k) physics.step(qd);
  EXPECT_NEAR(physics.q()[1], q0[1] + 0.1, 0.01);
  EXPECT_NEAR(physics.q()[4], q0[4] - 0.05, 0.01);
  EXPECT_NEAR(physics.qd()[1], 0.1, 0.01);
}

}  // namespace
}  // namespace glissade
