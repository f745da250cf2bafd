// A human-like synthetic operator: a model of how the thesis's participants drove a robot arm
// with a pad, built from how people drive rather than from the results they got (parameters
// and their sources: human_operator_parameters.h). It sees what a person sees, the tool's pose
// (late by a reaction time), the targets, the time and whether a new Stroop word appeared, and
// nothing else: it is given no scene, no robot and no filter mode, so that it cannot drive one
// filter differently from another. It drives:
// - a pad with the Kinova-style space toggle (translation, rotation, both), full deflection
//   giving the app's default speeds; one axis at a time in the translation or rotation space
//   for most people, several at once in "both" for those who do;
// - intermittently: a command is held and reconsidered every decision period; changing axis
//   costs a switch time and toggling the space a toggle time, with the stick released;
// - translation straight at the target, slowing near it; when blocked, trial and error: a
//   step back, then another translation axis or direction not yet tried for this target,
//   and on a 6-D task, every second time, a rotation about a base axis not yet tried (the
//   rotation that frees the arm is left to find);
// - rotation towards a target orientation by trial and error about the base frame's axes,
//   slower than translation;
// - with its eyes off the arm for a glance at each Stroop word when the study divides its
//   attention; and giving up after a while.
// Its random draws go through glissade/sim/portable_random.h only, from one RandomEngine
// seeded with `seed`, in the order the operator takes them: one uniform01 when it notices a
// new Stroop word (does the hand let go?); at the sideways move of a detour, one uniformInt
// over the untried axis-sign pairs (one axis at a time) or three standardNormal for its
// direction (several axes); at a rotation detour, one uniformInt over the untried axis-sign
// pairs; at each rotation trial, three standardNormal for the noise of
// the perceived rotation axis.
#pragma once

#include <deque>
#include <vector>

#include <Eigen/Geometry>

#include "glissade/scene/scene.h"
#include "glissade/sim/human_operator_parameters.h"
#include "glissade/sim/portable_random.h"

namespace glissade {

// What the operator is told about the task: the targets in order, the command's dimension and
// the control period. Made from a scene by humanTaskOf, which copies these and nothing else.
struct HumanTask {
  std::vector<TaskTarget> targets;
  int task_dim = 6;       // 3: translation only, 6: translation and rotation
  double period = 0.002;  // control period [s]
};

// The task of `scene` as the operator is told it.
HumanTask humanTaskOf(const Scene& scene);

// What the operator sees at one tick.
struct HumanObservation {
  double t = 0.0;                                           // trial time [s]
  Eigen::Isometry3d X_W_E = Eigen::Isometry3d::Identity();  // the tool's pose, now
  int target = 0;                                           // the target shown (== count: done)
  int stroop_word = -1;  // the number of the Stroop word on screen; -1: none (or no Stroop)
};

// The pad's command space (the app's CommandSpace, app/input/gamepad_mapping.h).
enum class PadSpace { kTranslation, kRotation, kBoth };

// What the operator is doing, for tests and traces.
enum class HumanActivity { kIdle, kSwitching, kTranslating, kDetouring, kRotating, kGlancing, kGaveUp };

// The operator: one command per tick from one observation per tick.
class HumanOperator {
 public:
  HumanOperator(HumanTask task, const HumanOperatorParameters& params, unsigned seed);

  // The pad's command for this tick [m/s, rad/s], task_dim long.
  VectorT command(const HumanObservation& seen_now);

  // True once the operator has given up.
  bool gaveUp(double t) const { return t >= params_.give_up_time; }
  // The pad's current space.
  PadSpace space() const { return space_; }
  // What the last command came from.
  HumanActivity activity() const { return activity_; }
  // How many times the held command has been reconsidered (decisions taken).
  long decisions() const { return decisions_; }
  // How many space toggles and axis switches were made.
  int toggles() const { return toggles_; }
  int axisSwitches() const { return axis_switches_; }

 private:
  // A decision: what to hold until the next one.
  void decide(const HumanObservation& seen);
  // Releases the stick for `duration` (an axis switch or a toggle).
  void beginSwitch(double t, double duration);
  // Starts a rotation trial: a base axis and sign (or a direction) from the perceived error.
  void chooseRotationTrial(const Eigen::Vector3d& error_W, double angle, double t);
  // Judges the running rotation trial at a decision: on, ended a success, or ended a failure
  // (ruled out); starts the next trial when it ended.
  void judgeRotationTrial(const Eigen::Vector3d& error_W, double angle, double t);
  // Starts a detour: a step back, the blocked translation reversed, for back_off_time.
  void beginDetour(double t);
  // The detour's second move: another translation axis (or a sideways direction) or, every
  // second detour of a 6-D task, a rotation about an untried base axis, for detour_time.
  void beginSideways(const Eigen::Vector3d& e_W, double tolerance, double t);
  // Toggles the pad to `space` (one axis at a time), paying the toggle time; false if already.
  bool toggleTo(PadSpace space, double t);

  HumanTask task_;
  HumanOperatorParameters params_;
  RandomEngine rng_;
  std::deque<HumanObservation> seen_;  // delayed observations
  PadSpace space_;
  HumanActivity activity_ = HumanActivity::kIdle;
  VectorT held_;                    // the command held between decisions
  double next_decision_ = 0.0;      // [s]
  double switch_until_ = -1.0;      // a switch (the stick released) lasts until then [s]
  double glance_until_ = -1.0;      // the eyes are on the Stroop word until then [s]
  bool glance_release_ = false;     // the stick is released during the glance
  HumanActivity resume_ = HumanActivity::kIdle;  // what the glance interrupted
  int last_word_ = -1;
  int axis_ = -1;                   // the axis being driven (0..2 translation, 3..5 rotation)
  int target_ = -1;                 // the target the state below is about
  // trial and error when blocked
  std::deque<double> distance_history_;  // distance to the target over the last stall_time
  double detour_until_ = -1.0;           // [s]
  int detours_ = 0;                      // detours for this target
  bool sideways_pending_ = false;        // the step back done, the sideways move comes next
  int escapes_tried_ = 0;                // bit (axis * 2 + (sign < 0)): rotation detours tried
  int sideways_tried_ = 0;               // bit (axis * 2 + (sign < 0)): sideways moves tried
  // the rotation search
  int rot_axis_ = -1;               // base axis of the current trial (several axes: -1)
  double rot_sign_ = 1.0;
  Eigen::Vector3d rot_direction_ = Eigen::Vector3d::Zero();  // several axes: the tried direction
  double rot_trial_end_ = -1.0;     // [s]
  double rot_trial_start_angle_ = 0.0;  // [rad]
  double rot_best_angle_ = 0.0;     // the smallest angle seen in the trial [rad]
  int rot_failed_ = 0;              // bit (axis * 2 + (sign < 0)) set for a failed trial
  long decisions_ = 0;
  int toggles_ = 0;
  int axis_switches_ = 0;
};

}  // namespace glissade
