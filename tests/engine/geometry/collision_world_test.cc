// CollisionWorld: its arm geometry (link capsules, collision points) follows the joints, its
// distances are signedDistance's (tests/engine/geometry/signed_distance_test.cc) between the
// arm's pieces and each obstacle shape, with the witness points on the arm and on the obstacle;
// and the culling, protection filter and moving obstacles of queryDistances.
// One suite named after the file, so that `ctest -R CollisionWorld` selects these tests.
#include "glissade/geometry/collision_world.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <numbers>
#include <string>
#include <vector>

#include "geometry/box_corners.h"
#include "geometry/closed_forms.h"
#include "geometry/obstacle_models.h"
#include "geometry/rng.h"
#include "glissade/kinematics/kinematics.h"

namespace glissade {
namespace {

using glissade::testing::boxCorners;
using glissade::testing::boxObstacle;
using glissade::testing::capsuleObstacle;
using glissade::testing::CoreSd;
using glissade::testing::cylinderObstacle;
using glissade::testing::hullObstacle;
using glissade::testing::kTol;
using glissade::testing::pointBox;
using glissade::testing::pose;
using glissade::testing::Rng;
using glissade::testing::segmentBox;
using glissade::testing::sphereObstacle;

using Eigen::Isometry3d;
using Eigen::Vector3d;

// ---------------------------------------------------------------------------------------------
// Tiny robots and scenes.

JointModel revoluteJoint(const std::string& name) {
  JointModel j;
  j.name = name;
  j.q_min = -std::numbers::pi;
  j.q_max = std::numbers::pi;
  j.qd_max = 1.0;
  j.torque_max = 10.0;
  return j;
}

// One revolute joint; its link carries `capsules` and the collision points `points`.
RobotModel oneLinkRobot(std::vector<CapsuleModel> capsules,
                        std::vector<CollisionPointModel> points = {}) {
  RobotModel robot;
  robot.name = "one_link";
  robot.joints.push_back(revoluteJoint("j0"));
  LinkModel link;
  link.name = "l0";
  link.mass = 1.0;
  link.capsules = std::move(capsules);
  robot.links.push_back(link);
  robot.points = std::move(points);
  return robot;
}

VectorQ jointValues(std::initializer_list<double> values) {
  VectorQ q(static_cast<int>(values.size()));
  int i = 0;
  for (double v : values) q[i++] = v;
  return q;
}

// Runs the forward kinematics of `robot` at q and places the arm; returns the link poses.
std::vector<Isometry3d> poseArm(const RobotModel& robot, const VectorQ& q, CollisionWorld* world) {
  KinematicsData data(robot);
  forwardKinematics(robot, q, &data);
  world->setArmPose(data);
  return data.X_W_L;
}

// ---------------------------------------------------------------------------------------------
// The world: geometry bookkeeping, witness points, culling, protection and moving obstacles.

// Two links: link 0 with one capsule along its x axis, link 1 (0.5 further along x) with two.
RobotModel twoLinkRobot() {
  RobotModel robot;
  robot.name = "two_link";
  robot.joints = {revoluteJoint("j0"), revoluteJoint("j1")};
  robot.joints[1].X_parent_joint.translation() = Vector3d(0.5, 0, 0);
  robot.links.resize(2);
  robot.links[0].name = "l0";
  robot.links[0].capsules = {{Vector3d(0.05, 0, 0), Vector3d(0.45, 0, 0), 0.04}};
  robot.links[1].name = "l1";
  robot.links[1].capsules = {{Vector3d(0.05, 0, 0), Vector3d(0.3, 0, 0), 0.03},
                             {Vector3d(0.3, 0, 0), Vector3d(0.4, 0, 0.1), 0.02}};
  robot.points = {{0, Vector3d(0.25, 0, 0), 0.04}, {1, Vector3d(0.2, 0, 0), 0.03}};
  return robot;
}

TEST(CollisionWorld, GeometryOfEveryLinkFollowsTheJoints) {
  const RobotModel robot = twoLinkRobot();
  const ObstacleModel box = boxObstacle(Vector3d(0.1, 0.1, 0.1), pose(Vector3d(0.3, 0.6, 0), 0.3,
                                                                      Vector3d::UnitZ()));
  CollisionWorld world(robot, {box});
  ASSERT_EQ(world.capsules().size(), 3u);
  EXPECT_EQ(world.capsules()[0].link, 0);
  EXPECT_EQ(world.capsules()[1].link, 1);
  EXPECT_EQ(world.capsules()[2].link, 1);
  EXPECT_EQ(armCapsules(robot).size(), 3u);
  EXPECT_EQ(world.obstacles().size(), 1u);

  Rng rng(51);
  double worst = 0;
  for (int k = 0; k < 50; ++k) {
    const VectorQ q = jointValues({rng.uniform(-std::numbers::pi, std::numbers::pi), rng.uniform(-std::numbers::pi, std::numbers::pi)});
    const std::vector<Isometry3d> X_W_L = poseArm(robot, q, &world);
    const Isometry3d X_O_W = box.X_W_O.inverse();
    auto checkCapsules = [&] {
      for (int i = 0; i < 3; ++i) {
        const ArmCapsule& c = world.capsules()[i];
        const GeometryDistance g = world.distance(ArmGeometry::kCapsules, i, 0);
        EXPECT_EQ(g.link, c.link);
        EXPECT_EQ(g.geometry, i);
        EXPECT_EQ(g.obstacle, 0);
        const CoreSd core = segmentBox(X_O_W * (X_W_L[c.link] * c.capsule.p_L_a),
                                       X_O_W * (X_W_L[c.link] * c.capsule.p_L_b), box.half_extents);
        worst = std::max(worst, std::abs(g.distance - (core.sd - c.capsule.radius)));
      }
    };
    auto checkPoints = [&] {
      for (int i = 0; i < 2; ++i) {
        const CollisionPointModel& p = robot.points[i];
        const GeometryDistance g = world.distance(ArmGeometry::kPoints, i, 0);
        EXPECT_EQ(g.link, p.link);
        EXPECT_EQ(g.geometry, i);
        const Vector3d c_O = X_O_W * (X_W_L[p.link] * p.p_L);
        worst = std::max(worst, std::abs(g.distance - (pointBox(c_O, box.half_extents).sd - p.radius)));
      }
    };
    // each geometry is placed when first asked for after a move: in either order, and after
    // poses at which it was not asked for at all
    switch (k % 4) {
      case 0: checkCapsules(), checkPoints(); break;
      case 1: checkPoints(), checkCapsules(); break;
      case 2: checkPoints(); break;
      default: checkCapsules(); break;
    }
  }
  EXPECT_LT(worst, kTol);
}

TEST(CollisionWorld, QueryCullsFarObstaclesAndFiltersUnprotected) {
  // one capsule along x from (0, 0, 0) to (0.4, 0, 0), radius 0.05, at q = 0
  const RobotModel robot = oneLinkRobot({{Vector3d(0, 0, 0), Vector3d(0.4, 0, 0), 0.05}},
                                        {{0, Vector3d(0.0, 0, 0), 0.05}, {0, Vector3d(0.4, 0, 0), 0.05}});
  std::vector<ObstacleModel> obstacles = {
      boxObstacle(Vector3d(0.1, 0.1, 0.1), pose(Vector3d(0.2, 0, 0.25), 0, Vector3d::UnitZ())),
      sphereObstacle(0.1, pose(Vector3d(0.2, 3.0, 0), 0, Vector3d::UnitZ())),
      cylinderObstacle(0.05, 0.3, pose(Vector3d(0.6, 0, 0), 0, Vector3d::UnitZ()))};
  obstacles[2].is_protected = false;
  CollisionWorld world(robot, obstacles);
  poseArm(robot, jointValues({0.0}), &world);
  // the closed forms: the box 0.1 above the capsule, the sphere 2.85 away, the cylinder 0.1
  const double expected[3] = {0.25 - 0.1 - 0.05, 3.0 - 0.1 - 0.05, 0.6 - 0.05 - 0.4 - 0.05};

  std::vector<GeometryDistance> out(5);  // stale entries are cleared
  out.reserve(16);
  auto obstaclesIn = [&](const std::vector<GeometryDistance>& d) {
    std::vector<int> ids;
    for (const GeometryDistance& g : d) ids.push_back(g.obstacle);
    std::sort(ids.begin(), ids.end());
    return ids;
  };
  world.queryDistances(ArmGeometry::kCapsules, 0.3, false, &out);
  EXPECT_EQ(obstaclesIn(out), (std::vector<int>{0, 2}));
  for (const GeometryDistance& g : out) {
    EXPECT_NEAR(g.distance, expected[g.obstacle], kTol);
    EXPECT_EQ(g.geometry, 0);
    EXPECT_EQ(g.link, 0);
    const GeometryDistance direct = world.distance(ArmGeometry::kCapsules, 0, g.obstacle);
    EXPECT_EQ(g.distance, direct.distance);
    EXPECT_EQ(g.p_W_arm, direct.p_W_arm);
  }
  world.queryDistances(ArmGeometry::kCapsules, 0.3, true, &out);
  EXPECT_EQ(obstaclesIn(out), (std::vector<int>{0}));
  world.queryDistances(ArmGeometry::kCapsules, 0.01, false, &out);
  EXPECT_TRUE(out.empty());
  world.queryDistances(ArmGeometry::kCapsules, 5.0, false, &out);
  EXPECT_EQ(obstaclesIn(out), (std::vector<int>{0, 1, 2}));
  for (const GeometryDistance& g : out) EXPECT_NEAR(g.distance, expected[g.obstacle], kTol);
  world.queryDistances(ArmGeometry::kCapsules, 5.0, true, &out);
  EXPECT_EQ(obstaclesIn(out), (std::vector<int>{0, 1}));

  // points: the one at x = 0.4 is 0.1 from the cylinder; both are near the box
  world.queryDistances(ArmGeometry::kPoints, 0.3, false, &out);
  int cylinder_hits = 0;
  for (const GeometryDistance& g : out) {
    EXPECT_NE(g.obstacle, 1);
    if (g.obstacle == 2) {
      ++cylinder_hits;
      EXPECT_EQ(g.geometry, 1);
      EXPECT_NEAR(g.distance, 0.1, kTol);
    }
    if (g.obstacle == 0) {
      const Vector3d c(g.geometry == 0 ? 0.0 : 0.4, 0, 0);
      EXPECT_NEAR(g.distance, pointBox(c - Vector3d(0.2, 0, 0.25), Vector3d::Constant(0.1)).sd - 0.05,
                  kTol);
    }
  }
  EXPECT_EQ(cylinder_hits, 1);
  EXPECT_EQ(out.size(), 3u);  // both points to the box, one to the cylinder
}

// clearance()'s branch and bound against the plain minimum over every row of queryDistances
// at the same horizon: random scenes of every obstacle shape, some unprotected, some
// overlapping the arm, random arm poses; the minima must be the same numbers.
TEST(CollisionWorld, ClearanceIsTheMinimumOverEveryRowWithinTheHorizon) {
  Rng rng(2024);
  const RobotModel robot = twoLinkRobot();
  const double horizon = 0.25;
  int overlapping = 0, pruned_scenes = 0, capped = 0;
  for (int scene = 0; scene < 300; ++scene) {
    std::vector<ObstacleModel> obstacles;
    const int count = 1 + static_cast<int>(rng.uniform(0, 12));
    for (int i = 0; i < count; ++i) {
      const Isometry3d X = pose(rng.inBox(Vector3d(0.9, 0.9, 0.5)), rng.uniform(0, 3), rng.unit());
      const double size = rng.uniform(0.02, 0.2);
      switch (static_cast<int>(rng.uniform(0, 5))) {
        case 0: obstacles.push_back(boxObstacle(Vector3d(size, 0.5 * size, 1.5 * size), X)); break;
        case 1: obstacles.push_back(sphereObstacle(size, X)); break;
        case 2: obstacles.push_back(cylinderObstacle(size, 2 * size, X)); break;
        case 3: obstacles.push_back(capsuleObstacle(0.5 * size, 2 * size, X)); break;
        default:
          obstacles.push_back(hullObstacle(boxCorners(Vector3d(size, size, 0.3 * size)),
                                           rng.uniform(0, 0.02), X));
      }
      obstacles.back().is_protected = rng.uniform(0, 1) < 0.7;
    }
    CollisionWorld world(robot, obstacles);
    poseArm(robot, jointValues({rng.uniform(-3, 3), rng.uniform(-3, 3)}), &world);
    for (const ArmGeometry geometry : {ArmGeometry::kCapsules, ArmGeometry::kPoints}) {
      std::vector<GeometryDistance> rows;
      world.queryDistances(geometry, horizon, false, &rows);
      double any = horizon, protected_only = horizon;
      for (const GeometryDistance& d : rows) {
        any = std::min(any, d.distance);
        if (obstacles[d.obstacle].is_protected) protected_only = std::min(protected_only, d.distance);
      }
      const CollisionWorld::Clearance c = world.clearance(geometry, horizon);
      SCOPED_TRACE(::testing::Message() << "scene " << scene << ", " << rows.size() << " rows");
      EXPECT_EQ(c.any, any);
      EXPECT_EQ(c.protected_only, protected_only);
      overlapping += any < 0.0;
      capped += protected_only == horizon;
      pruned_scenes += rows.size() > 1;
    }
  }
  // the sweep covers penetration, nothing within the horizon and scenes with pairs to prune
  EXPECT_GT(overlapping, 10);
  EXPECT_GT(capped, 10);
  EXPECT_GT(pruned_scenes, 100);
}

TEST(CollisionWorld, SetObstaclePoseMovesTheObstacle) {
  const RobotModel robot = oneLinkRobot({{Vector3d(0, 0, 0), Vector3d(0.4, 0, 0), 0.05}});
  CollisionWorld world(robot, {sphereObstacle(0.1, pose(Vector3d(0.2, 3.0, 0), 0, Vector3d::UnitZ()))});
  poseArm(robot, jointValues({0.0}), &world);
  std::vector<GeometryDistance> out;
  world.queryDistances(ArmGeometry::kCapsules, 0.5, false, &out);
  EXPECT_TRUE(out.empty());
  EXPECT_NEAR(world.distance(ArmGeometry::kCapsules, 0, 0).distance, 2.85, kTol);

  // over the end of the capsule, then beside its middle
  const Isometry3d near = pose(Vector3d(0.6, 0, 0.1), 0.4, Vector3d(1, 1, 0));
  world.setObstaclePose(0, near);
  EXPECT_TRUE(world.obstacles()[0].X_W_O.isApprox(near));
  const double expected = std::hypot(0.2, 0.1) - 0.15;
  GeometryDistance g = world.distance(ArmGeometry::kCapsules, 0, 0);
  EXPECT_NEAR(g.distance, expected, kTol);
  EXPECT_LT((g.n_W - Vector3d(-0.2, 0, -0.1).normalized()).norm(), kTol);
  EXPECT_LT((g.p_W_obstacle - (Vector3d(0.6, 0, 0.1) + 0.1 * Vector3d(-0.2, 0, -0.1).normalized())).norm(), kTol);
  world.queryDistances(ArmGeometry::kCapsules, 0.5, false, &out);
  ASSERT_EQ(out.size(), 1u);
  EXPECT_NEAR(out[0].distance, expected, kTol);

  world.setObstaclePose(0, pose(Vector3d(0.25, -0.12, 0), 0, Vector3d::UnitZ()));
  g = world.distance(ArmGeometry::kCapsules, 0, 0);
  EXPECT_NEAR(g.distance, 0.12 - 0.15, kTol);
  EXPECT_LT((g.n_W - Vector3d::UnitY()).norm(), kTol);
  EXPECT_LT((g.p_W_arm - Vector3d(0.25, -0.05, 0)).norm(), kTol);

  // and away again: culled
  world.setObstaclePose(0, pose(Vector3d(-2, 0, 0), 0, Vector3d::UnitZ()));
  world.queryDistances(ArmGeometry::kCapsules, 0.5, false, &out);
  EXPECT_TRUE(out.empty());
}


// The world keeps each pair's distance until the arm or that obstacle moves: after any sequence
// of arm moves (some to the same pose again), obstacle moves, queries and clearances, in any
// order, every answer is exactly that of a new world made at the current poses.
TEST(CollisionWorld, KeptDistancesAreThoseOfANewWorldAtTheSamePoses) {
  Rng rng(77);
  const RobotModel robot = twoLinkRobot();
  std::vector<ObstacleModel> obstacles;
  for (int i = 0; i < 4; ++i) {
    const Isometry3d X = pose(rng.inBox(Vector3d(0.6, 0.6, 0.2)), rng.uniform(0, 3), rng.unit());
    obstacles.push_back(i % 2 ? sphereObstacle(0.08, X) : boxObstacle(Vector3d(0.1, 0.05, 0.08), X));
  }
  CollisionWorld world(robot, obstacles);
  VectorQ q = jointValues({0.3, -0.4});
  poseArm(robot, q, &world);
  int arm_moves = 0, obstacle_moves = 0, compared = 0;
  for (int step = 0; step < 400; ++step) {
    switch (static_cast<int>(rng.uniform(0, 4))) {
      case 0:  // the arm moves, or is given the pose it has
        if (rng.uniform(0, 1) < 0.7) {
          q = jointValues({rng.uniform(-2, 2), rng.uniform(-2, 2)});
          ++arm_moves;
        }
        poseArm(robot, q, &world);
        break;
      case 1: {  // one obstacle moves
        const int o = static_cast<int>(rng.uniform(0, 4));
        obstacles[o].X_W_O = pose(rng.inBox(Vector3d(0.6, 0.6, 0.2)), rng.uniform(0, 3), rng.unit());
        world.setObstaclePose(o, obstacles[o].X_W_O);
        ++obstacle_moves;
        break;
      }
      default: {  // a question, against a new world
        CollisionWorld fresh(robot, obstacles);
        poseArm(robot, q, &fresh);
        const ArmGeometry g = rng.uniform(0, 1) < 0.5 ? ArmGeometry::kCapsules : ArmGeometry::kPoints;
        SCOPED_TRACE(::testing::Message() << "step " << step);
        if (rng.uniform(0, 1) < 0.5) {
          const CollisionWorld::Clearance c = world.clearance(g, 0.25);
          const CollisionWorld::Clearance e = fresh.clearance(g, 0.25);
          EXPECT_EQ(c.any, e.any);
          EXPECT_EQ(c.protected_only, e.protected_only);
        } else {
          std::vector<GeometryDistance> rows, expected;
          world.queryDistances(g, 0.3, false, &rows);
          fresh.queryDistances(g, 0.3, false, &expected);
          // the same rows, in the order of each world's own bounding-volume tree
          for (std::vector<GeometryDistance>* v : {&rows, &expected}) {
            std::sort(v->begin(), v->end(), [](const GeometryDistance& a, const GeometryDistance& b) {
              return std::make_pair(a.geometry, a.obstacle) < std::make_pair(b.geometry, b.obstacle);
            });
          }
          ASSERT_EQ(rows.size(), expected.size());
          for (std::size_t r = 0; r < rows.size(); ++r) {
            EXPECT_EQ(rows[r].geometry, expected[r].geometry);
            EXPECT_EQ(rows[r].obstacle, expected[r].obstacle);
            EXPECT_EQ(rows[r].distance, expected[r].distance);
            EXPECT_EQ(rows[r].p_W_arm, expected[r].p_W_arm);
            EXPECT_EQ(rows[r].p_W_obstacle, expected[r].p_W_obstacle);
            ++compared;
          }
        }
      }
    }
  }
  EXPECT_GT(arm_moves, 30);
  EXPECT_GT(obstacle_moves, 30);
  EXPECT_GT(compared, 100);
}

// One obstacle of each shape 0.2 above the arm (its lowest point at z = 0.25 over x = 0.2): the
// capsule and the collision point of link 0 report the distance, the normal and the witness
// points of each on the arm (below) and on the obstacle (above), with their indices.
TEST(CollisionWorld, WitnessPointsOnTheArmAndOnEachObstacleShape) {
  const RobotModel robot = oneLinkRobot({{Vector3d(0, 0, 0), Vector3d(0.4, 0, 0), 0.05}},
                                        {{0, Vector3d(0.2, 0, 0), 0.05}});
  const Isometry3d X = pose(Vector3d(0.2, 0, 0.35), 0.3, Vector3d::UnitZ());  // turned about z
  const Isometry3d X_across = pose(Vector3d(0.2, 0, 0.3), std::numbers::pi / 2, Vector3d::UnitX());
  const std::vector<ObstacleModel> obstacles = {
      boxObstacle(Vector3d(0.1, 0.08, 0.1), X), sphereObstacle(0.1, X),
      cylinderObstacle(0.1, 0.2, X),
      capsuleObstacle(0.05, 0.3, X_across),  // along y, across the arm's capsule
      hullObstacle(boxCorners(Vector3d(0.08, 0.1, 0.1)), 0, X)};
  CollisionWorld world(robot, obstacles);
  poseArm(robot, jointValues({0.0}), &world);
  for (ArmGeometry geometry : {ArmGeometry::kCapsules, ArmGeometry::kPoints}) {
    for (int o = 0; o < static_cast<int>(obstacles.size()); ++o) {
      SCOPED_TRACE(std::string(toString(obstacles[o].shape)) +
                   (geometry == ArmGeometry::kPoints ? ", point" : ", capsule"));
      const GeometryDistance g = world.distance(geometry, 0, o);
      EXPECT_EQ(g.link, 0);
      EXPECT_EQ(g.geometry, 0);
      EXPECT_EQ(g.obstacle, o);
      EXPECT_NEAR(g.distance, 0.2, kTol);
      EXPECT_LT((g.n_W + Vector3d::UnitZ()).norm(), kTol);
      EXPECT_NEAR(g.p_W_arm.z(), 0.05, kTol);
      EXPECT_NEAR(g.p_W_obstacle.z(), 0.25, kTol);
      EXPECT_LT((g.p_W_arm - g.p_W_obstacle - g.distance * g.n_W).norm(), kTol);
      // under a face or a cap, the capsule along x touches along a stretch of it
      const ObstacleShape shape = obstacles[o].shape;
      if (geometry == ArmGeometry::kPoints || shape == ObstacleShape::kSphere ||
          shape == ObstacleShape::kCapsule) {
        EXPECT_LT((g.p_W_arm - Vector3d(0.2, 0, 0.05)).norm(), kTol);
        EXPECT_LT((g.p_W_obstacle - Vector3d(0.2, 0, 0.25)).norm(), kTol);
      } else {
        EXPECT_NEAR(g.p_W_arm.y(), 0, kTol);
        EXPECT_NEAR(g.p_W_arm.x(), 0.2, 0.11);  // under the obstacle
      }
    }
  }
}

}  // namespace
}  // namespace glissade
