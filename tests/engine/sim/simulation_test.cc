// The simulation: multibody frames match the kinematics, the motors track within their torque
// limits, runs are deterministic, and the thesis's figures show in the scenes.
#include "glissade/scene/scene_scans.h"
#include "glissade/sim/simulation.h"

#include <gtest/gtest.h>

#include <cstdio>
#include <limits>
#include <random>

#include "engine/test_robots.h"
#include "glissade/sim/physics_world.h"
#include "glissade/sim/synthetic_operator.h"

namespace glissade {
namespace {

using testing::loadAssetRobot;
using testing::randomConfiguration;

Scene assetScene(const std::string& name) {
  return loadSceneWithScans(std::string(GLISSADE_TEST_ASSET_DIR) + "/scenes/" + name + ".yaml");
}

VectorT twist(std::initializer_list<double> values) {
  VectorT v(static_cast<int>(values.size()));
  int i = 0;
  for (double x : values) v[i++] = x;
  return v;
}

TEST(PhysicsWorld, MultibodyLinkFramesMatchTheKinematics) {
  for (const char* name : {"ur5", "jaco3"}) {
    const RobotModel robot = loadAssetRobot(name);
    PhysicsWorld physics(robot, {}, 0.002, 4);
    KinematicsData data(robot);
    std::mt19937 rng(3);
    for (int k = 0; k < 200; ++k) {
      const VectorQ q = randomConfiguration(robot, &rng);
      physics.setState(q, VectorQ::Zero(robot.dof()));
      forwardKinematics(robot, q, &data);
      for (int i = 0; i < robot.dof(); ++i) {
        const Eigen::Isometry3d X = physics.linkPose(i);
        EXPECT_LT((X.translation() - data.X_W_L[i].translation()).norm(), 1e-9) << name << " link " << i;
        EXPECT_LT((X.linear() - data.X_W_L[i].linear()).norm(), 1e-9) << name << " link " << i;
      }
    }
  }
}

TEST(PhysicsWorld, MotorsTrackUnderGravityAndHold) {
  const RobotModel robot = loadAssetRobot("ur5");
  PhysicsWorld physics(robot, {}, 0.002, 4);
  VectorQ q0(6);
  q0 << 0.3, -1.2, 1.4, -1.5, -1.5, 0.2;
  physics.setState(q0, VectorQ::Zero(6));
  // hold still for a second under gravity
  for (int k = 0; k < 500; ++k) physics.step(VectorQ::Zero(6));
  EXPECT_LT((physics.q() - q0).cwiseAbs().maxCoeff(), 5e-3);  // velocity motors sag a little
  // a constant joint velocity is followed
  VectorQ qd(6);
  qd << 0.2, -0.1, 0.15, 0.3, -0.2, 0.4;
  const VectorQ start = physics.q();
  for (int k = 0; k < 500; ++k) physics.step(qd);
  EXPECT_LT((physics.q() - (start + qd * 1.0)).cwiseAbs().maxCoeff(), 0.02);
  EXPECT_LT((physics.qd() - qd).cwiseAbs().maxCoeff(), 0.01);
}

TEST(PhysicsWorld, WeakMotorsLagBehindTheirTarget) {
  // the torque limit is real: with a tenth of the shoulder's torque the arm sags under gravity
  RobotModel robot = loadAssetRobot("ur5");
  robot.joints[1].torque_max = 15.0;
  PhysicsWorld physics(robot, {}, 0.002, 4);
  VectorQ q0(6);
  q0 << 0.0, -0.3, 0.0, -1.5, -1.5, 0.0;  // arm stretched out horizontally
  physics.setState(q0, VectorQ::Zero(6));
  for (int k = 0; k < 250; ++k) physics.step(VectorQ::Zero(6));
  EXPECT_GT(std::abs(physics.q()[1] - q0[1]), 0.05);
}

TEST(PhysicsWorld, TheDriveRampsACommandStepAlongAStraightLineAtTheLeadingJointsLimit) {
  const RobotModel robot = loadAssetRobot("ur5");  // 50 rad/s^2 on every joint
  PhysicsWorld physics(robot, {}, 0.002, 4);
  VectorQ q0(6);
  q0 << 0.3, -1.2, 1.4, -1.5, -1.5, 0.2;
  physics.setState(q0, VectorQ::Zero(6));
  VectorQ command(6);
  command << 1.0, -0.5, 0.5, 0.0, 0.0, 2.0;  // wrist 3 leads: 2 rad/s in 2 / 50 = 40 ms
  for (int k = 1; k <= 30; ++k) {
    physics.step(command);
    const double share = std::min(1.0, k * 0.002 * 50.0 / 2.0);
    EXPECT_LT((physics.qd() - share * command).cwiseAbs().maxCoeff(), 0.01) << "tick " << k;
  }
  // without an acceleration limit the motors jump as far as their torques allow: the 28 N m
  // wrist 3 gets most of the way in one tick, not 5 %
  RobotModel instant = robot;
  for (JointModel& j : instant.joints) j.qdd_max = std::numeric_limits<double>::infinity();
  PhysicsWorld direct(instant, {}, 0.002, 4);
  direct.setState(q0, VectorQ::Zero(6));
  direct.step(command);
  EXPECT_GT(direct.qd()[5], 0.5 * command[5]);
  // and the held wrist 1, which the ramp kept still, is thrown by the others' reactions
  EXPECT_GT(std::abs(direct.qd()[3]), 0.05);
}

// How far a held wrist 1 strays while the shoulder and elbow reverse at 3 rad/s every 20 ms.
double heldWristExcursion(const RobotModel& robot) {
  PhysicsWorld physics(robot, {}, 0.002, 4);
  VectorQ q0(6);
  q0 << 0.3, -1.2, 1.4, -1.5, -1.5, 0.2;
  physics.setState(q0, VectorQ::Zero(6));
  VectorQ command = VectorQ::Zero(6);
  double excursion = 0.0;
  for (int k = 0; k < 250; ++k) {
    const double sign = (k / 10) % 2 == 0 ? 1.0 : -1.0;
    command[1] = 3.0 * sign;
    command[2] = -3.0 * sign;
    physics.step(command);
    excursion = std::max(excursion, std::abs(physics.q()[3] - q0[3]));
  }
  return excursion;
}

TEST(PhysicsWorld, AHeldWristStaysPutWhileTheBigJointsReverseWithinTheAccelerationLimits) {
  // the 28 N m wrist holds against the reactions of the 150 N m joints' ramps (the stress
  // sweep found it slipping past a limit when they stepped their velocities in one tick)
  const RobotModel robot = loadAssetRobot("ur5");
  EXPECT_LT(heldWristExcursion(robot), 1e-3);
  RobotModel instant = robot;
  for (JointModel& j : instant.joints) j.qdd_max = std::numeric_limits<double>::infinity();
  EXPECT_GT(heldWristExcursion(instant), 1e-3);
}

TEST(Simulation, SameInputsGiveTheSameRun) {
  const Scene scene = assetScene("ch3-partial");
  std::vector<VectorQ> first, second;
  for (auto* run : {&first, &second}) {
    Simulation sim(scene, SimulationOptions{});
    for (int k = 0; k < 500; ++k) {
      const double t = sim.time();
      run->push_back(sim.step(twist({0.05 * std::sin(t), -0.08, 0.02, 0.0, 0.1, 0.0})).q);
    }
  }
  for (std::size_t k = 0; k < first.size(); ++k) ASSERT_EQ(first[k], second[k]) << "tick " << k;
}

// Fig. 1.6 / 1.7: the same constant command in ch1-corridor.
struct CorridorRun {
  bool completed = false;
  double min_clearance = 1e9;
  int joint2_sign_changes = 0;
  double mean_speed_in_corridor = 0.0;
  int contacts = 0;
};

CorridorRun runCorridor(FilterMode mode) {
  const Scene scene = assetScene("ch1-corridor");
  SimulationOptions options;
  options.mode = mode;
  Simulation sim(scene, options);
  CorridorRun run;
  double previous = 0.0, speed = 0.0;
  int inside = 0;
  const VectorT command = twist({0.1, 0.012, 0.02});
  while (sim.time() < 4.0 && !sim.completed()) {
    const SimulationStep& s = sim.step(command);
    run.min_clearance = std::min(run.min_clearance, s.min_clearance_protected);
    const double qd2 = s.qd[1];
    if (std::abs(qd2) > 1e-6) {
      if (previous * qd2 < 0) ++run.joint2_sign_changes;
      previous = qd2;
    }
    const double x = s.X_W_E.translation().x();
    if (x > 0.44 && x < 0.50) {  // between the cylinders
      speed += s.v_executed.norm();
      ++inside;
    }
  }
  run.completed = sim.completed();
  run.contacts = sim.contacts();
  run.mean_speed_in_corridor = inside > 0 ? speed / inside : 0.0;
  return run;
}

TEST(Simulation, Fig16SlidingPassesTheCorridorWithoutSlowingOrOscillating) {
  const CorridorRun sliding = runCorridor(FilterMode::kTrTr);
  const CorridorRun vsd = runCorridor(FilterMode::kVsd);
  std::printf("corridor: tr-tr completed %d, clearance %.4f m, joint-2 sign changes %d, "
              "speed between the cylinders %.3f m/s\n",
              sliding.completed, sliding.min_clearance, sliding.joint2_sign_changes,
              sliding.mean_speed_in_corridor);
  std::printf("corridor: vsd   completed %d, clearance %.4f m, joint-2 sign changes %d, "
              "speed between the cylinders %.3f m/s\n",
              vsd.completed, vsd.min_clearance, vsd.joint2_sign_changes, vsd.mean_speed_in_corridor);
  EXPECT_TRUE(sliding.completed);
  EXPECT_GE(sliding.min_clearance, 0.0);
  EXPECT_EQ(sliding.contacts, 0);
  EXPECT_LE(sliding.joint2_sign_changes, 1);
  // not slowed down: the command's speed is 0.1027 m/s; the sliding keeps most of it
  EXPECT_GT(sliding.mean_speed_in_corridor, 0.085);
}

// Fig. 3.5 / 3.6 with dynamics: the UR5 driven into a wall turned 30 degrees about z.
struct WallRun {
  double rotation_deg = 0.0;
  double slid_m = 0.0;
  double min_clearance = 1e9;
};

WallRun driveIntoWall(FilterMode mode) {
  Scene scene;
  scene.name = "wall";
  scene.robot = loadAssetRobot("ur5");
  scene.q_start = VectorQ(6);
  scene.q_start << M_PI, -0.6, 1.8, -2.5, -1.57, 0.0;
  scene.limitations.joint_limits = false;
  scene.limitations.singularities = false;
  scene.limitations.activation_distance = 0.03;
  KinematicsData data(scene.robot);
  forwardKinematics(scene.robot, scene.q_start, &data);
  const Eigen::Vector3d into(std::cos(M_PI / 6), std::sin(M_PI / 6), 0.0);
  double front = -1e9;
  for (const ArmCapsule& c : armCapsules(scene.robot)) {
    for (const Eigen::Vector3d& p : {c.capsule.p_L_a, c.capsule.p_L_b}) {
      front = std::max(front, into.dot(data.X_W_L[c.link] * p) + c.capsule.radius);
    }
  }
  ObstacleModel wall;
  wall.name = "wall";
  wall.half_extents = Eigen::Vector3d(0.05, 1.0, 1.0);
  wall.X_W_O.linear() =
      Eigen::Quaterniond::FromTwoVectors(Eigen::Vector3d::UnitX(), into).toRotationMatrix();
  wall.X_W_O.translation() = (front + 0.05 + 0.05) * into + Eigen::Vector3d(0, 0, 0.4);
  scene.obstacles.push_back(wall);
  SimulationOptions options;
  options.mode = mode;
  Simulation sim(scene, options);
  const Eigen::Isometry3d X0 = data.X_W_E;
  WallRun run;
  while (sim.time() < 3.0) {
    const SimulationStep& s = sim.step(twist({0.1, 0, 0, 0, 0, 0}));
    run.min_clearance = std::min(run.min_clearance, s.min_clearance_protected);
  }
  const Eigen::Isometry3d& X = sim.last().X_W_E;
  run.rotation_deg = Eigen::AngleAxisd(X.linear() * X0.linear().transpose()).angle() * 180 / M_PI;
  const Eigen::Vector3d dp = X.translation() - X0.translation();
  run.slid_m = (dp - into.dot(dp) * into).norm();
  return run;
}

TEST(Simulation, Fig35And36TrTrRotatesTtRrSlidesAtTheWall) {
  const WallRun tr = driveIntoWall(FilterMode::kTrTr);
  const WallRun tt = driveIntoWall(FilterMode::kTtRr);
  std::printf("wall: tr-tr rotated %.2f deg, slid %.3f m; tt-rr rotated %.3f deg, slid %.3f m\n",
              tr.rotation_deg, tr.slid_m, tt.rotation_deg, tt.slid_m);
  EXPECT_GT(tr.rotation_deg, 0.5);
  EXPECT_LT(tt.rotation_deg, 1.0);
  EXPECT_GT(tt.slid_m, 0.02);
  EXPECT_GE(tr.min_clearance, 0.0);
  EXPECT_GE(tt.min_clearance, 0.0);
}

TEST(Simulation, Fig39TrTrTurnsAroundTheWristSingularity) {
  // from ch3-zones' start, a translation straight across theta1 = pi drives theta5 to 0
  Scene scene = assetScene("ch3-zones");
  scene.obstacles.clear();
  const double band = scene.robot.singularities[0].tolerance;
  for (FilterMode mode : {FilterMode::kOff, FilterMode::kTrTr}) {
    SimulationOptions options;
    options.mode = mode;
    Simulation sim(scene, options);
    const Eigen::Isometry3d X0 = sim.last().X_W_E;
    double min_theta5 = 1e9;
    while (sim.time() < 15.0) {
      const SimulationStep& s = sim.step(twist({0.02, -0.1, 0.0, 0, 0, 0}));
      min_theta5 = std::min(min_theta5, std::abs(std::remainder(s.q[4], M_PI)));
    }
    const Eigen::Isometry3d& X = sim.last().X_W_E;
    const double turned = Eigen::AngleAxisd(X.linear() * X0.linear().transpose()).angle();
    const double travelled = (X.translation() - X0.translation()).norm();
    std::printf("%s: min |theta5| %.4f rad (band %.2f), tool turned %.1f deg, travelled %.3f m\n",
                toString(mode), min_theta5, band, turned * 180 / M_PI, travelled);
    if (mode == FilterMode::kOff) {
      EXPECT_LT(min_theta5, band);  // without the filter the wrist goes through the band
    } else {
      EXPECT_GE(min_theta5, band - 2e-3);  // never enters the band (dynamics: 2 mrad)
      EXPECT_GT(turned, 10 * M_PI / 180);  // it turns the tool around the singularity
      EXPECT_GT(travelled, 0.3);           // and keeps going
      EXPECT_LT(sim.last().q[0], M_PI);    // past theta1 = pi, where the tool along y is singular
    }
  }
}

// The synthetic operator on the thesis's tasks: the sliding modes complete without touching a
// protected obstacle.
void expectSlidingModesComplete(const std::string& name) {
  const Scene scene = assetScene(name);
  for (FilterMode mode : {FilterMode::kTrTr, FilterMode::kTtRr, FilterMode::kQp}) {
    SimulationOptions options;
    options.mode = mode;
    Simulation sim(scene, options);
    SyntheticOperator person(scene, OperatorParameters{}, 1);
    while (!sim.completed() && !person.gaveUp(sim.time())) {
      const SimulationStep& s = sim.last();
      sim.step(person.command(s.t, s.X_W_E, s.target));
    }
    std::printf("%-14s %-6s completed %-3s time %7.3f s  contacts %d  unprotected %d  "
                "min clearance %.4f m\n",
                name.c_str(), toString(mode), sim.completed() ? "yes" : "no",
                sim.completionTime(), sim.contacts(), sim.contactsUnprotected(),
                sim.minClearanceProtected());
    EXPECT_TRUE(sim.completed()) << name << " " << toString(mode);
    EXPECT_EQ(sim.contacts(), 0) << name << " " << toString(mode);
    EXPECT_LE(sim.maxPenetration(), 1e-3) << name << " " << toString(mode);
  }
}

// A scripted obstacle (a forearm, as a capsule) sweeps through where the UR5's wrist holds
// still: with relative velocities in the limitations the sliding modes give way.
TEST(Simulation, MovingObstacleIsAvoidedByGivingWay) {
  Scene scene = assetScene("ch3-partial");
  scene.obstacles.clear();
  KinematicsData data(scene.robot);
  forwardKinematics(scene.robot, scene.q_start, &data);
  const Eigen::Vector3d wrist = data.X_W_L[4].translation();
  ObstacleModel forearm;
  forearm.name = "forearm";
  forearm.shape = ObstacleShape::kCapsule;
  forearm.radius = 0.04;
  forearm.length = 0.5;
  forearm.X_W_O.translation() = wrist + Eigen::Vector3d(0.0, 0.0, 0.45);  // above, vertical
  scene.obstacles.push_back(forearm);
  ObstaclePath path;
  path.obstacle = 0;
  path.times = {0.0, 3.0};
  Eigen::Isometry3d end = forearm.X_W_O;
  end.translation() = wrist + Eigen::Vector3d(0.0, 0.0, -0.05);  // down through the wrist
  path.poses = {forearm.X_W_O, end};
  scene.paths.push_back(path);
  scene.limitations.singularities = false;
  for (FilterMode mode : {FilterMode::kOff, FilterMode::kTrTr, FilterMode::kTtRr, FilterMode::kQp}) {
    SimulationOptions options;
    options.mode = mode;
    Simulation sim(scene, options);
    while (sim.time() < 3.0) sim.step(VectorT::Zero(6));
    std::printf("moving forearm, %s: contacts %d, min clearance %.4f m\n", toString(mode),
                sim.contacts(), sim.minClearanceProtected());
    if (mode == FilterMode::kOff) {
      EXPECT_GT(sim.contacts(), 0);
    } else {
      EXPECT_EQ(sim.contacts(), 0) << toString(mode);
      EXPECT_GE(sim.minClearanceProtected(), 0.0) << toString(mode);
    }
  }
}

TEST(Simulation, OperatorCompletesCh1WaypointsInTheSlidingModes) {
  expectSlidingModesComplete("ch1-waypoints");
}

TEST(Simulation, OperatorCompletesCh3ZonesInTheSlidingModes) {
  expectSlidingModesComplete("ch3-zones");
}

}  // namespace
}  // namespace glissade
