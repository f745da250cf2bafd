// The whole algorithm of one control tick, with the distances to nearby geometry given:
//   1. forward kinematics, end-effector Jacobian and its damped inverse;
//   2. limitations at the end effector: obstacles (from `distances`), joint limits,
//      singularities, protection zones, braking (LimitationBuilder);
//   3. the selected velocity filter (VelocityFilter);
//   4. joint velocities by damped least squares and speed scaling (JointVelocitySolver).
// Plain Eigen in and out; the distances may come from any source (glissade's Bullet world, FCL,
// a depth camera). tick() never allocates and never throws: it is meant for a robot's own
// 1 kHz loop (controllers/README.md).
#pragma once

#include <vector>

#include "glissade/controllers/geometry_distance.h"
#include "glissade/controllers/joint_velocity_solver.h"
#include "glissade/controllers/limitation_builder.h"
#include "glissade/controllers/protection_zone.h"
#include "glissade/controllers/velocity_filter.h"
#include "glissade/kinematics/kinematics.h"

namespace glissade {

// Everything that tunes a tick.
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
  // smallest signed distance among `distances` [m]; infinity when there were none
  double min_clearance = kNoDistance;
  long invalid_states = 0;    // ticks held still because q, qd or J was not finite, so far
};

// The joint limits of a robot model as plain vectors (+-inf for continuous joints).
JointLimits jointLimits(const RobotModel& robot);

class ControlTick {
 public:
  ControlTick(const RobotModel& robot, std::vector<ProtectionZone> zones, const TeleopConfig& config);

  // The distance within which each piece of arm geometry (`options().geometry`'s capsules or
  // points, in armCapsules() or robot.points order) must be queried at configuration q and
  // joint velocities qd, braking included (LimitationBuilder::cullDistances): what the
  // distance source is asked for before tick(). Forward kinematics at q is computed here and
  // reused by tick() at the same q.
  const std::vector<double>& cullDistances(const VectorQ& q, const VectorQ& qd);

  // Runs one tick at configuration q and joint velocities qd (measured) with command v_user and
  // the signed distances of the arm's geometry to the obstacles near it at q.
  const TickResult& tick(const VectorQ& q, const VectorQ& qd, const VectorT& v_user,
                         const std::vector<GeometryDistance>& distances);

  // Forward kinematics at q, unless the last call computed it at exactly this q (a simulation
  // that measures the state it reached makes the next tick's kinematics this way).
  const KinematicsData& kinematicsAt(const VectorQ& q);
  // The end-effector Jacobian at q, kept with the kinematics in the same way.
  const MatrixTQ& jacobianAt(const VectorQ& q);

  void setMode(FilterMode mode) { filter_.setMode(mode); }
  FilterMode mode() const { return filter_.mode(); }
  void reset() { filter_.reset(); }

  const RobotModel& robot() const { return robot_; }
  const std::vector<ProtectionZone>& zones() const { return zones_; }
  // The settings it was made with (the mode and limitation options may have changed since).
  const TeleopConfig& config() const { return config_; }
  const KinematicsData& kinematics() const { return kinematics_; }
  const MatrixTQ& jacobian() const { return J_; }
  const DampedInverse& inverse() const { return inverse_; }
  const LimitationSet& limitations() const { return limitations_; }
  const TickResult& result() const { return result_; }
  LimitationBuilder& builder() { return builder_; }
  const LimitationBuilder& builder() const { return builder_; }
  VelocityFilter& filter() { return filter_; }
  const VelocityFilter& filter() const { return filter_; }

 private:
  void holdStill();

  const RobotModel& robot_;
  std::vector<ProtectionZone> zones_;
  TeleopConfig config_;
  KinematicsData kinematics_;
  VectorQ q_kinematics_;  // the q kinematics_ holds (NaN: none yet)
  MatrixTQ J_;
  bool jacobian_current_ = false;  // J_ is that of kinematics_
  DampedInverse inverse_;
  LimitationBuilder builder_;
  VelocityFilter filter_;
  JointVelocitySolver joint_solver_;
  std::vector<double> cull_distances_;  // per piece of arm geometry
  LimitationSet limitations_;
  TickResult result_;
};

}  // namespace glissade
