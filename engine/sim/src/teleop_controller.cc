#include "glissade/sim/teleop_controller.h"

#include <limits>

namespace glissade {
namespace {

VelocityFilterConfig filterConfig(const RobotModel& robot, const TeleopConfig& config) {
  VelocityFilterConfig f = config.filter;
  f.task_dim = robot.task_dim();
  f.period = config.period;
  return f;
}

LimitationOptions limitationOptions(const TeleopConfig& config) {
  LimitationOptions o = config.limitations;
  o.period = config.period;
  return o;
}

}  // namespace

JointLimits jointLimits(const RobotModel& robot) {
  const int n = robot.dof();
  JointLimits limits{VectorQ(n), VectorQ(n), VectorQ(n)};
  const double inf = std::numeric_limits<double>::infinity();
  for (int i = 0; i < n; ++i) {
    const JointModel& j = robot.joints[i];
    limits.q_min[i] = j.continuous ? -inf : j.q_min;
    limits.q_max[i] = j.continuous ? inf : j.q_max;
    limits.qd_max[i] = j.qd_max;
  }
  return limits;
}

TeleopController::TeleopController(const RobotModel& robot, CollisionWorld* world,
                                   std::vector<ProtectionZone> zones, const TeleopConfig& config)
    : robot_(robot),
      world_(world),
      zones_(std::move(zones)),
      config_(config),
      kinematics_(robot),
      inverse_(config.damping),
      builder_(robot, limitationOptions(config)),
      filter_(filterConfig(robot, config)),
      joint_solver_(jointLimits(robot), config.period) {
  filter_.setMode(config.mode);
  const std::size_t pieces = std::max(world_->capsules().size(), robot.points.size());
  cull_distances_.assign(pieces, 0.0);
  distances_.reserve(pieces * std::max<std::size_t>(1, world_->obstacles().size()));
  result_.qd = VectorQ::Zero(robot.dof());
  result_.v_executed = VectorT::Zero(robot.task_dim());
}

const TickResult& TeleopController::tick(const VectorQ& q, const VectorQ& qd,
                                         const VectorT& v_user) {
  // kinematics and the damped inverse
  forwardKinematics(robot_, q, &kinematics_);
  endEffectorJacobian(robot_, kinematics_, &J_);
  if (!q.allFinite() || !qd.allFinite() || !J_.allFinite()) {
    // a broken measurement is answered by holding still, and counted
    ++result_.invalid_states;
    limitations_.clear();
    distances_.clear();
    result_.qd.setZero(robot_.dof());
    result_.v_executed.setZero(robot_.task_dim());
    result_.filter.v_filtered.setZero(robot_.task_dim());
    result_.filter.status = FilterStatus::kInvalidState;
    result_.filter.active_count = 0;
    result_.joints = JointVelocityResult{};
    result_.joints.non_finite = true;
    return result_;
  }
  inverse_.compute(J_);
  result_.condition_number = inverse_.conditionNumber();

  // distances to the obstacles near the arm
  world_->setArmPose(kinematics_);
  builder_.cullDistances(kinematics_, qd, builder_.options().geometry, &cull_distances_);
  world_->queryDistances(builder_.options().geometry, cull_distances_, true, &distances_);
  result_.min_clearance = 1e9;
  for (const GeometryDistance& d : distances_) {
    result_.min_clearance = std::min(result_.min_clearance, d.distance);
  }

  // limitations and filter
  builder_.build(kinematics_, qd, J_, inverse_, distances_, zones_, &limitations_);
  FilterInput input{v_user, &limitations_};
  filter_.update(input, &result_.filter);

  // joint velocities
  result_.joints = joint_solver_.solve(J_, inverse_, q, result_.filter.v_filtered, &result_.qd);
  result_.v_executed = J_ * result_.qd;
  return result_;
}

}  // namespace glissade
