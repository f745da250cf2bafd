// The arm as a Bullet btMultiBody under gravity, driven by velocity motors with torque limits,
// among the obstacles, with Bullet's own contact pipeline (engine-internal: Bullet types).
#pragma once

#include <memory>
#include <vector>

#include "glissade/geometry/obstacle.h"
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
  // Links overlapping an obstacle now (a start inside it) pass through it without contact
  // forces until they have left it: the solver would otherwise fling the arm out at metres
  // per second. Leaving it, and not going deeper, is then the controller's work.
  void excuseOverlaps();
  // One control period of dynamics: the motors track qd_target within their torque limits,
  // as a robot's velocity interface does. Its reference velocity ramps to qd_target within
  // the joints' acceleration limits (JointModel::qdd_max, all joints together), and its servo
  // follows the position the reference adds up to (within kMaxFollowingError), so a zero
  // command holds the arm where it is instead of letting it sag under gravity at the velocity
  // motor's residual.
  void step(const VectorQ& qd_target);

  // How far the commanded position may run ahead of a blocked joint [rad]: no wind-up.
  static constexpr double kMaxFollowingError = 0.02;
  // How fast the servo closes the position error [1/s].
  static constexpr double kPositionGain = 20.0;
  // Moves a scripted obstacle (kinematic body).
  void setObstaclePose(int i, const Eigen::Isometry3d& X_W_O);

  const VectorQ& q() const { return q_; }
  const VectorQ& qd() const { return qd_; }
  // For every obstacle, whether a link touches (within 10 um) or overlaps it now (Bullet's
  // manifolds).
  const std::vector<bool>& contacts() const { return contacts_; }
  // Pose of link i's frame as the multibody has it (for cross-checks with the kinematics).
  Eigen::Isometry3d linkPose(int i) const;

 private:
  void readState();
  void updateContacts();
  void releaseExcused();

  struct Impl;
  std::unique_ptr<Impl> impl_;
  VectorQ q_, qd_;
  VectorQ q_ref_;   // the position the reference velocities add up to
  VectorQ qd_ref_;  // the reference velocity, ramping toward the command
  std::vector<bool> contacts_;
};

}  // namespace glissade
