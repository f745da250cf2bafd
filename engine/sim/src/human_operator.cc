#include "glissade/sim/human_operator.h"

#include <algorithm>
#include <cmath>
#include <utility>

#include "glissade/sim/standard_normal_vector.h"

namespace glissade {
namespace {

// The deflection of an aimed movement with `error` left: full beyond `approach`, then in
// proportion, never under `floor` [-].
double aimedDeflection(double error, double approach, double floor) {
  return std::clamp(error / std::max(approach, 1e-9), floor, 1.0);
}

// The rotation vector (axis times angle, base frame) taking the tool's orientation to the goal.
Eigen::Vector3d orientationError(const TaskTarget& goal, const Eigen::Isometry3d& X_W_E) {
  const Eigen::AngleAxisd e(goal.R_W * Eigen::Quaterniond(X_W_E.linear()).conjugate());
  return e.angle() * e.axis();
}

}  // namespace

HumanTask humanTaskOf(const Scene& scene) {
  HumanTask task;
  task.targets = scene.task;
  task.task_dim = scene.robot.task_dim();
  task.period = scene.period();
  return task;
}

HumanOperator::HumanOperator(HumanTask task, const HumanOperatorParameters& params, unsigned seed)
    : task_(std::move(task)), params_(params), rng_(seed),
      // Kinova's pads start in translation; those who drive several axes use "both"
      space_(params.several_axes ? PadSpace::kBoth : PadSpace::kTranslation),
      held_(VectorT::Zero(task_.task_dim)) {}

void HumanOperator::beginSwitch(double t, double duration) {
  switch_until_ = t + duration;
}

bool HumanOperator::toggleTo(PadSpace space, double t) {
  if (space_ == space || space_ == PadSpace::kBoth) return false;
  space_ = space;
  ++toggles_;
  beginSwitch(t, params_.toggle_time);
  return true;
}

void HumanOperator::beginDetour(double t) {
  // the blocked translation, reversed, on the same stick (no switch)
  const Eigen::Vector3d blocked = held_.head<3>();
  held_.setZero();
  if (blocked.norm() > 0.0) {
    held_.head<3>() = -params_.detour_deflection * params_.max_linear_speed * blocked.normalized();
  }
  ++detours_;
  detour_until_ = t + params_.back_off_time;
  sideways_pending_ = true;
  distance_history_.clear();
  activity_ = HumanActivity::kDetouring;
}

void HumanOperator::beginSideways(const Eigen::Vector3d& e_W, double tolerance, double t) {
  held_.setZero();
  const bool rotate = task_.task_dim == 6 && detours_ % 2 == 0;
  if (rotate) {
    // a rotation about a base axis not yet tried for this target, at rotation deflection
    if (escapes_tried_ == 0x3f) escapes_tried_ = 0;
    int untried[6];
    int n = 0;
    for (int k = 0; k < 6; ++k) {
      if (!(escapes_tried_ & (1 << k))) untried[n++] = k;
    }
    const int pick = untried[uniformInt(rng_, 0, n - 1)];
    escapes_tried_ |= 1 << pick;
    const int axis = pick / 2;
    const double sign = pick % 2 ? -1.0 : 1.0;
    bool switching = toggleTo(PadSpace::kRotation, t);
    if (!switching && axis_ != 3 + axis && !params_.several_axes) {
      ++axis_switches_;
      beginSwitch(t, params_.axis_switch_time);
      switching = true;
    }
    axis_ = 3 + axis;
    held_[3 + axis] = sign * params_.rotation_deflection * params_.max_angular_speed;
  } else if (params_.several_axes) {
    // a sideways direction, at random
    const Eigen::Vector3d to_goal = e_W.normalized();
    Eigen::Vector3d side = standardNormalVector(rng_);
    side -= side.dot(to_goal) * to_goal;
    if (side.norm() > 1e-9) {
      held_.head<3>() = params_.detour_deflection * params_.max_linear_speed * side.normalized();
    }
  } else {
    // another translation axis and sign not yet tried for this target, those towards the
    // target first
    const int current = axis_ >= 0 && axis_ < 3 ? axis_ : 0;
    int preferred[4], untried[4];
    int n_preferred = 0, n_untried = 0;
    for (int attempt = 0; attempt < 2 && n_untried == 0; ++attempt) {
      if (attempt == 1) sideways_tried_ = 0;
      for (int bit = 0; bit < 6; ++bit) {
        const int k = bit / 2;
        if (k == current || (sideways_tried_ & (1 << bit))) continue;
        untried[n_untried++] = bit;
        const double sign = bit % 2 ? -1.0 : 1.0;
        if (sign * e_W[k] > params_.aim_fraction * tolerance) preferred[n_preferred++] = bit;
      }
    }
    const int bit = n_preferred > 0 ? preferred[uniformInt(rng_, 0, n_preferred - 1)]
                                    : untried[uniformInt(rng_, 0, n_untried - 1)];
    sideways_tried_ |= 1 << bit;
    const int other = bit / 2;
    const double sign = bit % 2 ? -1.0 : 1.0;
    toggleTo(PadSpace::kTranslation, t);
    if (axis_ != other) {
      ++axis_switches_;
      beginSwitch(t, std::max(switch_until_ - t, params_.axis_switch_time));
    }
    axis_ = other;
    held_[other] = sign * params_.detour_deflection * params_.max_linear_speed;
  }
  detour_until_ = std::max(t, switch_until_) + params_.detour_time;
  distance_history_.clear();
  activity_ = HumanActivity::kDetouring;
}

void HumanOperator::chooseRotationTrial(const Eigen::Vector3d& error_W, double angle, double t) {
  // the perceived direction of the rotation to make: the true one, blurred
  const double noise = params_.rotation_perception_noise;
  const Eigen::Vector3d perceived = error_W.normalized() + noise * standardNormalVector(rng_);
  const double speed = params_.rotation_deflection * params_.max_angular_speed *
                       aimedDeflection(angle, params_.approach_angle, params_.min_deflection);
  held_.setZero();
  if (params_.several_axes) {
    rot_direction_ = perceived.normalized();
    held_.tail<3>() = speed * rot_direction_;
  } else {
    // the base axis that seems to matter most, in the direction that seems right, unless
    // that was tried in vain since the last progress
    if (rot_failed_ == 0x3f) rot_failed_ = 0;
    int best = -1;
    double best_size = -1.0;
    for (int bit = 0; bit < 6; ++bit) {
      if (rot_failed_ & (1 << bit)) continue;
      const int k = bit / 2;
      const double sign = bit % 2 ? -1.0 : 1.0;
      // the size the operator gives this choice: large when it agrees with the perception
      const double size = sign * perceived[k];
      if (size > best_size) {
        best_size = size;
        best = bit;
      }
    }
    const int k = best / 2;
    rot_sign_ = best % 2 ? -1.0 : 1.0;
    // slowing as the tool comes round about this axis
    const double axis_speed = params_.rotation_deflection * params_.max_angular_speed *
                              aimedDeflection(std::abs(error_W[k]), params_.approach_angle,
                                              params_.min_deflection);
    if (rot_axis_ >= 0 && rot_axis_ != k) {
      ++axis_switches_;
      beginSwitch(t, params_.axis_switch_time);
    }
    rot_axis_ = k;
    axis_ = 3 + k;
    held_[3 + k] = rot_sign_ * axis_speed;
  }
  rot_trial_start_angle_ = angle;
  rot_best_angle_ = angle;
  rot_trial_end_ = std::max(t, switch_until_) + params_.rotation_trial_time;
  activity_ = HumanActivity::kRotating;
}

void HumanOperator::judgeRotationTrial(const Eigen::Vector3d& error_W, double angle, double t) {
  if (rot_trial_end_ < 0.0) {
    chooseRotationTrial(error_W, angle, t);
    return;
  }
  rot_best_angle_ = std::min(rot_best_angle_, angle);
  const bool improved = rot_trial_start_angle_ - rot_best_angle_ > params_.rotation_progress;
  // getting worse again after getting better: the operator stops there, as a person does
  const bool overshot = improved && angle > rot_best_angle_ + params_.rotation_progress;
  // slowing as the angle closes (about the trial's axis, one axis at a time)
  const double closing = params_.several_axes || rot_axis_ < 0 ? angle : std::abs(error_W[rot_axis_]);
  const double speed = params_.rotation_deflection * params_.max_angular_speed *
                       aimedDeflection(closing, params_.approach_angle, params_.min_deflection);
  if (!overshot && t < rot_trial_end_) {
    // the trial goes on, slowing as the angle closes
    if (params_.several_axes) {
      held_.tail<3>() = speed * rot_direction_;
    } else {
      held_[3 + rot_axis_] = rot_sign_ * speed;
    }
    return;
  }
  if (improved && !overshot && rot_trial_start_angle_ - angle > params_.rotation_progress) {
    // still improving at the end: on the same way for another trial
    rot_failed_ = 0;
    rot_trial_start_angle_ = angle;
    rot_best_angle_ = angle;
    rot_trial_end_ = t + params_.rotation_trial_time;
    if (params_.several_axes) {
      held_.tail<3>() = speed * rot_direction_;
    } else {
      held_[3 + rot_axis_] = rot_sign_ * speed;
    }
    return;
  }
  if (improved) {
    // it worked, up to a point: this axis is as good as it gets for now, another next
    rot_failed_ = params_.several_axes ? 0 : 3 << (rot_axis_ * 2);
  } else if (!params_.several_axes) {
    // it did not: this axis and sign are ruled out until something works
    rot_failed_ |= 1 << (rot_axis_ * 2 + (rot_sign_ < 0 ? 1 : 0));
  }
  chooseRotationTrial(error_W, angle, t);
}

void HumanOperator::decide(const HumanObservation& seen) {
  const TaskTarget& goal = task_.targets[seen.target];
  if (seen.target != target_) {
    // a new target: what was learnt about the last one does not carry over
    target_ = seen.target;
    distance_history_.clear();
    detour_until_ = -1.0;
    detours_ = 0;
    escapes_tried_ = 0;
    sideways_tried_ = 0;
    sideways_pending_ = false;
    rot_trial_end_ = -1.0;
    rot_failed_ = 0;
  }
  const double now = seen.t;
  // a detour runs its course: the step back, then the sideways move
  if (now < detour_until_) return;
  const Eigen::Vector3d e_W = goal.p_W - seen.X_W_E.translation();
  if (sideways_pending_) {
    sideways_pending_ = false;
    beginSideways(e_W, goal.tolerance, now);
    return;
  }
  const double distance = e_W.norm();
  const double band = params_.aim_fraction * goal.tolerance;
  Eigen::Vector3d e_R = Eigen::Vector3d::Zero();
  double angle = 0.0;
  const bool orients = task_.task_dim == 6 && goal.has_orientation;
  if (orients) {
    e_R = orientationError(goal, seen.X_W_E);
    angle = e_R.norm();
  }
  const bool rotation_needed = orients && angle > params_.aim_fraction * goal.angle_tolerance;
  const bool translation_needed = params_.several_axes
                                      ? distance > band
                                      : e_W.cwiseAbs().maxCoeff() > band;

  // blocked: no progress over stall_time while translating; try something else
  const std::size_t window =
      static_cast<std::size_t>(std::lround(params_.stall_time / task_.period));
  if (activity_ == HumanActivity::kTranslating && distance_history_.size() >= window &&
      distance_history_.front() - distance_history_.back() < params_.stall_distance) {
    beginDetour(now);
    return;
  }

  const bool was_translating = activity_ == HumanActivity::kTranslating;
  if (params_.several_axes) {
    // several axes at once in "both": straight at the target, and the rotation search
    held_.setZero();
    if (translation_needed) {
      held_.head<3>() = params_.max_linear_speed *
                        aimedDeflection(distance, params_.approach_distance, params_.min_deflection) *
                        e_W.normalized();
    }
    if (rotation_needed) {
      // the translation just set is kept through the trial's choice
      const Eigen::Vector3d v = held_.head<3>();
      judgeRotationTrial(e_R, angle, now);
      held_.head<3>() = v;
    } else {
      rot_trial_end_ = -1.0;
    }
    activity_ = translation_needed ? HumanActivity::kTranslating
                : rotation_needed  ? HumanActivity::kRotating
                                   : HumanActivity::kIdle;
  } else if (translation_needed && (space_ == PadSpace::kTranslation || distance > goal.tolerance ||
                                    !rotation_needed)) {
    // one axis at a time, position first: the axis with the largest error, kept until done
    if (toggleTo(PadSpace::kTranslation, now)) {
      held_.setZero();
      activity_ = HumanActivity::kSwitching;
      return;
    }
    int axis = axis_;
    if (axis < 0 || axis > 2 || std::abs(e_W[axis]) <= band) {
      e_W.cwiseAbs().maxCoeff(&axis);
    }
    if (axis_ >= 0 && axis != axis_) {
      ++axis_switches_;
      beginSwitch(now, params_.axis_switch_time);
    }
    axis_ = axis;
    held_.setZero();
    held_[axis] = (e_W[axis] > 0 ? 1.0 : -1.0) * params_.max_linear_speed *
                  aimedDeflection(std::abs(e_W[axis]), params_.approach_distance,
                                  params_.min_deflection);
    activity_ = HumanActivity::kTranslating;
  } else if (rotation_needed) {
    // one base axis at a time, by trial and error
    if (toggleTo(PadSpace::kRotation, now)) {
      held_.setZero();
      activity_ = HumanActivity::kSwitching;
      rot_trial_end_ = -1.0;
      return;
    }
    judgeRotationTrial(e_R, angle, now);
    activity_ = HumanActivity::kRotating;
  } else {
    held_.setZero();
    activity_ = HumanActivity::kIdle;
  }
  if (activity_ != HumanActivity::kTranslating || !was_translating) distance_history_.clear();
}

VectorT HumanOperator::command(const HumanObservation& seen_now) {
  const double t = seen_now.t;
  // the reaction time: act on what was seen reaction_time ago
  const std::size_t delay_ticks =
      static_cast<std::size_t>(std::lround(params_.reaction_time / task_.period));
  seen_.push_back(seen_now);
  while (seen_.size() > delay_ticks + 1) seen_.pop_front();
  const HumanObservation& seen = seen_.front();
  const VectorT zero = VectorT::Zero(task_.task_dim);
  if (gaveUp(t)) {
    activity_ = HumanActivity::kGaveUp;
    return zero;
  }
  if (seen.target < 0 || seen.target >= static_cast<int>(task_.targets.size())) {
    activity_ = HumanActivity::kIdle;
    return zero;
  }
  // a new Stroop word: the eyes go to it, the command is held or let go meanwhile
  if (seen.stroop_word >= 0 && seen.stroop_word != last_word_) {
    last_word_ = seen.stroop_word;
    glance_until_ = t + params_.stroop_glance_time;
    glance_release_ = uniform01(rng_) < params_.stroop_release_probability;
  }
  if (t < glance_until_) {
    // the eyes are away: nothing seen, nothing decided; what was being done resumes after
    if (activity_ != HumanActivity::kGlancing) resume_ = activity_;
    activity_ = HumanActivity::kGlancing;
    return glance_release_ ? zero : held_;
  }
  // back from a glance: a decision at once, on what was being done
  const bool glanced = activity_ == HumanActivity::kGlancing;
  if (glanced) activity_ = resume_;
  // the stick released for an axis switch or a toggle
  if (t < switch_until_) return zero;
  // progress watch for the blocked test, on what is seen
  if (activity_ == HumanActivity::kTranslating) {
    distance_history_.push_back((task_.targets[seen.target].p_W - seen.X_W_E.translation()).norm());
    const std::size_t window =
        static_cast<std::size_t>(std::lround(params_.stall_time / task_.period));
    while (distance_history_.size() > window) distance_history_.pop_front();
  }
  // the held command, reconsidered every decision period
  if (t >= next_decision_ || glanced) {
    HumanObservation at = seen;
    at.t = t;
    decide(at);
    ++decisions_;
    next_decision_ = t + params_.decision_period;
    if (t < switch_until_) return zero;
  }
  return held_;
}

}  // namespace glissade
