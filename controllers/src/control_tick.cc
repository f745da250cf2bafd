#include "glissade/controllers/control_tick.h"

#include <algorithm>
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

ControlTick::ControlTick(const RobotModel& robot, std::vector<ProtectionZone> zones,
                         const TeleopConfig& config)
    : robot_(robot),
      zones_(std::move(zones)),
      config_(config),
      kinematics_(robot),
      inverse_(config.damping),
      builder_(robot, limitationOptions(config)),
      filter_(filterConfig(robot, config)),
      joint_solver_(jointLimits(robot), config.period) {
  filter_.setMode(config.mode);
  std::size_t capsules = 0;
  for (const LinkModel& link : robot.links) capsules += link.capsules.size();
  cull_distances_.assign(std::max(capsules, robot.points.size()), 0.0);
  q_kinematics_ = VectorQ::Constant(robot.dof(), std::numeric_limits<double>::quiet_NaN());
  result_.qd = VectorQ::Zero(robot.dof());
  result_.v_executed = VectorT::Zero(robot.task_dim());
}

const KinematicsData& ControlTick::kinematicsAt(const VectorQ& q) {
  if ((q.array() == q_kinematics_.array()).all()) return kinematics_;  // never true for a NaN
  forwardKinematics(robot_, q, &kinematics_);
  q_kinematics_ = q;
  jacobian_current_ = false;
  return kinematics_;
}

const MatrixTQ& ControlTick::jacobianAt(const VectorQ& q) {
  kinematicsAt(q);
  if (!jacobian_current_) {
    endEffectorJacobian(robot_, kinematics_, &J_);
    jacobian_current_ = true;
  }
  return J_;
}

const std::vector<double>& ControlTick::cullDistances(const VectorQ& q, const VectorQ& qd) {
  kinematicsAt(q);
  builder_.cullDistances(kinematics_, qd, builder_.options().geometry, &cull_distances_);
  return cull_distances_;
}

void ControlTick::holdStill() {
  // a broken measurement is answered by holding still, and counted
  ++result_.invalid_states;
  limitations_.clear();
  result_.qd.setZero(robot_.dof());
  result_.v_executed.setZero(robot_.task_dim());
  result_.filter.v_filtered.setZero(robot_.task_dim());
  result_.filter.status = FilterStatus::kInvalidState;
  result_.filter.active_count = 0;
  result_.joints = JointVelocityResult{};
  result_.joints.non_finite = true;
}

const TickResult& ControlTick::tick(const VectorQ& q, const VectorQ& qd, const VectorT& v_user,
                                    const std::vector<GeometryDistance>& distances) {
  // kinematics and the damped inverse
  jacobianAt(q);
  if (!q.allFinite() || !qd.allFinite() || !J_.allFinite()) {
    holdStill();
    return result_;
  }
  inverse_.compute(J_);
  result_.condition_number = inverse_.conditionNumber();
  result_.min_clearance = kNoDistance;
  for (const GeometryDistance& d : distances) {
    result_.min_clearance = std::min(result_.min_clearance, d.distance);
  }

  // limitations and filter
  builder_.build(kinematics_, qd, J_, inverse_, distances, zones_, &limitations_);
  filter_.update(FilterInput{v_user, &limitations_}, &result_.filter);

  // joint velocities
  result_.joints = joint_solver_.solve(J_, inverse_, q, result_.filter.v_filtered, &result_.qd);
  result_.v_executed = J_ * result_.qd;
  return result_;
}

}  // namespace glissade
