// What a study measures during one trial, tick by tick: the clock (from the first command to
// the last target), each target's time, contacts, limitation activations, stuck time and path
// length (thesis sections 1.6.4 and 3.3: completion time is the objective measure, collisions
// are counted).
#pragma once

#include <vector>

#include "glissade/sim/simulation.h"

namespace glissade::study {

// When the meter counts the arm as stuck, and when the clock starts.
struct TrialMeterOptions {
  // The clock starts at the first command faster than this: the pad's dead zone has already
  // zeroed commands inside it, so any command left is outside [m/s, rad/s].
  double start_speed = 1e-9;
  // Stuck: the command asks for at least `stuck_command` but the end effector moves at less than
  // `stuck_ratio` of it (a limitation holds the arm, or the user pushes into a corner).
  double stuck_command = 0.01;  // [m/s]
  double stuck_ratio = 0.1;     // [-]
  // An activation counts when the arm is held after being free at least this long: the filter
  // may let go and take hold again from one tick to the next along one limitation [s].
  double activation_debounce = 0.1;
};

// What happened at one tick, for the record's events.
struct TrialTickEvents {
  bool clock_started = false;
  int targets_reached = 0;       // targets reached at this tick (usually 0 or 1)
  int contact_onsets = 0;        // new contacts with protected obstacles
  int contact_onsets_unprotected = 0;
  bool activation_onset = false;  // the arm went from free to held by a limitation
  bool completed = false;         // the last target was reached at this tick
};

// The totals of one trial. Times are from the clock's start [s].
struct TrialMeasures {
  bool started = false;
  bool completed = false;
  double t_start = 0.0;             // simulation time of the first command [s]
  double completion_time = -1.0;    // from the first command to the last target [s]
  std::vector<double> target_times; // each target's time from the first command [s]
  int contacts = 0;                 // onsets with protected obstacles
  int contacts_unprotected = 0;     // onsets with unprotected obstacles (the thesis's cylinders)
  int activations = 0;              // onsets of the arm being held by a limitation
  double stuck_time = 0.0;          // [s]
  double path_length = 0.0;         // of the end effector [m]
};

// Accumulates the measures of a trial from the simulation's ticks.
class TrialMeter {
 public:
  // A trial of a task with `targets` targets (at least 1).
  explicit TrialMeter(int targets, const TrialMeterOptions& options = {})
      : options_(options), targets_(targets) {}

  // Takes the tick `step` (the simulation's result, with the command it was given), `period`
  // long, and says what happened in it.
  TrialTickEvents observe(const SimulationStep& step, double period);

  const TrialMeasures& measures() const { return measures_; }

 private:
  TrialMeterOptions options_;
  int targets_;
  TrialMeasures measures_;
  bool have_previous_ = false;
  Eigen::Vector3d p_previous_ = Eigen::Vector3d::Zero();
  bool was_held_ = false;
  double free_since_ = -1e300;  // when the arm was last let go by the limitations [s]
  int targets_seen_ = 0;
};

}  // namespace glissade::study
