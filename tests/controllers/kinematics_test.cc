// Forward kinematics and Jacobians against finite differences and the makers' DH tables.
#include "glissade/kinematics/kinematics.h"

#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "engine/test_robots.h"

namespace glissade {
namespace {

using testing::loadAssetRobot;
using testing::randomConfiguration;
using testing::ur5WithCoupledJoints;

// Standard DH link matrix, written out element by element (independent of the engine's
// composition of elementary transforms).
Eigen::Matrix4d dhMatrix(double theta, double d, double a, double alpha) {
  const double ct = std::cos(theta), st = std::sin(theta);
  const double ca = std::cos(alpha), sa = std::sin(alpha);
  Eigen::Matrix4d A;
  A << ct, -st * ca, st * sa, a * ct,
       st, ct * ca, -ct * sa, a * st,
       0, sa, ca, d,
       0, 0, 0, 1;
  return A;
}

// UR's published UR5 DH table (d1, a2, a3, d4, d5, d6 and alphas).
Eigen::Matrix4d ur5FlangePose(const VectorQ& q) {
  const double d[6] = {0.089159, 0, 0, 0.10915, 0.09465, 0.0823};
  const double a[6] = {0, -0.425, -0.39225, 0, 0, 0};
  const double alpha[6] = {M_PI / 2, 0, 0, M_PI / 2, -M_PI / 2, 0};
  Eigen::Matrix4d T = Eigen::Matrix4d::Identity();
  for (int i = 0; i < 6; ++i) T = T * dhMatrix(q[i], d[i], a[i], alpha[i]);
  return T;
}

// Kinova's Jaco 2 DH table, joints 1-3, with Kinova's angle relations; wrist centre at D3.
Eigen::Vector3d jacoWristCentre(const VectorQ& q) {
  const double D1 = 0.2755, D2 = 0.410, D3 = 0.2073, e2 = 0.0098;
  Eigen::Matrix4d T = dhMatrix(-q[0], D1, 0, M_PI / 2) *
                      dhMatrix(q[1] - M_PI / 2, 0, D2, M_PI) *
                      dhMatrix(q[2] + M_PI / 2, -e2, 0, M_PI / 2);
  return (T * Eigen::Vector4d(0, 0, -D3, 1)).head<3>();
}

// Rotation vector of R (log map).
Eigen::Vector3d rotationVector(const Eigen::Matrix3d& R) {
  const Eigen::AngleAxisd aa(R);
  return aa.angle() * aa.axis();
}

TEST(Kinematics, Ur5FlangeMatchesUrDhAtRandomConfigurations) {
  const RobotModel robot = loadAssetRobot("ur5");
  KinematicsData data(robot);
  std::mt19937 rng(42);
  for (int k = 0; k < 1000; ++k) {
    const VectorQ q = randomConfiguration(robot, &rng);
    forwardKinematics(robot, q, &data);
    const Eigen::Matrix4d T = ur5FlangePose(q);
    EXPECT_LT((data.X_W_E.matrix() - T).cwiseAbs().maxCoeff(), 1e-12) << "at sample " << k;
  }
}

TEST(Kinematics, Ur5ZeroPoseIsUrsStretchedArm) {
  // at q = 0 the flange is at (a2 + a3, -(d4 + d6), d1 - d5) in UR's base frame
  const RobotModel robot = loadAssetRobot("ur5");
  KinematicsData data(robot);
  forwardKinematics(robot, VectorQ::Zero(6), &data);
  EXPECT_NEAR(data.X_W_E.translation().x(), -0.425 - 0.39225, 1e-12);
  EXPECT_NEAR(data.X_W_E.translation().y(), -(0.10915 + 0.0823), 1e-12);
  EXPECT_NEAR(data.X_W_E.translation().z(), 0.089159 - 0.09465, 1e-12);
}

TEST(Kinematics, JacoWristCentreMatchesKinovaDh) {
  const RobotModel robot = loadAssetRobot("jaco3");
  ASSERT_EQ(robot.dof(), 3);
  ASSERT_EQ(robot.task_dim(), 3);
  KinematicsData data(robot);
  std::mt19937 rng(7);
  for (int k = 0; k < 1000; ++k) {
    const VectorQ q = randomConfiguration(robot, &rng);
    forwardKinematics(robot, q, &data);
    EXPECT_LT((data.X_W_E.translation() - jacoWristCentre(q)).norm(), 1e-12) << "sample " << k;
  }
}

TEST(Kinematics, JacoCandlePoseIsStraightUp) {
  // Kinova's "candle": q2 = q3 = 180 deg puts the wrist centre on the base axis, at full height
  const RobotModel robot = loadAssetRobot("jaco3");
  KinematicsData data(robot);
  VectorQ q(3);
  q << 0.3, M_PI, M_PI;
  forwardKinematics(robot, q, &data);
  const Eigen::Vector3d p = data.X_W_E.translation();
  EXPECT_NEAR(p.z(), 0.2755 + 0.410 + 0.2073, 1e-12);
  EXPECT_NEAR(std::hypot(p.x(), p.y()), 0.0098, 1e-12);  // only the lateral offset e2
}

// Central differences of the position and orientation of a point on a link.
void expectJacobianMatchesFiniteDifferences(const RobotModel& robot, unsigned seed) {
  KinematicsData data(robot), probe(robot);
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> coord(-0.2, 0.2);
  const double h = 1e-6;
  double worst = 0.0;
  for (int k = 0; k < 1000; ++k) {
    const VectorQ q = randomConfiguration(robot, &rng);
    const int link = std::uniform_int_distribution<int>(0, robot.link_count() - 1)(rng);
    const Eigen::Vector3d p_L(coord(rng), coord(rng), coord(rng));
    forwardKinematics(robot, q, &data);
    const Eigen::Vector3d p_W = data.X_W_L[link] * p_L;
    Matrix6Q J;
    pointJacobian(robot, data, link, p_W, &J);
    Matrix6Q J_fd = Matrix6Q::Zero(6, robot.dof());
    for (int j = 0; j < robot.dof(); ++j) {
      VectorQ qp = q, qm = q;
      qp[j] += h;
      qm[j] -= h;
      forwardKinematics(robot, qp, &probe);
      const Eigen::Vector3d pp = probe.X_W_L[link] * p_L;
      const Eigen::Matrix3d Rp = probe.X_W_L[link].linear();
      forwardKinematics(robot, qm, &probe);
      const Eigen::Vector3d pm = probe.X_W_L[link] * p_L;
      const Eigen::Matrix3d Rm = probe.X_W_L[link].linear();
      J_fd.block<3, 1>(0, j) = (pp - pm) / (2 * h);
      J_fd.block<3, 1>(3, j) = rotationVector(Rp * Rm.transpose()) / (2 * h);
    }
    worst = std::max(worst, (J - J_fd).cwiseAbs().maxCoeff());
    // the columns of coordinates that move no link up to this one are zero
    for (int j = 0; j < robot.dof(); ++j) {
      bool moves = false;
      for (int c = 0; c <= data.chain_position[link]; ++c) moves |= linkCoordinate(robot, data.chain[c]) == j;
      if (!moves) {
        EXPECT_EQ(J.col(j).norm(), 0.0) << robot.name << " link " << link << " column " << j;
      }
    }
  }
  EXPECT_LT(worst, 1e-8) << robot.name;
}

TEST(Kinematics, Ur5PointJacobianMatchesFiniteDifferences) {
  expectJacobianMatchesFiniteDifferences(loadAssetRobot("ur5"), 1);
}

TEST(Kinematics, JacoPointJacobianMatchesFiniteDifferences) {
  expectJacobianMatchesFiniteDifferences(loadAssetRobot("jaco3"), 2);
}

// The UR5 with its second and fifth joints made prismatic (limits in metres, sign -1 on one):
// the columns [z; 0] against finite differences, and the slide along z of the joint frame.
TEST(Kinematics, PrismaticJointsSlideAlongTheirAxisAndTheirColumnIsTheAxis) {
  RobotModel robot = loadAssetRobot("ur5");
  for (int i : {1, 4}) {
    robot.joints[i].type = JointType::kPrismatic;
    robot.joints[i].q_min = -0.3;
    robot.joints[i].q_max = 0.4;
  }
  robot.joints[4].sign = -1.0;
  robot.joints[4].offset = 0.05;
  expectJacobianMatchesFiniteDifferences(robot, 4);
  KinematicsData data(robot);
  std::mt19937 rng(9);
  const VectorQ q = randomConfiguration(robot, &rng);
  forwardKinematics(robot, q, &data);
  // link 1's frame: link 0's, the joint origin, then a slide of sign * q + offset along z
  const Eigen::Isometry3d X_expected =
      data.X_W_L[0] * robot.joints[1].X_parent_joint * Eigen::Translation3d(0, 0, q[1]);
  EXPECT_LT((data.X_W_L[1].matrix() - X_expected.matrix()).cwiseAbs().maxCoeff(), 1e-15);
  Matrix6Q J;
  pointJacobian(robot, data, 5, data.X_W_E.translation(), &J);
  EXPECT_EQ((J.block<3, 1>(0, 4) + data.X_W_L[4].linear().col(2)).norm(), 0.0);
  EXPECT_EQ((J.block<3, 1>(3, 4).norm()), 0.0);
}

// Coupled joints in the chain: every link pose against the chain composed by hand in the order
// the model states (coupled 2, 0, 1, coupled 0, coupled 3, 2, 3, 4, 5, coupled 1), each coupled
// joint at sign * q[leader] + offset; the Jacobian (the leader's column summing its own and its
// followers' motion) against central differences.
TEST(Kinematics, CoupledJointsFollowTheirLeaderInTheirPlaceInTheChain) {
  const RobotModel robot = ur5WithCoupledJoints();
  ASSERT_EQ(robot.dof(), 6);
  ASSERT_EQ(robot.link_count(), 10);
  KinematicsData data(robot);
  EXPECT_EQ(data.chain, (std::vector<int>{8, 0, 1, 6, 9, 2, 3, 4, 5, 7}));
  std::mt19937 rng(12);
  for (int k = 0; k < 200; ++k) {
    const VectorQ q = randomConfiguration(robot, &rng);
    forwardKinematics(robot, q, &data);
    auto move = [](const JointModel& j, double theta) {
      Eigen::Isometry3d X = j.X_parent_joint;
      if (j.type == JointType::kPrismatic) return Eigen::Isometry3d(X * Eigen::Translation3d(0, 0, theta));
      return Eigen::Isometry3d(X * Eigen::AngleAxisd(theta, Eigen::Vector3d::UnitZ()));
    };
    auto theta = [&](int i) { return jointAngle(robot.joints[i], q[i]); };
    std::vector<Eigen::Isometry3d> X(10);
    const std::vector<CoupledJointModel>& c = robot.coupled;
    X[8] = move(c[2].joint, 0.3 * q[5]);
    X[0] = X[8] * move(robot.joints[0], theta(0));
    X[1] = X[0] * move(robot.joints[1], theta(1));
    X[6] = X[1] * move(c[0].joint, -0.7 * q[4] + 0.2);
    X[9] = X[6] * move(c[3].joint, 0.02 * q[0]);
    X[2] = X[9] * move(robot.joints[2], theta(2));
    X[3] = X[2] * move(robot.joints[3], theta(3));
    X[4] = X[3] * move(robot.joints[4], theta(4));
    X[5] = X[4] * move(robot.joints[5], theta(5));
    X[7] = X[5] * move(c[1].joint, 0.05 * q[1] + 0.01);
    for (int i = 0; i < 10; ++i) {
      ASSERT_LT((data.X_W_L[i].matrix() - X[i].matrix()).cwiseAbs().maxCoeff(), 1e-12) << "link " << i;
    }
    ASSERT_LT((data.X_W_E.matrix() - (X[7] * robot.X_Ln_E).matrix()).cwiseAbs().maxCoeff(), 1e-12);
  }
  expectJacobianMatchesFiniteDifferences(robot, 13);
  // the end effector's Jacobian is its point's on the last link of the chain (link 7, not
  // link dof - 1)
  forwardKinematics(robot, randomConfiguration(robot, &rng), &data);
  MatrixTQ J_WE;
  Matrix6Q J_WP;
  endEffectorJacobian(robot, data, &J_WE);
  pointJacobian(robot, data, 7, data.X_W_E.translation(), &J_WP);
  EXPECT_EQ((J_WE - J_WP).norm(), 0.0);
}

TEST(Kinematics, EndEffectorJacobianShapes) {
  for (const char* name : {"ur5", "jaco3"}) {
    const RobotModel robot = loadAssetRobot(name);
    KinematicsData data(robot);
    std::mt19937 rng(3);
    const VectorQ q = randomConfiguration(robot, &rng);
    forwardKinematics(robot, q, &data);
    MatrixTQ J;
    endEffectorJacobian(robot, data, &J);
    EXPECT_EQ(J.rows(), robot.task_dim());
    EXPECT_EQ(J.cols(), robot.dof());
    Matrix6Q J6;
    pointJacobian(robot, data, robot.dof() - 1, data.X_W_E.translation(), &J6);
    EXPECT_LT((J - J6.topRows(robot.task_dim())).norm(), 1e-15);
  }
}

}  // namespace
}  // namespace glissade
