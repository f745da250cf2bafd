// The arm as a Bullet btMultiBody under gravity, driven by velocity motors with torque limits,
// among the obstacles, with Bullet's own contact pipeline (engine-internal: Bullet types).
#pragma once

#include <memory>
#include <vector>

#include "glissade/engine/obstacle.h"
#include "glissade/kinematics/kinematics.h"

namespace glissade {

// Physics of one robot among static (or scripted) obstacles.
class PhysicsWorld {
 public:
  // `substeps` internal steps per control period `period`.
  PhysicsWorld(const RobotModel& robot, const std::vector<ObstacleModel>& obstacles,
               double period, int substeps);
  ~PhysicsWorld();
  PhysicsWorld(const PhysicsWorld&) = delete;
  PhysicsWorld& operator=(const PhysicsWorld&) = delete;

  // Puts the arm at q with velocity qd (no dynamics), and updates contacts.
  void setState(const VectorQ& q, const VectorQ& qd);
  // One control period of dynamics: the motors track qd_target within their torque limits.
  void step(const VectorQ& qd_target);
  // Moves a scripted obstacle (kinematic body).
  void setObstaclePose(int i, const Eigen::Isometry3d& X_W_O);

  const VectorQ& q() const { return q_; }
  const VectorQ& qd() const { return qd_; }
  // For every obstacle, whether a link touches or overlaps it now (Bullet's manifolds).
  const std::vector<bool>& contacts() const { return contacts_; }
  // Pose of link i's frame as the multibody has it (for cross-checks with the kinematics).
  Eigen::Isometry3d linkPose(int i) const;

 private:
  void readState();
  void updateContacts();

  struct Impl;
  std::unique_ptr<Impl> impl_;
  VectorQ q_, qd_;
  std::vector<bool> contacts_;
};

}  // namespace glissade
