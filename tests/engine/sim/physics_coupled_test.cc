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

// The largest gap while the arm moves out and back (the leaders of all four coupled joints
// among the moving joints).
double worstGapWhileMoving(const RobotModel& robot) {
  PhysicsWorld physics(robot, {}, 0.002, 2);
  KinematicsData data(robot);
  VectorQ q0(6);
  q0 << 0.3, -1.2, 1.4, -1.5, 0.6, 0.2;
  physics.setState(q0, VectorQ::Zero(6));
  VectorQ qd(6);
  qd << 0.2, -0.3, 0.25, 0.4, -0.5, 0.3;
  double worst = 0.0;
  for (int k = 0; k < 1000; ++k) {
    if (k == 500) qd = -qd;
    physics.step(qd);
    worst = std::max(worst, worstFrameGap(robot, physics, &data));
  }
  // the arm moved as commanded, out and back
  EXPECT_NEAR(physics.q()[4], q0[4], 0.02);
  return worst;
}

TEST(PhysicsWorldCoupled, CoupledServosFollowTheirLeadersWhileTheArmMoves) {
  // with drives that never reach their torque limits, the coupled links stay exactly where
  // their leaders put them, through the reversal too
  RobotModel strong = ur5WithCoupledJoints();
  for (JointModel& j : strong.joints) j.torque_max = 1e4;
  for (CoupledJointModel& c : strong.coupled) c.joint.torque_max = 1e4;
  const double exact = worstGapWhileMoving(strong);
  EXPECT_LT(exact, 1e-9);
  // with the UR5's own limits (28 N m at the wrist) some drive saturates while accelerating this
  // tilted arm and a coupled link trails by a little, well under the 1 mm the safety checks allow
  const double limited = worstGapWhileMoving(ur5WithCoupledJoints());
  EXPECT_LT(limited, 1e-3);
  std::printf("coupled links: worst gap to the kinematics while moving %.2e (strong drives), %.2e (UR5 limits)\n",
              exact, limited);
  // and the check can fail: a servo without torque leaves its link behind
  RobotModel limp = strong;
  limp.coupled[0].joint.torque_max = 0.0;
  EXPECT_GT(worstGapWhileMoving(limp), 1e-2);
}

}  // namespace
}  // namespace glissade
