#include "glissade/sim/teleop_controller.h"

#include <algorithm>

namespace glissade {

TeleopController::TeleopController(const RobotModel& robot, CollisionWorld* world,
                                   std::vector<ProtectionZone> zones, const TeleopConfig& config)
    : world_(world), tick_(robot, std::move(zones), config) {
  const std::size_t pieces = std::max(world_->capsules().size(), robot.points.size());
  distances_.reserve(pieces * std::max<std::size_t>(1, world_->obstacles().size()));
}

const TickResult& TeleopController::tick(const VectorQ& q, const VectorQ& qd,
                                         const VectorT& v_user) {
  const std::vector<double>& cull = tick_.cullDistances(q, qd);
  distances_.clear();
  if (q.allFinite() && qd.allFinite()) {
    world_->setArmPose(tick_.kinematics());
    world_->queryDistances(tick_.builder().options().geometry, cull, true, &distances_);
  }
  return tick_.tick(q, qd, v_user, distances_);
}

}  // namespace glissade
