#include "study/trial_recorder.h"

#include <cstdio>

#include "glissade/io/input_error.h"
#include "glissade/scene/scene_scans.h"

namespace glissade::study {
namespace {

record::Sample sampleOf(const SimulationStep& s, std::int64_t tick, const char* mode) {
  record::Sample out;
  out.tick = tick;
  out.t = s.t;
  out.dof = static_cast<int>(s.q.size());
  for (int i = 0; i < out.dof; ++i) out.q[i] = s.q[i];
  out.task_dim = static_cast<int>(s.v_user.size());
  for (int i = 0; i < out.task_dim; ++i) {
    out.V_WE_user[i] = s.v_user[i];
    out.V_WE_executed[i] = s.v_executed[i];
  }
  for (int i = 0; i < 3; ++i) out.p_WE[i] = s.X_W_E.translation()[i];
  out.min_clearance = s.min_clearance;
  out.status = toString(s.status);
  out.mode = mode;
  return out;
}

}  // namespace

nlohmann::json setupToJson(const StudyPart& part, const StudyCondition& condition,
                           Dynamics dynamics) {
  // the condition over the scene's own settings, through the one place that applies it
  const Scene scene = loadSceneWithScans(part.task.scene_path);
  TeleopConfig config;
  config.mode = condition.mode;
  config.limitations = scene.limitations;
  config.filter.vsd = SimulationOptions().vsd;
  applyCondition(condition, &config);
  const LimitationOptions& l = config.limitations;
  return {{"scene", part.task.scene_path},
          {"targets", part.task.target_indices},
          {"mode", toString(config.mode)},
          {"activation", l.activation == ActivationMode::kAutomatic ? "automatic" : "fixed"},
          {"activation_distance", l.activation_distance},
          {"activation_angle", l.activation_angle},
          {"clearance", l.clearance},
          {"vsd", {{"mass", config.filter.vsd.mass},
                   {"stiffness", config.filter.vsd.stiffness},
                   {"damping", config.filter.vsd.damping}}},
          {"dynamics", dynamics == Dynamics::kKinematic ? "kinematic" : "multibody"}};
}

TrialSetup setupFromJson(const nlohmann::json& j) {
  TrialSetup setup;
  setup.scene = loadSceneWithScans(j.at("scene").get<std::string>());
  const std::vector<int> targets = j.at("targets").get<std::vector<int>>();
  if (!targets.empty()) {
    std::vector<TaskTarget> chosen;
    for (int k : targets) {
      if (k < 0 || k >= static_cast<int>(setup.scene.task.size())) {
        throw InputError("trial setup: target " + std::to_string(k) + ": expected a target of " +
                         setup.scene.source);
      }
      chosen.push_back(setup.scene.task[k]);
    }
    setup.scene.task = chosen;
  }
  const std::string mode = j.at("mode").get<std::string>();
  if (!parseFilterMode(mode.c_str(), &setup.options.mode)) {
    throw InputError("trial setup: mode: " + mode + ": expected a filter mode");
  }
  LimitationOptions& l = setup.scene.limitations;
  l.activation = j.at("activation").get<std::string>() == "automatic" ? ActivationMode::kAutomatic
                                                                     : ActivationMode::kFixed;
  l.activation_distance = j.at("activation_distance").get<double>();
  l.activation_angle = j.at("activation_angle").get<double>();
  l.clearance = j.at("clearance").get<double>();
  setup.options.vsd.mass = j.at("vsd").at("mass").get<double>();
  setup.options.vsd.stiffness = j.at("vsd").at("stiffness").get<double>();
  setup.options.vsd.damping = j.at("vsd").at("damping").get<double>();
  setup.options.dynamics =
      j.at("dynamics").get<std::string>() == "kinematic" ? Dynamics::kKinematic : Dynamics::kMultiBody;
  return setup;
}

TrialSetup trialSetup(const StudyPart& part, const StudyCondition& condition, Dynamics dynamics) {
  // through the JSON, so that a replay from the record is the same setup as the run
  return setupFromJson(setupToJson(part, condition, dynamics));
}

TrialRecorder::TrialRecorder(record::StudyDatabase& db, const nlohmann::json& setup_json,
                             const TrialSetup& setup, const StudyTrialPlan& plan)
    : db_(db),
      plan_(plan),
      targets_(setup.scene.task),
      period_(setup.scene.period()),
      meter_(static_cast<int>(setup.scene.task.size())),
      mode_name_(toString(setup.options.mode)) {
  plan_.start.mode = mode_name_;
  id_ = plan_.repeats != 0 ? db_.repeatTrial(plan_.repeats, plan_.repeat_reason, 0.0)
                          : db_.startTrial(plan_.start);
  db_.addEvent(id_, {0.0, "setup", setup_json.dump()});
  if (plan_.stroop) stroop_.emplace(*plan_.stroop, plan_.stroop_seed);
  record::SampleWriterOptions writer;
  writer.decimation = plan_.sample_decimation;
  samples_ = std::make_unique<record::SampleWriter>(db_, id_, writer);
}

void TrialRecorder::record(const SimulationStep& s, double wall_now) {
  t_ = s.t;
  const TrialTickEvents e = meter_.observe(s, period_);
  if (e.clock_started) db_.addEvent(id_, {s.t, "clock_started", "{}"});
  for (int k = 0; k < e.targets_reached; ++k) {
    const int target = s.target - e.targets_reached + k;
    db_.addTargetTime(id_, {target, targets_[target].name, meter_.measures().target_times[target]});
  }
  if (e.contact_onsets > 0 || e.contact_onsets_unprotected > 0) {
    db_.addEvent(id_, {s.t, "contact",
                       nlohmann::json{{"protected", e.contact_onsets},
                                      {"unprotected", e.contact_onsets_unprotected}}
                           .dump()});
    if (stroop_) stroop_->collided(e.contact_onsets + e.contact_onsets_unprotected);
  }
  if (e.activation_onset) {
    db_.addEvent(id_, {s.t, "activation",
                       nlohmann::json{{"status", toString(s.status)},
                                      {"limitations", s.active_limitations}}
                           .dump()});
  }
  if (stroop_ && meter_.measures().started && !meter_.measures().completed) {
    // words from the clock's start, on the trial's own clock
    if (const auto word = stroop_->update(s.t - meter_.measures().t_start)) {
      db_.addEvent(id_, {s.t, "stroop_word",
                         nlohmann::json{{"number", word->number},
                                        {"word", stroop_->task().colours[word->word]},
                                        {"ink", stroop_->task().colours[word->ink]}}
                             .dump()});
    }
  }
  samples_->add(sampleOf(s, ticks_++, mode_name_.c_str()));
  samples_->flushIfDue(wall_now);
}

StroopAnswer TrialRecorder::stroopAnswer(int colour) {
  if (!stroop_ || finished_) return StroopAnswer::kIgnored;
  const StroopAnswer a = stroop_->answer(colour);
  if (a != StroopAnswer::kIgnored) {
    const int n = static_cast<int>(stroop_->task().colours.size());
    db_.addEvent(id_, {t_, "stroop_answer",
                       nlohmann::json{{"colour", colour >= 0 && colour < n ? stroop_->task().colours[colour] : "?"},
                                      {"correct", a == StroopAnswer::kCorrect}}
                           .dump()});
  }
  return a;
}

void TrialRecorder::addEvent(const std::string& kind, const std::string& detail) {
  db_.addEvent(id_, {t_, kind, detail});
}

void TrialRecorder::flushIfDue(double wall_now) { samples_->flushIfDue(wall_now); }

bool TrialRecorder::done() const { return meter_.measures().completed || t_ >= plan_.timeout; }

std::int64_t TrialRecorder::finish(const std::string& reason) {
  if (finished_) return id_;
  finished_ = true;
  samples_->flush();
  const TrialMeasures& m = meter_.measures();
  record::TrialMetrics metrics;
  if (m.completed) metrics.completion_time = m.completion_time;
  metrics.contacts = m.contacts;
  metrics.activations = m.activations;
  metrics.stuck_time = m.stuck_time;
  metrics.path_length = m.path_length;
  if (stroop_) {
    stroop_->finish();
    metrics.stroop_score = stroop_->tally().mistakes;
  }
  char timeout[64];
  std::snprintf(timeout, sizeof timeout, "timeout after %g s", plan_.timeout);
  const std::string why = reason.empty() ? timeout : reason;
  db_.finishTrial(id_, m.completed ? record::TrialState::kCompleted : record::TrialState::kAborted,
                  t_, metrics, m.completed ? "" : why);
  return id_;
}

std::int64_t TrialRecorder::stopForRepeat() {
  if (!finished_) {
    finished_ = true;
    samples_->flush();
  }
  return id_;
}

}  // namespace glissade::study
