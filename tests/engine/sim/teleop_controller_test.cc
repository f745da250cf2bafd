// The whole control tick on the UR5 and the 3-DOF Jaco with real Bullet obstacles: the safety
// properties over seeded random cases, and the thesis's TR-TR vs T-T/R-R contrast.
#include "glissade/sim/teleop_controller.h"

#include <gtest/gtest.h>

#include <limits>
#include <random>

#include "allocation_counter.h"
#include "engine/test_robots.h"
#include "glissade/scene/scene_scans.h"
#include "glissade/sim/simulation.h"
#include "glissade/sim/synthetic_operator.h"

namespace glissade {
namespace {

using testing::loadAssetRobot;
using testing::randomConfiguration;

// A random convex obstacle whose surface passes at signed distance `gap` from p_W, on the side
// of direction `dir`.
ObstacleModel obstacleNear(const Eigen::Vector3d& p_W, const Eigen::Vector3d& dir, double gap,
                           std::mt19937* rng) {
  std::uniform_real_distribution<double> size(0.03, 0.15);
  ObstacleModel o;
  o.name = "near";
  if ((*rng)() % 2) {
    o.shape = ObstacleShape::kSphere;
    o.radius = size(*rng);
    o.X_W_O.translation() = p_W + dir * (gap + o.radius);
  } else {
    o.shape = ObstacleShape::kBox;
    o.half_extents = Eigen::Vector3d(size(*rng), size(*rng), size(*rng));
    // a box face facing p_W: align the box's x axis with dir
    o.X_W_O.linear() = Eigen::Quaterniond::FromTwoVectors(Eigen::Vector3d::UnitX(), dir)
                           .toRotationMatrix();
    o.X_W_O.translation() = p_W + dir * (gap + o.half_extents.x());
  }
  return o;
}

struct Case {
  VectorQ q;
  std::vector<ObstacleModel> obstacles;
};

// A random configuration with two obstacles near random points of the arm.
Case randomCase(const RobotModel& robot, std::mt19937* rng) {
  Case c;
  c.q = randomConfiguration(robot, rng, 0.02);
  KinematicsData data(robot);
  forwardKinematics(robot, c.q, &data);
  const std::vector<ArmCapsule> caps = armCapsules(robot);
  std::normal_distribution<double> g;
  std::uniform_real_distribution<double> u(0.0, 1.0);
  for (int k = 0; k < 2; ++k) {
    // a link further out than the base, so that the arm can move the point
    int idx = 0;
    do {
      idx = std::uniform_int_distribution<int>(0, static_cast<int>(caps.size()) - 1)(*rng);
    } while (caps[idx].link == 0);
    const CapsuleModel& cap = caps[idx].capsule;
    const Eigen::Vector3d axis_L = cap.p_L_a + u(*rng) * (cap.p_L_b - cap.p_L_a);
    const Eigen::Vector3d dir = Eigen::Vector3d(g(*rng), g(*rng), g(*rng)).normalized();
    const Eigen::Vector3d surface = data.X_W_L[caps[idx].link] * axis_L + cap.radius * dir;
    c.obstacles.push_back(obstacleNear(surface, dir, std::uniform_real_distribution<double>(-0.005, 0.04)(*rng), rng));
  }
  return c;
}

// Over 1,000 seeded cases per robot and sliding mode: one tick with a command pushing into the
// limitations. The filtered command moves into none of the limitations within activation
// distance (including those only the first projection made active); the executed speed never
// exceeds the command; the distance to every near obstacle does not decrease to first order.
void expectSafeTicks(const char* name, FilterMode mode, unsigned seed,
                     ArmGeometry geometry = ArmGeometry::kCapsules) {
  const RobotModel robot = loadAssetRobot(name);
  std::mt19937 rng(seed);
  std::normal_distribution<double> g;
  int with_limitations = 0, sliding = 0, changed = 0;
  for (int k = 0; k < 1000; ++k) {
    Case c = randomCase(robot, &rng);
    CollisionWorld world(robot, c.obstacles);
    TeleopConfig config;
    config.mode = mode;
    config.limitations.geometry = geometry;
    TeleopController controller(robot, &world, {}, config);
    controller.tick(c.q, VectorT::Zero(robot.task_dim()));
    const LimitationSet before = controller.limitations();
    // push into the limitations: minus a positive mix of their normals, plus noise
    VectorT v = VectorT::Zero(robot.task_dim());
    for (int i = 0; i < before.count; ++i) v -= std::abs(g(rng)) * before[i].normal;
    for (int i = 0; i < v.size(); ++i) v[i] += 0.3 * g(rng);
    v *= 0.2 / std::max(1e-9, v.norm());
    const TickResult& r = controller.tick(c.q, v);
    const LimitationSet& set = controller.limitations();
    if (set.count > 0) ++with_limitations;
    if (r.filter.status == FilterStatus::kSliding) ++sliding;
    if (r.filter.status != FilterStatus::kFree) ++changed;
    for (int i = 0; i < set.count; ++i) {
      ASSERT_GE(set[i].normal.dot(r.filter.v_filtered), -1e-6 * v.norm())
          << name << " case " << k << " limitation " << i << " (" << toString(set[i].source) << ")";
    }
    ASSERT_LE(r.v_executed.norm(), v.norm() * (1 + 1e-9)) << name << " case " << k;
    ASSERT_TRUE(r.qd.allFinite());
    if (controller.inverse().lambda() > 0) continue;
    // first-order change of every near distance under the executed joint velocities
    Matrix6Q J_p;
    for (const GeometryDistance& d : controller.distances()) {
      if (d.distance >= config.limitations.activation_distance) continue;
      pointJacobian(robot, controller.kinematics(), d.link, d.p_W_arm, &J_p);
      const double rate = d.n_W.dot(J_p.topRows<3>() * r.qd);
      ASSERT_GE(rate, -1e-9) << name << " case " << k;
    }
  }
  // the cases must exercise the filter, not pass by avoiding it
  EXPECT_GT(with_limitations, 800) << name;
  EXPECT_GT(changed, 600) << name;
  EXPECT_GT(sliding, 20) << name;
}

TEST(TeleopController, Ur5TrTrTicksAreSafe) { expectSafeTicks("ur5", FilterMode::kTrTr, 1); }
TEST(TeleopController, Ur5TtRrTicksAreSafe) { expectSafeTicks("ur5", FilterMode::kTtRr, 2); }
TEST(TeleopController, Ur5QpTicksAreSafe) { expectSafeTicks("ur5", FilterMode::kQp, 3); }
TEST(TeleopController, JacoSlidingTicksAreSafe) { expectSafeTicks("jaco3", FilterMode::kTrTr, 4); }
TEST(TeleopController, JacoQpTicksAreSafe) { expectSafeTicks("jaco3", FilterMode::kQp, 5); }
TEST(TeleopController, Ur5TrTrTicksWithTheThesisPointsAreSafe) {
  expectSafeTicks("ur5", FilterMode::kTrTr, 6, ArmGeometry::kPoints);
}
TEST(TeleopController, JacoTicksWithTheThesisPointsAreSafe) {
  expectSafeTicks("jaco3", FilterMode::kTrTr, 7, ArmGeometry::kPoints);
}

TEST(TeleopController, NonFiniteStateHoldsStillAndIsCounted) {
  const RobotModel robot = loadAssetRobot("ur5");
  CollisionWorld world(robot, {});
  TeleopController controller(robot, &world, {}, TeleopConfig{});
  VectorQ q = VectorQ::Zero(6);
  q[2] = std::numeric_limits<double>::quiet_NaN();
  VectorT v = VectorT::Zero(6);
  v[0] = 0.1;
  const TickResult& r = controller.tick(q, v);
  EXPECT_EQ(r.filter.status, FilterStatus::kInvalidState);
  EXPECT_EQ(r.qd, VectorQ::Zero(6));
  EXPECT_EQ(r.invalid_states, 1);
  q[2] = 0.5;
  controller.tick(q, v);
  EXPECT_NE(controller.result().filter.status, FilterStatus::kInvalidState);
}

// A wall ahead of the UR5's wrist, turned 30 degrees about z, and the command
// [1, 0, 0, 0, 0, 0] into it (thesis Fig. 3.5 / 3.6), integrated kinematically.
struct ControllerWallRun {
  double rotation_deg = 0.0;  // orientation change of the tool over the run
  double slid_m = 0.0;        // displacement of the tool parallel to the wall
  double min_clearance = 1e9;
  int sliding_ticks = 0;
};

ControllerWallRun driveIntoWall(FilterMode mode, VectorQ q) {
  const RobotModel robot = loadAssetRobot("ur5");
  KinematicsData data(robot);
  forwardKinematics(robot, q, &data);
  const Eigen::Vector3d into(std::cos(M_PI / 6), std::sin(M_PI / 6), 0.0);  // into the wall
  double front = -1e9;
  for (const ArmCapsule& c : armCapsules(robot)) {
    for (const Eigen::Vector3d& p : {c.capsule.p_L_a, c.capsule.p_L_b}) {
      front = std::max(front, into.dot(data.X_W_L[c.link] * p) + c.capsule.radius);
    }
  }
  ObstacleModel wall;
  wall.name = "wall";
  wall.shape = ObstacleShape::kBox;
  wall.half_extents = Eigen::Vector3d(0.05, 1.0, 1.0);
  wall.X_W_O.linear() =
      Eigen::Quaterniond::FromTwoVectors(Eigen::Vector3d::UnitX(), into).toRotationMatrix();
  wall.X_W_O.translation() = (front + 0.03 + 0.05) * into + Eigen::Vector3d(0, 0, 0.4);
  CollisionWorld world(robot, {wall});
  TeleopConfig config;
  config.mode = mode;
  config.limitations.joint_limits = false;
  config.limitations.singularities = false;
  TeleopController controller(robot, &world, {}, config);
  VectorT v = VectorT::Zero(6);
  v[0] = 0.1;
  const Eigen::Matrix3d R0 = data.X_W_E.linear();
  const Eigen::Vector3d p0 = data.X_W_E.translation();
  ControllerWallRun run;
  for (int k = 0; k < 1500; ++k) {  // 3 s at 500 Hz
    const TickResult& r = controller.tick(q, v);
    run.min_clearance = std::min(run.min_clearance, r.min_clearance);
    if (r.filter.status == FilterStatus::kSliding) ++run.sliding_ticks;
    q += r.qd * config.period;
  }
  forwardKinematics(robot, q, &data);
  run.rotation_deg = Eigen::AngleAxisd(data.X_W_E.linear() * R0.transpose()).angle() * 180 / M_PI;
  const Eigen::Vector3d dp = data.X_W_E.translation() - p0;
  run.slid_m = (dp - into.dot(dp) * into).norm();
  return run;
}

// Upper arm forward, forearm folded back, tool down: the wrist meets the wall first.
VectorQ wallStart() {
  VectorQ q(6);
  q << M_PI, -0.6, 1.8, -2.5, -1.57, 0.0;
  return q;
}

TEST(TeleopController, Fig35TrTrRotatesAtTheWall) {
  // the limitation at the wrist has rotational components: TR-TR turns the tool to follow
  const ControllerWallRun run = driveIntoWall(FilterMode::kTrTr, wallStart());
  EXPECT_GT(run.sliding_ticks, 500);
  EXPECT_GT(run.rotation_deg, 0.5);
  EXPECT_GT(run.slid_m, 0.02);
  EXPECT_GE(run.min_clearance, -1e-3);
}

TEST(TeleopController, Fig36TtRrKeepsTheOrientationAndSlides) {
  const ControllerWallRun run = driveIntoWall(FilterMode::kTtRr, wallStart());
  EXPECT_GT(run.sliding_ticks, 500);
  EXPECT_LT(run.rotation_deg, 0.01);
  EXPECT_GT(run.slid_m, 0.02);
  EXPECT_GE(run.min_clearance, -1e-3);
}

// The per-piece cull (each capsule or point queried out to its own braking travel) loses no
// limitation: over seeded cases with obstacles up to 0.4 m away and joints moving up to their
// speed limits, the controller builds the same obstacle limitations as a builder given every
// distance, unculled.
TEST(TeleopController, CullingEachPieceByItsBrakingTravelLosesNoLimitation) {
  for (const char* name : {"ur5", "jaco3"}) {
    for (ArmGeometry geometry : {ArmGeometry::kCapsules, ArmGeometry::kPoints}) {
      RobotModel robot = loadAssetRobot(name);
      // the Jaco's drive has no acceleration limit: give it one, so that its braking counts too
      for (JointModel& j : robot.joints) j.qdd_max = std::min(j.qdd_max, 20.0);
      std::mt19937 rng(71);
      std::uniform_real_distribution<double> u(-1.0, 1.0);
      int widened = 0;
      for (int k = 0; k < 300; ++k) {
        Case c = randomCase(robot, &rng);
        for (ObstacleModel& o : c.obstacles) {
          o.X_W_O.translation() += 0.4 * std::abs(u(rng)) * Eigen::Vector3d(u(rng), u(rng), u(rng)).normalized();
        }
        VectorQ qd(robot.dof());
        for (int j = 0; j < robot.dof(); ++j) qd[j] = u(rng) * robot.joints[j].qd_max;
        CollisionWorld world(robot, c.obstacles);
        TeleopConfig config;
        config.limitations.geometry = geometry;
        config.limitations.joint_limits = false;
        config.limitations.singularities = false;
        TeleopController controller(robot, &world, {}, config);
        controller.tick(c.q, qd, VectorT::Zero(robot.task_dim()));
        // every distance, and the same builder
        std::vector<GeometryDistance> all;
        world.queryDistances(geometry, 10.0, true, &all);
        LimitationBuilder builder(robot, controller.builder().options());
        LimitationSet unculled;
        builder.build(controller.kinematics(), qd, controller.jacobian(), controller.inverse(), all,
                      {}, &unculled);
        const LimitationSet& culled = controller.limitations();
        ASSERT_EQ(culled.count, unculled.count) << name << " case " << k;
        for (int i = 0; i < culled.count; ++i) {
          EXPECT_EQ(culled[i].index, unculled[i].index) << name << " case " << k;
          EXPECT_EQ(culled[i].distance, unculled[i].distance) << name << " case " << k;
          if (culled[i].distance >= config.limitations.activation_distance) ++widened;
        }
      }
      // some limitations were there only because of their braking travel
      EXPECT_GT(widened, 10) << name;
    }
  }
}

// The tick with its Bullet world never allocates after warm-up, over recorded trials: the
// synthetic operator drives the simulator (dynamics on) through the thesis's scenes, the one with
// a moving forearm among them, in every mode; the recorded states and commands are then replayed
// through a fresh world and controller, each tick (obstacle poses, distance queries, limitations,
// filter, joint velocities) inside a window that counts every operator new and malloc.
TEST(TeleopController, TicksOfRecordedTrialsDoNotAllocate) {
  struct Recorded {
    VectorQ q, qd;
    VectorT v_user;
    double t;
  };
  const FilterMode modes[] = {FilterMode::kStop, FilterMode::kVsd, FilterMode::kTrTr, FilterMode::kTtRr, FilterMode::kQp};
  int limited = 0, queried = 0;
  for (const char* name : {"ch3-zones", "ch3-forearm", "ch1-corridor"}) {
    const Scene scene = loadSceneWithScans(resolveScenePath(name));
    for (const FilterMode mode : modes) {
      // record
      SimulationOptions options;
      options.mode = mode;
      Simulation sim(scene, options);
      SyntheticOperator op(scene, OperatorParameters{}, 3);
      std::vector<Recorded> trial;
      for (int k = 0; k < 1500; ++k) {
        const VectorT v = op.command(sim.time(), sim.last().X_W_E, sim.last().target);
        trial.push_back({sim.last().q, sim.last().qd, v, sim.time()});
        sim.step(v);
      }
      // replay
      CollisionWorld world(scene.robot, scene.obstacles);
      TeleopConfig config;
      config.mode = mode;
      config.period = scene.period();
      config.limitations = scene.limitations;
      TeleopController controller(scene.robot, &world, scene.zones, config);
      const int warm_up = 50;
      for (std::size_t k = 0; k < trial.size(); ++k) {
        const Recorded& r = trial[k];
        long news = 0;
        {
          testing::AllocationWindow window;
          for (const ObstaclePath& path : scene.paths) {
            world.setObstaclePose(path.obstacle, path.poseAt(r.t));
            world.setObstacleVelocity(path.obstacle, path.velocityAt(r.t), path.angularVelocityAt(r.t));
          }
          controller.tick(r.q, r.qd, r.v_user);
          news = window.news();
        }
        if (static_cast<int>(k) >= warm_up) {
          ASSERT_EQ(news, 0) << name << " " << toString(mode) << " tick " << k;
        }
        limited += controller.limitations().count > 0 ? 1 : 0;
        queried += controller.distances().empty() ? 0 : 1;
      }
    }
  }
  // the windows covered ticks with limitations and with distances to obstacles
  EXPECT_GT(limited, 1000);
  EXPECT_GT(queried, 1000);
}

}  // namespace
}  // namespace glissade
