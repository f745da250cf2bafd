#include "study/trial_replay.h"

#include <cmath>

#include <nlohmann/json.hpp>

#include "glissade/io/input_error.h"
#include "record/study_database.h"
#include "study/study_trial.h"

namespace glissade::study {

RecordedTrial loadRecordedTrial(const std::string& db_path, std::int64_t trial_id) {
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
  RecordedTrial trial;
  trial.setup = setupFromJson(setup_json);
  const int task_dim = trial.setup.scene.robot.task_dim();
  const int dof = trial.setup.scene.robot.dof();
  const std::vector<record::Sample> samples = db.samples(trial_id);
  for (std::size_t k = 0; k < samples.size(); ++k) {
    const record::Sample& s = samples[k];
    if (s.tick != static_cast<std::int64_t>(k)) {
      throw InputError(db_path, 0, "trial " + std::to_string(trial_id),
                       "tick " + std::to_string(s.tick) + " at sample " + std::to_string(k),
                       "a trial recorded at every tick (without --decimation) to replay it");
    }
    VectorT v = VectorT::Zero(task_dim), e = VectorT::Zero(task_dim);
    VectorQ q = VectorQ::Zero(dof);
    for (int i = 0; i < task_dim; ++i) v[i] = s.V_WE_user[i], e[i] = s.V_WE_executed[i];
    for (int i = 0; i < dof; ++i) q[i] = s.q[i];
    trial.commands.push_back(v);
    trial.executed.push_back(e);
    trial.q.push_back(q);
  }
  return trial;
}

ReplayResult replayTrial(const std::string& db_path, std::int64_t trial_id,
                         const std::function<void(const Simulation&, const SimulationStep&)>& on_tick) {
  const RecordedTrial recorded = loadRecordedTrial(db_path, trial_id);
  Simulation sim(recorded.setup.scene, recorded.setup.options);
  ReplayResult result;
  result.trial = trial_id;
  for (std::size_t k = 0; k < recorded.commands.size(); ++k) {
    const SimulationStep& s = sim.step(recorded.commands[k]);
    // NaN differences count as mismatches
    const double dq = (s.q - recorded.q[k]).cwiseAbs().maxCoeff();
    const double dv = (s.v_executed - recorded.executed[k]).cwiseAbs().maxCoeff();
    if (!(dq == 0.0 && dv == 0.0)) ++result.mismatched_ticks;
    result.max_q_difference = std::max(result.max_q_difference, std::isnan(dq) ? INFINITY : dq);
    result.max_v_difference = std::max(result.max_v_difference, std::isnan(dv) ? INFINITY : dv);
    ++result.ticks;
    if (on_tick) on_tick(sim, s);
  }
  return result;
}

}  // namespace glissade::study
