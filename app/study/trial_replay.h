// A recorded trial played back: its setup (the "setup" event) rebuilt, its recorded commands
// fed tick by tick to a fresh simulation, and each tick's state compared with the record. The
// simulation is deterministic, so a trial recorded at every tick replays exactly.
#pragma once

#include <cstdint>
#include <functional>
#include <string>

#include <vector>

#include "glissade/sim/simulation.h"
#include "study/trial_recorder.h"

namespace glissade::study {

struct ReplayResult {
  std::int64_t trial = 0;
  long ticks = 0;
  long mismatched_ticks = 0;     // ticks whose joints or twist differ from the record
  double max_q_difference = 0.0; // largest |q_replay - q_recorded| [rad]
  double max_v_difference = 0.0; // largest |v_executed replay - recorded| [m/s, rad/s]
  bool identical() const { return ticks > 0 && mismatched_ticks == 0; }
};

// A recorded trial as a replay needs it: its setup and the command of every tick.
struct RecordedTrial {
  TrialSetup setup;
  std::vector<VectorT> commands;  // the user's command at tick 0, 1, ...
  std::vector<VectorQ> q;         // the recorded joint positions after each tick
  std::vector<VectorT> executed;  // the recorded executed twists
};

// Reads trial `trial_id` of `db_path`. InputError when the database, the trial or its setup is
// missing, or it was recorded with a decimation (a replay needs every tick).
RecordedTrial loadRecordedTrial(const std::string& db_path, std::int64_t trial_id);

// Replays trial `trial_id` of the study database `db_path`. `on_tick`, when set, sees every
// replayed tick (to draw it, or to write a trace). InputError when the database, the trial or
// its setup is missing, or the trial was recorded with a decimation (every tick is needed).
ReplayResult replayTrial(const std::string& db_path, std::int64_t trial_id,
                         const std::function<void(const Simulation&, const SimulationStep&)>& on_tick = {});

}  // namespace glissade::study
