// The parameters of the human-like synthetic operator (human_operator.h), one person's and the
// population's they are drawn from, each with its unit and its source. Sources are of three
// kinds, said on every line:
//   [HF]    a human-factors figure from the literature, cited;
//   [pad]   the app's pad mapping (assets/input/default.yaml, app/input/gamepad_mapping.h);
//   [ch1]   chosen on the thesis's chapter 1 (3-DOF) results alone (docs/studies.md says how);
//   [guess] a guess, stated as one, that no figure fixes.
// The thesis is Lebel, 2019, M.Sc. thesis, Université Laval ("Développement d'un algorithme de
// cinématique d'interaction appliqué sur un bras robotique dans un contexte de coopération
// humain-robot"); its observations that shaped the model are cited by section.
// Nothing here names a filter mode, and nothing may: the model is mode-blind.
#pragma once

#include <string>

namespace glissade {

// One simulated person: how they drive the pad and where their attention goes.
struct HumanOperatorParameters {
  // --- the pad -------------------------------------------------------------------------------
  // Full-deflection speeds [pad]: the default mapping's max_linear_speed and max_angular_speed.
  double max_linear_speed = 0.15;   // [m/s]
  double max_angular_speed = 0.6;   // [rad/s]
  // Drives several axes at once in the pad's "both" space [thesis 3.3.3: participants with 3-D
  // software or game experience]; false: one axis at a time in the translation or the rotation
  // space, toggled (the Kinova-style button), as the thesis's majority did.
  bool several_axes = false;

  // --- timing --------------------------------------------------------------------------------
  // The arm is seen this late: the perceptual-motor loop of the Model Human Processor,
  // tau_P + tau_C + tau_M = 100 + 70 + 70 ms [HF: Card, Moran and Newell 1983, ch. 2].
  double reaction_time = 0.24;      // [s]
  // A held command is reconsidered this often: intermittent manual control corrects about
  // twice a second, each correction a ballistic move [HF: Craik 1947, 0.5 s]; the value
  // chosen on chapter 1 among 0.4, 0.6 and 0.8 s [ch1].
  double decision_period = 0.6;     // [s]
  // Changing to another axis or stick: the hand's homing time H = 0.4 s [HF: Card, Moran and
  // Newell 1983, Keystroke-Level Model] plus a task-switch cost of about 0.2 s [HF: Monsell
  // 2003]; the command is zero meanwhile.
  double axis_switch_time = 0.6;    // [s]
  // Pressing the translation/rotation toggle: a mental preparation M = 1.35 s and a keystroke
  // K = 0.2 s [HF: Card, Moran and Newell 1983, KLM]; the command is zero meanwhile.
  double toggle_time = 1.55;        // [s]

  // --- translation ---------------------------------------------------------------------------
  // Deflection is full far from the target and falls in proportion to the distance below
  // approach_distance, never under min_deflection (an aimed movement slows near its end, as in
  // Fitts's law) [HF: the slowing, Fitts 1954; ch1: the distance, among 0.08, 0.16 and
  // 0.3 m; guess: the floor].
  double approach_distance = 0.08;  // [m]
  double min_deflection = 0.2;      // [-]
  // The operator aims at the target's centre and counts it reached (stops that axis) within
  // this fraction of the target's tolerance [guess].
  double aim_fraction = 0.5;        // [-]
  // Trial and error when blocked: if the tool came less than stall_distance nearer the target
  // over stall_time while commanding, the operator backs off (the blocked command reversed)
  // for back_off_time, then tries another axis or direction (sideways) for detour_time, both
  // at detour_deflection, then goes back to the target [ch1: stall_time, among 2, 4 and 6 s
  // for the nominal person, then 3 and 4 s for the population; guess: the rest].
  double stall_time = 3.0;          // [s]
  double stall_distance = 0.01;     // [m]
  double back_off_time = 0.5;       // [s]
  double detour_time = 1.5;         // [s]
  double detour_deflection = 0.6;   // [-]

  // --- rotation ------------------------------------------------------------------------------
  // Rotations about the base frame's axes are hard to picture [thesis 3.3.3]: the operator
  // searches, one base axis (or, driving several axes, one direction) per trial, judging
  // after rotation_trial_time whether the tool came nearer its orientation (by at least
  // rotation_progress), keeping the axis if so, else reversing it or trying another. The
  // perceived error direction carries a normal noise of this standard deviation per base
  // component of its unit vector [guess].
  double rotation_trial_time = 1.0;    // [s] [guess]
  double rotation_progress = 0.02;     // [rad] [guess]
  double rotation_perception_noise = 0.6;  // [-] [guess]
  // Rotation is driven at this fraction of full deflection, translation at full: the stated
  // factor by which a rotation is slower than a translation of the same full-deflection
  // duration, before the search adds its own cost, is 1 / rotation_deflection [guess].
  double rotation_deflection = 0.5;    // [-]
  // The rotation slows near its goal as translation does, below this angle [guess].
  double approach_angle = 0.3;         // [rad]

  // --- attention -----------------------------------------------------------------------------
  // With the Stroop task on, each new word takes the eyes off the arm for this long: naming an
  // incongruent word's ink takes about 0.7 s [HF: MacLeod 1991]. No command is updated
  // meanwhile, and with stroop_release_probability the hand lets go of the stick [guess].
  double stroop_glance_time = 0.7;          // [s]
  double stroop_release_probability = 0.5;  // [-]

  // --- giving up -----------------------------------------------------------------------------
  // The operator lets go for good after this long on one trial [guess: the study's 180 s
  // timeout would abort it anyway].
  double give_up_time = 170.0;      // [s]
};

// How the parameters vary across a population of simulated people: each person's value is
// drawn uniformly in [nominal * (1 - spread), nominal * (1 + spread)] for the timings, and
// several_axes with probability several_axes_share.
struct HumanPopulation {
  HumanOperatorParameters nominal;   // the population's middle
  // Share of people who drive several axes at once [thesis 3.3.3: "the majority ... tended to
  // only control 1 degree of freedom at a time"; "in some instances" experienced participants
  // drove several: 0.3 is a guess within "a minority"].
  double several_axes_share = 0.3;   // [-]
  // Spread of the timings across people (reaction, decision, switch, toggle, trial times):
  // simple reaction times vary by about +-25 % between healthy young adults [HF: Welford 1980].
  double timing_spread = 0.25;       // [-]
  // Those driving several axes have 3-D experience [thesis 3.3.3]: their rotation perception
  // noise is this fraction of the nominal [guess].
  double experienced_perception = 0.5;  // [-]
};

// Sets the numeric parameter `name` (a field of HumanOperatorParameters, as spelled there, or
// "several_axes" as 0 or 1) of *params to `value`; false, leaving *params, for an unknown name,
// a negative value or a fraction (a *_deflection, aim_fraction, *_probability) above 1.
bool setHumanParameter(HumanOperatorParameters* params, const std::string& name, double value);

// One person of `population` from five uniform draws in [0, 1): u_axes decides several_axes,
// u_speed the reaction, decision and switch times together (a faster or slower person), u_rot
// the rotation trial time and perception noise, u_stroop the Stroop release probability, u_stall
// the stall time.
HumanOperatorParameters personOf(const HumanPopulation& population, double u_axes,
                                 double u_speed, double u_rot, double u_stroop, double u_stall);

}  // namespace glissade
