// One control tick in the simulator: the distances from glissade's Bullet world, then the whole
// algorithm of controllers/ (ControlTick).
#pragma once

#include <vector>

#include "glissade/controllers/control_tick.h"
#include "glissade/geometry/collision_world.h"

namespace glissade {

// The control tick with its distance source:
//   1. the distance each piece of arm geometry must be queried within (ControlTick);
//   2. signed distances to the obstacles within it (CollisionWorld, culled);
//   3. ControlTick::tick: limitations, filter, joint velocities.
class TeleopController {
 public:
  TeleopController(const RobotModel& robot, CollisionWorld* world,
                   std::vector<ProtectionZone> zones, const TeleopConfig& config);

  // Runs one tick at configuration q and joint velocities qd (measured) with command v_user.
  const TickResult& tick(const VectorQ& q, const VectorQ& qd, const VectorT& v_user);
  // The same, with the arm taken to move at the joint velocities the last tick sent (exact
  // for a drive that follows its commands at once).
  const TickResult& tick(const VectorQ& q, const VectorT& v_user) { return tick(q, result().qd, v_user); }

  void setMode(FilterMode mode) { tick_.setMode(mode); }
  FilterMode mode() const { return tick_.mode(); }
  void reset() { tick_.reset(); }

  const RobotModel& robot() const { return tick_.robot(); }
  const KinematicsData& kinematics() const { return tick_.kinematics(); }
  // Forward kinematics at q, kept for a tick at the same q (ControlTick::kinematicsAt).
  const KinematicsData& kinematicsAt(const VectorQ& q) { return tick_.kinematicsAt(q); }
  const MatrixTQ& jacobianAt(const VectorQ& q) { return tick_.jacobianAt(q); }
  const MatrixTQ& jacobian() const { return tick_.jacobian(); }
  const DampedInverse& inverse() const { return tick_.inverse(); }
  const LimitationSet& limitations() const { return tick_.limitations(); }
  const std::vector<GeometryDistance>& distances() const { return distances_; }
  const TickResult& result() const { return tick_.result(); }
  LimitationBuilder& builder() { return tick_.builder(); }
  VelocityFilter& filter() { return tick_.filter(); }
  const ControlTick& controlTick() const { return tick_; }

 private:
  CollisionWorld* world_;
  ControlTick tick_;
  std::vector<GeometryDistance> distances_;
};

}  // namespace glissade
