#include "study/study_trial.h"

namespace glissade::study {

StudyTrial::StudyTrial(record::StudyDatabase& db, const StudyPart& part,
                       const StudyCondition& condition, Dynamics dynamics,
                       const StudyTrialPlan& plan) {
  const nlohmann::json setup_json = setupToJson(part, condition, dynamics);
  const TrialSetup setup = setupFromJson(setup_json);
  recorder_ = std::make_unique<TrialRecorder>(db, setup_json, setup, plan);
  simulation_ = std::make_unique<Simulation>(setup.scene, setup.options);
}

const SimulationStep& StudyTrial::tick(const VectorT& v_user, double wall_now) {
  const SimulationStep& s = simulation_->step(v_user);
  recorder_->record(s, wall_now);
  return s;
}

}  // namespace glissade::study
