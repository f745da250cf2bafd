#include "glissade/sim/synthetic_operator.h"

#include <cmath>

#include "glissade/sim/standard_normal_vector.h"

namespace glissade {

SyntheticOperator::SyntheticOperator(const Scene& scene, const OperatorParameters& params,
                                     unsigned seed)
    : scene_(scene), params_(params), rng_(seed),
      noise_state_(VectorT::Zero(scene.robot.task_dim())),
      detour_(VectorT::Zero(scene.robot.task_dim())) {}

VectorT SyntheticOperator::command(double t, const Eigen::Isometry3d& X_W_E, int target) {
  const int dim = scene_.robot.task_dim();
  VectorT v = VectorT::Zero(dim);
  // the reaction delay: act on what was seen `reaction_delay` ago
  const std::size_t delay_ticks =
      static_cast<std::size_t>(std::lround(params_.reaction_delay * scene_.control_rate));
  seen_.push_back(X_W_E);
  while (seen_.size() > delay_ticks + 1) seen_.pop_front();
  const Eigen::Isometry3d& seen = seen_.front();
  if (gaveUp(t) || target >= static_cast<int>(scene_.task.size())) return v;
  const TaskTarget& goal = scene_.task[target];

  // proportional pursuit with a speed limit
  Eigen::Vector3d linear = params_.gain * (goal.p_W - seen.translation());
  if (params_.one_axis_at_a_time) {
    Eigen::Index axis;
    linear.cwiseAbs().maxCoeff(&axis);
    const double keep = linear[axis];
    linear.setZero();
    linear[axis] = keep;
  }
  if (linear.norm() > params_.max_speed) linear *= params_.max_speed / linear.norm();
  v.head<3>() = linear;
  if (dim == 6 && goal.has_orientation) {
    const Eigen::AngleAxisd error(goal.R_W * Eigen::Quaterniond(seen.linear()).conjugate());
    Eigen::Vector3d angular = params_.angular_gain * error.angle() * error.axis();
    if (angular.norm() > params_.max_angular_speed) {
      angular *= params_.max_angular_speed / angular.norm();
    }
    v.tail<3>() = angular;
  }
  // no progress for a while: try something else for a moment
  const std::size_t window =
      static_cast<std::size_t>(std::lround(params_.stall_time * scene_.control_rate));
  if (target != history_target_) {
    error_history_.clear();
    history_target_ = target;
  }
  error_history_.push_back((goal.p_W - seen.translation()).norm());
  if (error_history_.size() > window) error_history_.pop_front();
  if (t >= detour_until_ && error_history_.size() == window &&
      error_history_.front() - error_history_.back() < params_.stall_distance) {
    detour_.setZero(dim);
    const Eigen::Vector3d to_goal = (goal.p_W - seen.translation()).normalized();
    Eigen::Vector3d side = standardNormalVector(rng_);
    side -= side.dot(to_goal) * to_goal;
    if (side.norm() > 1e-9) detour_.head<3>() = params_.detour_speed * side.normalized();
    // and back away a little: a person stopped by the arm lets go of the stick and backs off
    // (under `stop` nothing that pushes on into the limitation moves the arm at all)
    detour_.head<3>() -= params_.detour_back_off * to_goal;
    if (dim == 6) {
      const Eigen::Vector3d axis = standardNormalVector(rng_);
      detour_.tail<3>() = params_.detour_angular_speed * axis.normalized();
    }
    detour_until_ = t + params_.detour_time;
    error_history_.clear();
  }
  // during a detour the operator does only the detour: the pursuit is what got stuck
  if (t < detour_until_) v = detour_;

  // smooth seeded noise (first-order filtered white noise)
  const double a = std::exp(-scene_.period() / std::max(1e-6, params_.noise_correlation));
  for (int i = 0; i < 3; ++i) {
    noise_state_[i] = a * noise_state_[i] + std::sqrt(1 - a * a) * params_.noise * standardNormal(rng_);
  }
  v.head<3>() += noise_state_.head<3>();
  return v;
}

}  // namespace glissade
