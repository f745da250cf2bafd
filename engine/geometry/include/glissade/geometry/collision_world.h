// The Bullet world of one robot: its link geometry and the convex obstacles, queried for exact
// margin-free signed distances (GJK, and EPA when they overlap).
#pragma once

#include <memory>
#include <vector>

#include "glissade/controllers/geometry_distance.h"
#include "glissade/geometry/obstacle.h"
#include "glissade/kinematics/kinematics.h"

namespace glissade {

// The world: built once from the robot and the obstacles. Not thread-safe.
class CollisionWorld {
 public:
  CollisionWorld(const RobotModel& robot, std::vector<ObstacleModel> obstacles);
  ~CollisionWorld();
  CollisionWorld(const CollisionWorld&) = delete;
  CollisionWorld& operator=(const CollisionWorld&) = delete;

  // Places the arm geometry from the link poses of `kinematics` (kept; the pieces of a geometry
  // are placed from them when a query first asks for that geometry).
  void setArmPose(const KinematicsData& kinematics);
  // Moves obstacle i (a scripted obstacle).
  void setObstaclePose(int i, const Eigen::Isometry3d& X_W_O);
  // Sets the velocity of obstacle i: its frame origin's linear velocity and its angular
  // velocity, both in the world [m/s, rad/s]. Zero for static obstacles.
  void setObstacleVelocity(int i, const Eigen::Vector3d& v_W, const Eigen::Vector3d& w_W);

  // Signed distances of every piece of `geometry` to every obstacle within `cull_distance` of
  // it (bounding boxes grown by that distance, culled by a btDbvt: far obstacles cost almost
  // nothing). `protected_only` leaves out unprotected obstacles. Appends to `out` after
  // clearing it; reserve its capacity once to keep the tick allocation-free.
  void queryDistances(ArmGeometry geometry, double cull_distance, bool protected_only,
                      std::vector<GeometryDistance>* out);
  // The same with a cull distance per piece of arm geometry (`cull_distances[g]` for capsule
  // or point g, in the order of capsules() or the robot's points).
  void queryDistances(ArmGeometry geometry, const std::vector<double>& cull_distances,
                      bool protected_only, std::vector<GeometryDistance>* out);

  // The smallest signed distances of `geometry` to any obstacle and to a protected one, each
  // capped at `horizon` [m]: the minima of queryDistances(geometry, horizon, ...)'s rows, found
  // by branch and bound: candidate pairs nearest bounding boxes first, and an exact distance
  // only for a pair whose boxes touch or are nearer than the smallest distance found so far
  // (the gap between two boxes apart bounds the distance between what they hold from below).
  struct Clearance {
    double any;             // to every obstacle [m]
    double protected_only;  // to the protected obstacles [m]
  };
  Clearance clearance(ArmGeometry geometry, double horizon);

  // The exact signed distance between one arm geometry and one obstacle, no culling.
  GeometryDistance distance(ArmGeometry geometry, int index, int obstacle) const;

  const std::vector<ObstacleModel>& obstacles() const { return obstacles_; }
  const std::vector<ArmCapsule>& capsules() const { return capsules_; }

 private:
  template <typename Cull>
  void query(ArmGeometry geometry, Cull cull, bool protected_only, std::vector<GeometryDistance>* out);

  struct Impl;
  std::vector<ObstacleModel> obstacles_;
  std::vector<Eigen::Vector3d> v_W_obstacles_, w_W_obstacles_;
  std::vector<ArmCapsule> capsules_;
  std::unique_ptr<Impl> impl_;
};

}  // namespace glissade
