#include "study/trial_replay.h"

#include <cmath>

#include <nlohmann/json.hpp>

#include "glissade/engine/input_error.h"
#include "record/study_database.h"
#include "study/study_trial.h"

namespace glissade::study {

ReplayResult replayTrial(const std::string& db_path, std::int64_t trial_id,
                         const std::function<void(const Simulation&, const SimulationStep&)>& on_tick) {
  record::StudyDatabase db(db_path);
  try {
    db.trial(trial_id);
  } catch (const std::invalid_argument&) {
    throw InputError(db_path, 0, "--trial", std::to_string(trial_id), "a trial of this study");
  }
  nlohmann::json setup_json;
  for (const record::Event& e : db.events(trial_id)) {
    if (e.kind == "setup") setup_json = nlohmann::json::parse(e.detail);
  }
  if (setup_json.is_null()) {
    throw InputError(db_path, 0, "trial " + std::to_string(trial_id), "no setup event",
                     "a trial recorded by glissade study");
  }
  const TrialSetup setup = setupFromJson(setup_json);
  const std::vector<record::Sample> samples = db.samples(trial_id);
  for (std::size_t k = 0; k < samples.size(); ++k) {
    if (samples[k].tick != static_cast<std::int64_t>(k)) {
      throw InputError(db_path, 0, "trial " + std::to_string(trial_id),
                       "tick " + std::to_string(samples[k].tick) + " at sample " + std::to_string(k),
                       "a trial recorded at every tick (without --decimation) to replay it");
    }
  }
  Simulation sim(setup.scene, setup.options);
  ReplayResult result;
  result.trial = trial_id;
  const int task_dim = sim.scene().robot.task_dim();
  const int dof = sim.scene().robot.dof();
  for (const record::Sample& recorded : samples) {
    VectorT v = VectorT::Zero(task_dim);
    for (int i = 0; i < task_dim; ++i) v[i] = recorded.V_WE_user[i];
    const SimulationStep& s = sim.step(v);
    double dq = 0.0, dv = 0.0;
    for (int i = 0; i < dof; ++i) dq = std::max(dq, std::abs(s.q[i] - recorded.q[i]));
    for (int i = 0; i < task_dim; ++i) dv = std::max(dv, std::abs(s.v_executed[i] - recorded.V_WE_executed[i]));
    // NaN differences count as mismatches
    if (!(dq == 0.0 && dv == 0.0)) ++result.mismatched_ticks;
    result.max_q_difference = std::max(result.max_q_difference, std::isnan(dq) ? INFINITY : dq);
    result.max_v_difference = std::max(result.max_v_difference, std::isnan(dv) ? INFINITY : dv);
    ++result.ticks;
    if (on_tick) on_tick(sim, s);
  }
  return result;
}

}  // namespace glissade::study
