#include "glissade/sim/human_operator_parameters.h"

#include <cmath>

namespace glissade {
namespace {

// A factor uniform in [1 - spread, 1 + spread] from a uniform draw u in [0, 1).
double spreadFactor(double spread, double u) {
  return 1.0 + spread * (2.0 * u - 1.0);
}

}  // namespace

bool setHumanParameter(HumanOperatorParameters* p, const std::string& name, double value) {
  if (!(value >= 0.0) || !std::isfinite(value)) return false;
  struct Field {
    const char* name;
    double HumanOperatorParameters::*member;
    bool fraction;
  };
  static constexpr Field kFields[] = {
      {"max_linear_speed", &HumanOperatorParameters::max_linear_speed, false},
      {"max_angular_speed", &HumanOperatorParameters::max_angular_speed, false},
      {"reaction_time", &HumanOperatorParameters::reaction_time, false},
      {"decision_period", &HumanOperatorParameters::decision_period, false},
      {"axis_switch_time", &HumanOperatorParameters::axis_switch_time, false},
      {"toggle_time", &HumanOperatorParameters::toggle_time, false},
      {"approach_distance", &HumanOperatorParameters::approach_distance, false},
      {"min_deflection", &HumanOperatorParameters::min_deflection, true},
      {"aim_fraction", &HumanOperatorParameters::aim_fraction, true},
      {"stall_time", &HumanOperatorParameters::stall_time, false},
      {"stall_distance", &HumanOperatorParameters::stall_distance, false},
      {"back_off_time", &HumanOperatorParameters::back_off_time, false},
      {"detour_time", &HumanOperatorParameters::detour_time, false},
      {"detour_deflection", &HumanOperatorParameters::detour_deflection, true},
      {"rotation_trial_time", &HumanOperatorParameters::rotation_trial_time, false},
      {"rotation_progress", &HumanOperatorParameters::rotation_progress, false},
      {"rotation_perception_noise", &HumanOperatorParameters::rotation_perception_noise, false},
      {"rotation_deflection", &HumanOperatorParameters::rotation_deflection, true},
      {"approach_angle", &HumanOperatorParameters::approach_angle, false},
      {"stroop_glance_time", &HumanOperatorParameters::stroop_glance_time, false},
      {"stroop_release_probability", &HumanOperatorParameters::stroop_release_probability, true},
      {"give_up_time", &HumanOperatorParameters::give_up_time, false},
  };
  if (name == "several_axes") {
    if (value != 0.0 && value != 1.0) return false;
    p->several_axes = value == 1.0;
    return true;
  }
  for (const Field& f : kFields) {
    if (name != f.name) continue;
    if (f.fraction && value > 1.0) return false;
    p->*f.member = value;
    return true;
  }
  return false;
}

HumanOperatorParameters personOf(const HumanPopulation& population, double u_axes,
                                 double u_speed, double u_rot, double u_stroop, double u_stall) {
  HumanOperatorParameters p = population.nominal;
  p.several_axes = u_axes < population.several_axes_share;
  // a faster or slower person: the reaction, the decisions and the switches together
  const double speed = spreadFactor(population.timing_spread, u_speed);
  p.reaction_time *= speed;
  p.decision_period *= speed;
  p.axis_switch_time *= speed;
  p.toggle_time *= speed;
  // rotation: the trial's length and the perception's noise, less noise with 3-D experience
  const double rot = spreadFactor(population.timing_spread, u_rot);
  p.rotation_trial_time *= rot;
  p.rotation_perception_noise *= rot * (p.several_axes ? population.experienced_perception : 1.0);
  p.stroop_release_probability *= spreadFactor(1.0, u_stroop);
  p.stall_time *= spreadFactor(population.timing_spread, u_stall);
  return p;
}

}  // namespace glissade
