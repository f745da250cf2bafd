// The record side of one study trial: given the simulation's ticks, from wherever they run (the
// headless StudyTrial, or the GUI's control thread), it measures them (TrialMeter), runs the
// Stroop task when the part has one, and writes the trial to the study's record as it goes:
// samples in batches, events as they happen, the measures at the end.
#pragma once

#include <cstdint>
#include <optional>
#include <string>

#include <nlohmann/json.hpp>

#include "glissade/sim/simulation.h"
#include "record/sample_writer.h"
#include "record/study_database.h"
#include "study/protocol.h"
#include "study/stroop_run.h"
#include "study/trial_meter.h"

namespace glissade::study {

// The scene and simulation settings a condition of a part gives: the part's targets, in order,
// and the condition's mode and parameters over the scene's.
struct TrialSetup {
  Scene scene;
  SimulationOptions options;
};

// Builds the setup of `condition` in `part` (loads the part's scene).
TrialSetup trialSetup(const StudyPart& part, const StudyCondition& condition, Dynamics dynamics);

// The setup as JSON (the trial's "setup" event), and back: a replay needs nothing but the record.
nlohmann::json setupToJson(const StudyPart& part, const StudyCondition& condition,
                           Dynamics dynamics);
TrialSetup setupFromJson(const nlohmann::json& setup);

// Where the trial is in the study, and how to record it.
struct StudyTrialPlan {
  record::TrialStart start;         // session, part, condition, mode, practice, ordinal, ...
  std::optional<StroopTask> stroop; // the secondary task, when the part has one
  unsigned stroop_seed = 0;
  int sample_decimation = 1;        // 1: every control tick is a sample
  double timeout = 300.0;           // the trial is aborted past this simulation time [s]
  std::int64_t repeats = 0;         // a trial to repeat in its place (an interrupted one), or 0
  std::string repeat_reason;        // why it is repeated
};

class TrialRecorder {
 public:
  // Starts the trial in `db` (a running trial row and its "setup" event) for the simulation of
  // `setup`, which is `setup_json` read back (setupFromJson).
  TrialRecorder(record::StudyDatabase& db, const nlohmann::json& setup_json,
                const TrialSetup& setup, const StudyTrialPlan& plan);

  // Takes one tick of the trial's simulation, in order from its first; `wall_now` is a
  // monotonic clock [s] for the sample batches.
  void record(const SimulationStep& step, double wall_now);
  // The experimenter keyed the colour the participant named (an index into the colours).
  StroopAnswer stroopAnswer(int colour);
  // Records something else that happened at the last tick recorded (pause, gamepad_detached,
  // ...); `detail` is JSON.
  void addEvent(const std::string& kind, const std::string& detail = "{}");
  // Commits the samples due (call between ticks where `record` is not called for a while).
  void flushIfDue(double wall_now);

  // True once the last target is reached or the timeout has passed.
  bool done() const;
  // Commits the last samples and finishes the row: completed if the task was done, else
  // aborted with `reason` (default: the timeout). Returns the trial's id.
  std::int64_t finish(const std::string& reason = "");
  // Stops recording for a repetition of the trial: commits the samples and leaves the row
  // running, for the recorder of its repetition (plan.repeats = id()) to mark `repeated` and
  // take its place in one transaction. Returns the trial's id.
  std::int64_t stopForRepeat();

  std::int64_t id() const { return id_; }
  bool finished() const { return finished_; }
  double time() const { return t_; }  // the last tick's [s]
  long ticks() const { return static_cast<long>(ticks_); }
  const TrialMeasures& measures() const { return meter_.measures(); }
  const std::optional<StroopRun>& stroop() const { return stroop_; }
  const std::vector<TaskTarget>& targets() const { return targets_; }

 private:
  record::StudyDatabase& db_;
  StudyTrialPlan plan_;
  std::int64_t id_ = 0;
  std::vector<TaskTarget> targets_;
  double period_ = 0.0;
  TrialMeter meter_;
  std::optional<StroopRun> stroop_;
  std::unique_ptr<record::SampleWriter> samples_;
  std::int64_t ticks_ = 0;
  double t_ = 0.0;
  std::string mode_name_;
  bool finished_ = false;
};

}  // namespace glissade::study
