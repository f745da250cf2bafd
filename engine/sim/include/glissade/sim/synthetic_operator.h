// A synthetic operator: a model of a person pursuing the task's targets, for headless runs.
// It is a model, not a person: a proportional pursuit with a speed limit, a reaction delay,
// seeded noise, optionally one axis at a time (as most thesis participants drove), a detour
// when the arm stops making progress, giving up after a timeout.
#pragma once

#include <deque>

#include "glissade/scene/scene.h"
#include "glissade/sim/portable_random.h"

namespace glissade {

// Parameters of the operator model.
struct OperatorParameters {
  double gain = 2.0;               // proportional gain on the position error [1/s]
  double max_speed = 0.15;         // command speed limit [m/s]
  double angular_gain = 1.5;       // proportional gain on the orientation error [1/s]
  double max_angular_speed = 0.6;  // [rad/s]
  double reaction_delay = 0.2;     // the operator sees the arm this late [s]
  double noise = 0.01;             // standard deviation of the command noise [m/s]
  double noise_correlation = 0.5;  // correlation time of the noise (smooth hand tremor) [s]
  bool one_axis_at_a_time = false; // command only the axis with the largest error
  double timeout = 120.0;          // gives up after this long [s]
  // When the tool has come less than `stall_distance` nearer the target over `stall_time`, the
  // operator tries something else for `detour_time`, as participants did: it stops pursuing
  // and makes a rotation about a random axis (6-D robots), a sideways translation and a small
  // step back from the target.
  double stall_time = 1.5;         // [s]
  double stall_distance = 0.01;    // [m]
  double detour_time = 1.0;        // [s]
  double detour_speed = 0.08;      // sideways speed of a detour [m/s]
  double detour_back_off = 0.03;   // speed away from the target during a detour [m/s]
  double detour_angular_speed = 0.5;  // rotation speed of a detour [rad/s]
};

// The operator: observes the end-effector pose each tick, returns a command. Its only random
// draws are standard normals (standardNormal, glissade/sim/portable_random.h) from one
// RandomEngine seeded with `seed`, taken in this order within a tick: when a detour starts,
// three for its sideways direction, then (6-D robots) three for its rotation axis; then, every
// tick while the operator has not given up and has a target, three for the noise of x, y, z.
class SyntheticOperator {
 public:
  SyntheticOperator(const Scene& scene, const OperatorParameters& params, unsigned seed);

  // The command for this tick, given the current end-effector pose and target index.
  VectorT command(double t, const Eigen::Isometry3d& X_W_E, int target);
  // True once the timeout has passed.
  bool gaveUp(double t) const { return t >= params_.timeout; }

 private:
  const Scene& scene_;
  OperatorParameters params_;
  RandomEngine rng_;
  std::deque<Eigen::Isometry3d> seen_;  // delayed observations
  VectorT noise_state_;
  std::deque<double> error_history_;    // distance to the target over the last stall_time
  int history_target_ = -1;
  double detour_until_ = -1.0;          // a detour runs until this time [s]
  VectorT detour_;
};

}  // namespace glissade
