// The adversarial safety sweep (`glissade stress`): seeded random episodes, each run under every
// filter mode from the same start with the same commands, with dynamics. An episode has a
// robot (the UR5 and the 3-DOF Jaco in turn, or the one arm given), random obstacles (primitives, and convex hulls that the scan
// pipeline's decomposition made of a bumpy scanned-like rock), a random start (free, inside an
// obstacle, or past a joint limit) and commands chosen to push into the limitations: toward the
// nearest obstacle, toward a joint limit, toward a singularity, random, sign flips at a high
// rate, garbage values (NaN, infinite, huge), and for starts inside a limitation, deeper first
// and then out.
//
// Counted per mode: penetrations beyond 1 mm deeper than the start, joints past their limit by
// more than 1 mrad beyond the start, NaN in the state, ticks where the end-effector twist the
// controller sends (J qd) is faster than the user's command (the norm of the whole twist),
// stuck time, and how starts inside a limitation recover (motion out allowed, motion deeper
// refused).
#pragma once

#include <functional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "glissade/sim/simulation.h"

namespace glissade {

struct StressOptions {
  int episodes = 100;
  int first_episode = 0;  // runs episodes first_episode .. first_episode + episodes - 1 of the seed
  unsigned seed = 1;
  std::vector<FilterMode> modes = {FilterMode::kTrTr, FilterMode::kTtRr, FilterMode::kQp,
                                   FilterMode::kVsd, FilterMode::kStop};
  double episode_s = 1.0;  // simulated time per episode [s]
  Dynamics dynamics = Dynamics::kMultiBody;
  int threads = 0;         // 0: the machine's cores
  // the arms, in turn (episode e runs robots[e % size]); empty: the UR5 and the 3-DOF Jaco. Each
  // needs a capsule on a link past the first of its chain (obstacles are placed beside them).
  std::vector<RobotModel> robots;
};

// What one mode did over the sweep.
struct ModeStress {
  FilterMode mode = FilterMode::kTrTr;
  int episodes = 0;
  long ticks = 0;
  long limited_ticks = 0;       // a limitation shaped the command (the sweep does push)
  int penetrations = 0;         // episodes with a protected obstacle penetrated > 1 mm beyond the start
  double worst_penetration = 0; // the deepest, beyond the start [m]
  int worst_penetration_episode = -1;  // the episode it was in (the first of equals); -1: none
  int joint_limit_violations = 0;  // episodes with a joint > 1 mrad past its limit beyond the start
  double worst_joint_excess = 0;   // [rad]
  int worst_joint_excess_episode = -1;  // the episode it was in (the first of equals); -1: none
  int nan = 0;                  // episodes with a non-finite state
  long speed_excess_ticks = 0;  // ticks where |J qd| > |the command| (the whole twist)
  double worst_speed_excess = 0;   // [m/s or rad/s]
  long stuck_us = 0;            // time the arm was held while commanded [us]: summed exactly,
                                // so that merged shards add up to the unsharded sweep
  int inside_starts = 0;        // episodes that start inside an obstacle
  int inside_recovered = 0;     // ... and got out by at least 1 mm when told to move out
  int past_limit_starts = 0;    // episodes that start past a joint limit
  int past_limit_recovered = 0; // ... and moved back by at least 1 mrad when told to
  int garbage_episodes = 0;     // episodes fed NaN, infinite and huge commands
  int garbage_moved = 0;        // ... where the arm moved on a garbage command (> 1 mm/s)
  std::vector<int> violating;   // the first episodes (up to 20) with a violation, to rerun alone

  // The violations the sliding and QP modes must never show.
  long violations() const {
    return penetrations + joint_limit_violations + nan + speed_excess_ticks;
  }
};

// Keeps `value` and its episode as the worst case when it is worse than `*worst` (so the first
// of equal worst cases stays, in episode order).
inline void keepWorst(double value, int episode, double* worst, int* worst_episode) {
  if (value > *worst) {
    *worst = value;
    *worst_episode = episode;
  }
}

struct StressReport {
  StressOptions options;  // (its robots left empty: `robots` names them)
  std::string robots;     // the arms swept, as robotsLabel() names them
  std::vector<ModeStress> modes;
  double wall_s = 0;
};

// "NAME (N joints, FIRST to TIP)" for each arm, joined by "; ": what a report and its merge check
// say was swept.
std::string robotsLabel(const std::vector<RobotModel>& robots);

// Runs the sweep; `progress` (if set) is told the episodes done so far, from any thread.
StressReport runStress(const StressOptions& options,
                       const std::function<void(int done)>& progress = {});

// The report as a table (one row per mode), and as JSON: {"sweep": {seed, first_episode,
// episodes, episode_s, dynamics, modes, robots, wall_s}, "modes": {MODE: {...}, ...}}, which
// stressFromJson (stress_merge.h) reads back.
std::string stressTable(const StressReport& report);
nlohmann::json stressJson(const StressReport& report);

}  // namespace glissade
