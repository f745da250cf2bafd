// What the panel shows of the simulation in one frame: a plain copy taken by the control thread.
#pragma once

#include <vector>

#include "glissade/sim/simulation.h"

namespace glissade {

// One active limitation, for the panel's list.
struct ActiveLimitationItem {
  LimitationSource source = LimitationSource::kObstacle;
  int index = -1;          // point, joint, singularity or zone
  int other = -1;          // the obstacle
  double distance = 0.0;   // [m or rad]
};

// The panel's view of the simulation.
struct PanelSnapshot {
  double t = 0.0;                  // simulated time [s]
  long ticks = 0;
  FilterMode mode = FilterMode::kTrTr;
  FilterStatus status = FilterStatus::kFree;
  std::vector<ActiveLimitationItem> active;
  int limitations = 0;             // limitations built this tick, active or not
  int contacts = 0;                // contact onsets with protected obstacles so far
  int contacts_unprotected = 0;
  double max_penetration = 0.0;    // [m]
  int targets_reached = 0;
  int targets_total = 0;
  bool completed = false;
  double completion_time = -1.0;   // [s]
  double condition_number = 1.0;   // of the end-effector Jacobian [-]
  VectorQ q;                       // [rad]
  std::vector<double> singularity_distance;  // beyond each band [rad or m]
  double min_clearance = kNoDistance;  // to protected obstacles, capped [m]
  long invalid_commands = 0;       // rejected at the filter's edge
  long invalid_states = 0;
};

// Fills `out` from the simulation after its last tick.
void takePanelSnapshot(Simulation& sim, PanelSnapshot* out);

}  // namespace glissade
