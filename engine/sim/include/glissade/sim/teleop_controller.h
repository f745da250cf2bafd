// One control tick of shared-control teleoperation: limitations, filter, joint velocities.
#pragma once

#include <vector>

#include "glissade/controllers/joint_velocity_solver.h"
#include "glissade/controllers/limitation_builder.h"
#include "glissade/controllers/velocity_filter.h"
#include "glissade/geometry/collision_world.h"

namespace glissade {

// Everything that tunes a TeleopController.
struct TeleopConfig {
  FilterMode mode = FilterMode::kTrTr;
  LimitationOptions limitations;
  VelocityFilterConfig filter;  // task_dim and period are taken from the robot and `period`
  DampingParameters damping;
  double period = 0.002;  // control period [s]
};

// What one tick produced.
struct TickResult {
  VectorQ qd;                 // joint velocities to send [rad/s]
  VectorT v_executed;         // J qd: the end-effector velocity they give [m/s, rad/s]
  FilterOutput filter;        // the filtered command and its status
  JointVelocityResult joints; // speed scaling and joint-limit clamps
  double condition_number = 1.0;
  double min_clearance = 1e9; // smallest signed distance to a protected obstacle [m]
  long invalid_states = 0;    // ticks held still because q or J was not finite, so far
};

// The control tick: q and the user's command in, joint velocities out.
//   1. forward kinematics, end-effector Jacobian and its damped inverse;
//   2. signed distances to nearby obstacles (Bullet, culled);
//   3. limitations at the end effector (obstacles, joint limits, singularities, zones);
//   4. the selected filter;
//   5. joint velocities by damped least squares and speed scaling.
class TeleopController {
 public:
  TeleopController(const RobotModel& robot, CollisionWorld* world,
                   std::vector<ProtectionZone> zones, const TeleopConfig& config);

  // Runs one tick at configuration q and joint velocities qd (measured) with command v_user.
  const TickResult& tick(const VectorQ& q, const VectorQ& qd, const VectorT& v_user);
  // The same, with the arm taken to move at the joint velocities the last tick sent (exact
  // for a drive that follows its commands at once).
  const TickResult& tick(const VectorQ& q, const VectorT& v_user) { return tick(q, result_.qd, v_user); }

  void setMode(FilterMode mode) { filter_.setMode(mode); }
  FilterMode mode() const { return filter_.mode(); }
  void reset() { filter_.reset(); }

  const RobotModel& robot() const { return robot_; }
  const KinematicsData& kinematics() const { return kinematics_; }
  const MatrixTQ& jacobian() const { return J_; }
  const DampedInverse& inverse() const { return inverse_; }
  const LimitationSet& limitations() const { return limitations_; }
  const std::vector<GeometryDistance>& distances() const { return distances_; }
  const TickResult& result() const { return result_; }
  LimitationBuilder& builder() { return builder_; }
  VelocityFilter& filter() { return filter_; }

 private:
  const RobotModel& robot_;
  CollisionWorld* world_;
  std::vector<ProtectionZone> zones_;
  TeleopConfig config_;
  KinematicsData kinematics_;
  MatrixTQ J_;
  DampedInverse inverse_;
  LimitationBuilder builder_;
  VelocityFilter filter_;
  JointVelocitySolver joint_solver_;
  std::vector<double> cull_distances_;  // per piece of arm geometry
  std::vector<GeometryDistance> distances_;
  LimitationSet limitations_;
  TickResult result_;
};

// The joint limits of a robot model as plain vectors (+-inf for continuous joints).
JointLimits jointLimits(const RobotModel& robot);

}  // namespace glissade
