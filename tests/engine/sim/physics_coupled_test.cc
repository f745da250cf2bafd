// Coupled (mimic) joints in Bullet's multibody: every link frame the kinematics' (the coupled
// links at sign * q[leader] + offset), and a coupled joint's servo keeps it with its leader while
// the arm moves.
#include "glissade/sim/physics_world.h"

#include <gtest/gtest.h>

#include <cstdio>
#include <random>

#include "engine/test_robots.h"

namespace glissade {
namespace {

using testing::randomConfiguration;
using testing::ur5WithCoupledJoints;

// Largest gap between the multibody's link frames and the kinematics' at the physics' own q:
// origins [m] and axes [-].
double worstFrameGap(const RobotModel& robot, const PhysicsWorld& physics, KinematicsData* data) {
  forwardKinematics(robot, physics.q(), data);
  double worst = 0.0;
  for (int i = 0; i < robot.link_count(); ++i) {
    const Eigen::Isometry3d X = physics.linkPose(i);
    worst = std::max({worst, (X.translation() - data->X_W_L[i].translation()).norm(),
                      (X.linear() - data->X_W_L[i].linear()).norm()});
  }
  return worst;
}

TEST(PhysicsWorldCoupled, MultibodyLinkFramesMatchTheKinematics) {
  const RobotModel robot = ur5WithCoupledJoints();
  PhysicsWorld physics(robot, {}, 0.002, 2);
  KinematicsData data(robot);
  std::mt19937 rng(31);
  for (int k = 0; k < 200; ++k) {
    const VectorQ q = randomConfiguration(robot, &rng);
    physics.setState(q, VectorQ::Zero(robot.dof()));
    EXPECT_LT((physics.q() - q).cwiseAbs().maxCoeff(), 1e-12);
    ASSERT_LT(worstFrameGap(robot, physics, &data), 1e-9) << k;
  }
}

TEST(PhysicsWorldCoupled, CoupledServosFollowTheirLeadersWhileTheArmMoves) {
  const RobotModel robot = ur5WithCoupledJoints();
  PhysicsWorld physics(robot, {}, 0.002, 2);
  KinematicsData data(robot);
  VectorQ q0(6);
  q0 << 0.3, -1.2, 1.4, -1.5, 0.6, 0.2;
  physics.setState(q0, VectorQ::Zero(6));
  VectorQ qd(6);
  qd << 0.2, -0.3, 0.25, 0.4, -0.5, 0.3;  // the leaders of both coupled joints move
  double worst = 0.0;
  for (int k = 0; k < 1000; ++k) {
    if (k == 500) qd = -qd;
    physics.step(qd);
    worst = std::max(worst, worstFrameGap(robot, physics, &data));
  }
  // the arm moved as commanded (out and back), and the coupled links stayed where their
  // leaders put them, through the reversal too (their servos are as strong as the UR5's elbow)
  EXPECT_NEAR(physics.q()[4], q0[4], 0.02);
  EXPECT_LT(worst, 1e-9);
  std::printf("coupled links: worst gap to the kinematics while moving %.2e\n", worst);
  // and the check can fail: a servo without torque leaves its link behind
  RobotModel limp = robot;
  limp.coupled[0].joint.torque_max = 0.0;
  PhysicsWorld weak(limp, {}, 0.002, 2);
  weak.setState(q0, VectorQ::Zero(6));
  for (int k = 0; k < 500; ++k) weak.step(qd);
  EXPECT_GT(worstFrameGap(limp, weak, &data), 1e-2);
}

}  // namespace
}  // namespace glissade
