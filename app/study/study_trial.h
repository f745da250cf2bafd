// One recorded trial of a study run headless: the task's scene under a condition, stepped tick
// by tick from the operator's commands (the synthetic operator, a test) and recorded as it goes
// (TrialRecorder). The GUI runs its simulation on the control thread instead, and hands the
// ticks to a TrialRecorder itself.
#pragma once

#include <cstdint>
#include <memory>
#include <optional>
#include <string>

#include "glissade/sim/simulation.h"
#include "study/trial_recorder.h"

namespace glissade::study {

class StudyTrial {
 public:
  // Starts the trial in `db` (a running trial row, its "setup" event) and the simulation.
  StudyTrial(record::StudyDatabase& db, const StudyPart& part, const StudyCondition& condition,
             Dynamics dynamics, const StudyTrialPlan& plan);

  // One control tick with the operator's command; `wall_now` is a monotonic clock [s] for the
  // sample batches. Returns the tick's result.
  const SimulationStep& tick(const VectorT& v_user, double wall_now);
  // The experimenter keyed the colour the participant named (an index into the colours).
  StroopAnswer stroopAnswer(int colour) { return recorder_->stroopAnswer(colour); }
  // True once the last target is reached or the timeout has passed.
  bool done() const { return recorder_->done(); }
  // Commits the last samples and finishes the row: completed if the task was done, else
  // aborted with `reason` (default: the timeout). Returns the trial's id.
  std::int64_t finish(const std::string& reason = "") { return recorder_->finish(reason); }

  std::int64_t id() const { return recorder_->id(); }
  const Simulation& simulation() const { return *simulation_; }
  const TrialMeasures& measures() const { return recorder_->measures(); }
  const std::optional<StroopRun>& stroop() const { return recorder_->stroop(); }

 private:
  std::unique_ptr<Simulation> simulation_;
  std::unique_ptr<TrialRecorder> recorder_;
};

}  // namespace glissade::study
