// 1,000 seeded adversarial episodes with dynamics: random starts, obstacles next to the arm and
// commands that push into the limitations. In the sliding modes no link penetrates an obstacle
// beyond 1 mm, no joint passes its limit, nothing is NaN.
#include <gtest/gtest.h>

#include <cstdio>
#include <random>

#include "engine/test_robots.h"
#include "glissade/sim/simulation.h"

namespace glissade {
namespace {

using testing::loadAssetRobot;
using testing::randomConfiguration;

// Smallest signed distance between the arm at `data` and one obstacle.
double clearanceTo(const RobotModel& robot, const KinematicsData& data, const ObstacleModel& o) {
  CollisionWorld world(robot, {o});
  world.setArmPose(data);
  double clearance = 1e9;
  for (int i = 0; i < static_cast<int>(world.capsules().size()); ++i) {
    clearance = std::min(clearance, world.distance(ArmGeometry::kCapsules, i, 0).distance);
  }
  return clearance;
}

// A scene with the robot at a random configuration and three obstacles 5 mm to 5 cm from
// random points of its links (each obstacle clear of the whole arm).
Scene randomScene(const RobotModel& robot, std::mt19937* rng) {
  Scene scene;
  scene.name = "adversarial";
  scene.robot = robot;
  scene.limitations.activation_distance = 0.03;
  scene.q_start = randomConfiguration(robot, rng, 0.1);
  KinematicsData data(robot);
  forwardKinematics(robot, scene.q_start, &data);
  std::normal_distribution<double> g;
  std::uniform_real_distribution<double> u(0.0, 1.0);
  const std::vector<ArmCapsule> caps = armCapsules(robot);
  for (int k = 0; k < 3; ++k) {
    for (int attempt = 0; attempt < 200; ++attempt) {
      int idx;
      do {
        idx = std::uniform_int_distribution<int>(0, static_cast<int>(caps.size()) - 1)(*rng);
      } while (caps[idx].link == data.chain.front());  // not the link at the base
      const CapsuleModel& cap = caps[idx].capsule;
      const Eigen::Isometry3d& X = data.X_W_L[caps[idx].link];
      const Eigen::Vector3d p = X * (cap.p_L_a + u(*rng) * (cap.p_L_b - cap.p_L_a));
      // a direction perpendicular to the capsule's axis
      const Eigen::Vector3d axis = (X.linear() * (cap.p_L_b - cap.p_L_a)).normalized();
      Eigen::Vector3d dir(g(*rng), g(*rng), g(*rng));
      if (axis.allFinite()) dir -= dir.dot(axis) * axis;
      dir.normalize();
      ObstacleModel o;
      o.name = "o" + std::to_string(k);
      const double size = 0.03 + 0.1 * u(*rng);
      const double gap = 0.005 + 0.045 * u(*rng);
      if (k % 2 == 0) {
        o.shape = ObstacleShape::kSphere;
        o.radius = size;
      } else {
        o.shape = ObstacleShape::kBox;
        o.half_extents = Eigen::Vector3d(size, size, size);
        o.X_W_O.linear() = Eigen::Quaterniond::FromTwoVectors(Eigen::Vector3d::UnitX(), dir).toRotationMatrix();
      }
      o.X_W_O.translation() = p + dir * (cap.radius + gap + size);
      if (clearanceTo(robot, data, o) > 0.002) {
        scene.obstacles.push_back(o);
        break;
      }
    }
  }
  return scene;
}

struct SweepResult {
  int episodes = 0;
  int penetrations = 0;      // episodes with a penetration beyond 1 mm
  int joint_violations = 0;  // episodes with a joint past its limit by more than 1 mrad
  int nan = 0;
  int contacts = 0;          // contact onsets (Bullet's pipeline)
  double worst_penetration = 0.0;
  long limited_ticks = 0;    // ticks with a limitation shaping the command
};

SweepResult sweep(FilterMode mode, int episodes, unsigned seed,
                  const std::vector<RobotModel>& robots = {loadAssetRobot("ur5"), loadAssetRobot("jaco3")}) {
  std::mt19937 rng(seed);
  std::normal_distribution<double> g;
  SweepResult result;
  for (int e = 0; e < episodes; ++e) {
    const RobotModel& robot = robots[e % robots.size()];
    const Scene scene = randomScene(robot, &rng);
    SimulationOptions options;
    options.mode = mode;
    Simulation sim(scene, options);
    const int dim = robot.task_dim();
    double sign = 1.0;
    int flip_in = 20;
    bool penetrated = false, violated = false, nan = false;
    for (int tick = 0; tick < 200; ++tick) {
      // push into the current limitations, or towards the nearest obstacle, flipping often
      VectorT v = VectorT::Zero(dim);
      const LimitationSet& set = sim.controller().limitations();
      for (int i = 0; i < set.count; ++i) v -= set[i].normal;
      if (v.norm() < 1e-9) {
        const int o = tick % static_cast<int>(scene.obstacles.size());
        const Eigen::Vector3d to = scene.obstacles[o].X_W_O.translation() - sim.last().X_W_E.translation();
        v.head<3>() = to;
      }
      for (int i = 0; i < dim; ++i) v[i] += 0.3 * v.norm() * g(rng);
      if (--flip_in == 0) {
        sign = -sign;
        flip_in = std::uniform_int_distribution<int>(5, 60)(rng);
      }
      v *= sign * (0.25 / std::max(1e-9, v.norm()));
      const SimulationStep& s = sim.step(v);
      if (s.status != FilterStatus::kFree) ++result.limited_ticks;
      nan = nan || !s.q.allFinite() || !s.qd.allFinite();
      penetrated = penetrated || s.min_clearance_protected < -1e-3;
      result.worst_penetration = std::max(result.worst_penetration, -s.min_clearance_protected);
      for (int j = 0; j < robot.dof(); ++j) {
        const JointModel& joint = robot.joints[j];
        if (!joint.continuous && (s.q[j] < joint.q_min - 1e-3 || s.q[j] > joint.q_max + 1e-3)) {
          violated = true;
        }
      }
    }
    ++result.episodes;
    result.contacts += sim.contacts();
    result.penetrations += penetrated;
    result.joint_violations += violated;
    result.nan += nan;
  }
  return result;
}

void expectSafe(FilterMode mode, unsigned seed, int episodes = 1000,
                const std::vector<RobotModel>& robots = {loadAssetRobot("ur5"), loadAssetRobot("jaco3")}) {
  const SweepResult r = sweep(mode, episodes, seed, robots);
  std::printf("%s: %d episodes, %d penetrations > 1 mm (worst %.5f m), %d contacts, "
              "%d joint-limit violations, %d NaN, %ld limited ticks\n",
              toString(mode), r.episodes, r.penetrations, r.worst_penetration, r.contacts,
              r.joint_violations, r.nan, r.limited_ticks);
  EXPECT_EQ(r.penetrations, 0);
  EXPECT_EQ(r.contacts, 0);
  EXPECT_EQ(r.joint_violations, 0);
  EXPECT_EQ(r.nan, 0);
  EXPECT_GT(r.limited_ticks, 50 * episodes);  // the episodes do push into the limitations
}

TEST(SimulationSafety, TrTrAdversarialEpisodes) { expectSafe(FilterMode::kTrTr, 101); }
TEST(SimulationSafety, TtRrAdversarialEpisodes) { expectSafe(FilterMode::kTtRr, 202); }
// an arm with coupled (mimic) joints in its chain, their links among those kept clear
TEST(SimulationSafety, CoupledJointsAdversarialEpisodes) {
  expectSafe(FilterMode::kTrTr, 303, 300, {testing::ur5WithCoupledJoints()});
}

TEST(SimulationSafety, WithoutTheFilterTheSameEpisodesCollide) {
  // the sweep is able to fail: with the filter off, the same pushing runs into the obstacles
  // (the physics then stops the links at the surface, so contacts are what shows)
  const SweepResult r = sweep(FilterMode::kOff, 100, 101);
  std::printf("off: %d episodes, %d contacts, %d penetrations > 1 mm (worst %.4f m)\n",
              r.episodes, r.contacts, r.penetrations, r.worst_penetration);
  EXPECT_GT(r.contacts, 20);
}

}  // namespace
}  // namespace glissade
