#include "study/trial_meter.h"

namespace glissade::study {

TrialTickEvents TrialMeter::observe(const SimulationStep& step, double period) {
  TrialTickEvents e;
  TrialMeasures& m = measures_;
  const double command = step.v_user.norm();
  if (!m.started && command > options_.start_speed) {
    // the clock starts with the tick that carries the first command
    m.started = true;
    m.t_start = step.t - period;
    e.clock_started = true;
  }
  const Eigen::Vector3d p = step.X_W_E.translation();
  if (m.started && !m.completed) {
    if (have_previous_) m.path_length += (p - p_previous_).norm();
    e.contact_onsets = step.contact_onsets;
    e.contact_onsets_unprotected = step.contact_onsets_unprotected;
    m.contacts += step.contact_onsets;
    m.contacts_unprotected += step.contact_onsets_unprotected;
    const bool held = step.status != FilterStatus::kFree;
    if (!held && was_held_) free_since_ = step.t - period;
    e.activation_onset = held && !was_held_ && step.t - period - free_since_ >= options_.activation_debounce;
    m.activations += e.activation_onset ? 1 : 0;
    was_held_ = held;
    const double executed = step.v_executed.head<3>().norm();
    const double asked = step.v_user.head<3>().norm();
    if (asked >= options_.stuck_command && executed < options_.stuck_ratio * asked) {
      m.stuck_time += period;
    }
    while (targets_seen_ < step.target) {
      m.target_times.push_back(step.t - m.t_start);
      ++targets_seen_;
      ++e.targets_reached;
    }
    if (targets_seen_ >= targets_) {
      // the clock stops at the tick that reaches the last target
      m.completed = true;
      m.completion_time = step.t - m.t_start;
      e.completed = true;
    }
  }
  have_previous_ = true;
  p_previous_ = p;
  return e;
}

}  // namespace glissade::study
