// One recorded trial of a study: the task's scene under a condition, run tick by tick from the
// operator's commands (a person's pad in the GUI, the synthetic operator headless), measured
// (TrialMeter), with the Stroop task when the part has one, and written to the study's record
// as it goes: samples in batches, events as they happen, the measures at the end.
#pragma once

#include <cstdint>
#include <memory>
#include <optional>
#include <string>

#include <nlohmann/json.hpp>

#include "glissade/engine/simulation.h"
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

class StudyTrial {
 public:
  // Starts the trial in `db` (a running trial row, its "setup" event) and the simulation.
  StudyTrial(record::StudyDatabase& db, const StudyPart& part, const StudyCondition& condition,
             Dynamics dynamics, const StudyTrialPlan& plan);

  // One control tick with the operator's command; `wall_now` is a monotonic clock [s] for the
  // sample batches. Returns the tick's result.
  const SimulationStep& tick(const VectorT& v_user, double wall_now);
  // The experimenter keyed the colour the participant named (an index into the colours).
  StroopAnswer stroopAnswer(int colour);
  // True once the last target is reached or the timeout has passed.
  bool done() const;
  // Commits the last samples and finishes the row: completed if the task was done, else
  // aborted with `reason` (default: the timeout). Returns the trial's id.
  std::int64_t finish(const std::string& reason = "");

  std::int64_t id() const { return id_; }
  const Simulation& simulation() const { return *simulation_; }
  const TrialMeasures& measures() const { return meter_.measures(); }
  const std::optional<StroopRun>& stroop() const { return stroop_; }

 private:
  record::StudyDatabase& db_;
  StudyTrialPlan plan_;
  std::int64_t id_ = 0;
  Scene scene_;
  std::unique_ptr<Simulation> simulation_;
  TrialMeter meter_;
  std::optional<StroopRun> stroop_;
  std::unique_ptr<record::SampleWriter> samples_;
  std::int64_t ticks_ = 0;
  std::string mode_name_;
  bool finished_ = false;
};

}  // namespace glissade::study
