#include "study/synthetic_study.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <sstream>

#include "glissade/io/input_error.h"
#include "record/study_database.h"
#include "study/study_draws.h"
#include "study/study_session.h"
#include "study/study_trial.h"

namespace glissade::study {
namespace {

using Clock = std::chrono::steady_clock;

double secondsSince(Clock::time_point t0) {
  return std::chrono::duration<double>(Clock::now() - t0).count();
}

std::string readText(const std::string& path) {
  std::ifstream in(path);
  std::stringstream text;
  text << in.rdbuf();
  return text.str();
}

// The time a straight-line pursuit through the targets at the participant's top speed takes.
double idealTime(const Scene& scene, double speed) {
  KinematicsData data(scene.robot);
  forwardKinematics(scene.robot, scene.q_start, &data);
  Eigen::Vector3d p = data.X_W_E.translation();
  double length = 0.0;
  for (const TaskTarget& t : scene.task) {
    length += std::max(0.0, (t.p_W - p).norm() - t.tolerance);
    p = t.p_W;
  }
  return length / speed;
}

// The synthetic participant's answers to the Stroop words: after a reaction time, the ink, the
// word (the Stroop error) or nothing.
class StroopAnswerer {
 public:
  StroopAnswerer(const SyntheticParticipant& p, unsigned seed) : p_(p), rng_(seed) {}

  void tick(StudyTrial& trial, double t) {
    const auto& run = trial.stroop();
    if (!run || !run->current()) return;
    const StroopWord& word = *run->current();
    if (word.number != seen_) {
      seen_ = word.number;
      const StroopAnswerDraw d = stroopAnswerDraw(rng_);
      answer_ = d.choice < p_.stroop_omission                     ? -1
                : d.choice < p_.stroop_omission + p_.stroop_wrong ? word.word
                                                                  : word.ink;
      answer_at_ = t + p_.stroop_reaction * (0.7 + 0.6 * d.delay);
    }
    if (answer_ >= 0 && t >= answer_at_) {
      trial.stroopAnswer(answer_);
      answer_ = -1;
    }
  }

 private:
  SyntheticParticipant p_;
  RandomEngine rng_;
  int seen_ = -1;
  int answer_ = -1;
  double answer_at_ = 0.0;
};

}  // namespace

SyntheticParticipant syntheticParticipant(unsigned seed, int number) {
  const TraitDraws d = traitDraws(seed, number);
  SyntheticParticipant p;
  char id[16];
  std::snprintf(id, sizeof id, "S%02d", number);
  p.id = id;
  p.op.gain = 1.2 + 1.6 * d.skill;
  p.op.max_speed = 0.08 + 0.10 * d.max_speed;
  p.op.reaction_delay = 0.35 - 0.2 * d.skill;
  p.op.noise = 0.006 + 0.012 * d.noise;
  p.op.one_axis_at_a_time = d.one_axis < 0.6;  // most thesis participants drove one axis at a time
  p.op.stall_time = 1.0 + 1.5 * d.stall_time;
  p.stroop_omission = 0.04 + 0.12 * (1.0 - d.skill);
  p.stroop_wrong = 0.03 + 0.10 * d.stroop_wrong;
  p.stroop_reaction = 0.6 + 0.6 * d.stroop_reaction;
  p.rating_bias = -0.8 + 1.6 * d.rating_bias;
  return p;
}

HumanOperatorParameters syntheticHumanTraits(const HumanPopulation& population, unsigned seed,
                                             int number) {
  const HumanTraitDraws d = humanTraitDraws(seed, number);
  return personOf(population, d.several_axes, d.speed, d.rotation, d.stroop, d.stall);
}

std::string syntheticNote(unsigned seed, OperatorKind kind) {
  const std::string s = std::to_string(seed);
  return kind == OperatorKind::kPursuit ? "synthetic (seed " + s + ")"
                                        : "synthetic (seed " + s + ", operator " + toString(kind) + ")";
}

int syntheticRating(const SyntheticParticipant& p, double completion_time, double ideal_time,
                    int contacts, int scale_points, unsigned noise_seed) {
  // the rating falls as the task takes longer than a clean pursuit would; a task not done
  // rates as taking three times the ideal
  const double ratio = completion_time > 0.0 ? completion_time / std::max(ideal_time, 1e-3) : 3.0;
  const double top = static_cast<double>(scale_points);
  const double rating = top + 0.5 - 1.2 * (ratio - 1.0) - 0.7 * contacts + p.rating_bias + ratingNoise(noise_seed);
  return static_cast<int>(std::clamp(std::round(rating), 1.0, top));
}

SyntheticStudyResult runSyntheticStudy(const SyntheticStudyOptions& options,
                                       const std::function<void(const std::string&)>& progress) {
  if (options.participants < 1 || options.participants > 1000) {
    throw InputError("--synthetic: " + std::to_string(options.participants) +
                     ": expected 1 to 1000 participants");
  }
  if (options.sample_decimation < 1) {
    throw InputError("--decimation: " + std::to_string(options.sample_decimation) + ": expected >= 1");
  }
  const StudyProtocol protocol = loadProtocol(options.protocol);
  const std::string text = readText(options.protocol);
  record::StudyDatabase db(options.db);
  const Clock::time_point start = Clock::now();
  SyntheticStudyResult result;
  for (int k = 0; k < options.participants; ++k) {
    const int number = options.first_participant + k;
    SyntheticParticipant person = syntheticParticipant(options.seed, number);
    const bool human = options.operator_kind == OperatorKind::kHuman;
    if (human) person.human = syntheticHumanTraits(options.population, options.seed, number);
    // the top speed the ratings compare a trial with
    const double top_speed = human ? person.human.max_linear_speed : person.op.max_speed;
    // a new participant, or one whose session was cut short: resumed where it stopped
    StudySessionOptions session_options;
    session_options.participant = person.id;
    session_options.note = syntheticNote(options.seed, options.operator_kind);
    session_options.order_row = number - 1;
    session_options.seed = options.seed;
    session_options.sample_decimation = options.sample_decimation;
    session_options.dynamics = options.dynamics;
    session_options.trial_timeout = options.trial_timeout;
    // run again after a crash or a preemption, a batch goes on where it stopped: participants
    // it completed are skipped, the one it was running is resumed (StudySession); a
    // participant of another batch is refused
    if (const std::optional<record::Participant> known = db.participant(person.id)) {
      if (known->note != session_options.note) {
        throw InputError(db.path(), 0, "participant", person.id + " (" + known->note + ")",
                         "a participant of this batch (" + session_options.note +
                             "): another seed or batch wrote it; give this batch its own --db "
                             "or --first-participant");
      }
      const std::vector<record::Session> sessions = db.sessions(person.id);
      if (!sessions.empty() && sessions.back().state == record::SessionState::kCompleted) {
        if (sessions.back().start.protocol_hash != protocolHash(text)) {
          throw InputError(db.path(), 0, "participant", person.id,
                           "a participant of this protocol (" + protocol.name +
                               " as it is now): the database has their session of another "
                               "version of it; give this batch its own --db");
        }
        ++result.skipped_participants;
        continue;
      }
    }
    StudySession session(db, protocol, text, session_options);
    if (session.resumed()) ++result.resumed_sessions;
    if (progress) progress(person.id);
    // the condition's last recorded trial, which its questionnaire rates
    double last_time = -1.0;
    int last_contacts = 0;
    double ideal = 1.0;
    while (!session.finished()) {
      const SessionStep& step = session.step();
      if (step.kind == SessionStepKind::kTrial && step.kept) {
        // recorded before the interruption: kept, and rated from its record
        const record::Trial& t = *step.kept;
        last_time = t.metrics && t.metrics->completion_time ? *t.metrics->completion_time : -1.0;
        last_contacts = t.metrics ? t.metrics->contacts : 0;
        ideal = idealTime(trialSetup(*session.part(), *session.condition(), options.dynamics).scene,
                          top_speed);
        ++result.skipped_trials;
      } else if (step.kind == SessionStepKind::kTrial) {
        const StudyTrialPlan plan = session.trialPlan();
        StudyTrial trial(db, *session.part(), *session.condition(), options.dynamics, plan);
        const unsigned op_seed = operatorSeed(options.seed, number, step.ordinal);
        SyntheticOperator pursuit(trial.simulation().scene(), person.op, op_seed);
        // the human model is told the task and nothing else of the trial (no mode, no scene)
        HumanOperator person_model(humanTaskOf(trial.simulation().scene()), person.human, op_seed);
        StroopAnswerer answers(person, plan.stroop_seed + 1);
        ideal = idealTime(trial.simulation().scene(), top_speed);
        while (!trial.done()) {
          const SimulationStep& before = trial.simulation().last();
          const double t = trial.simulation().time();
          VectorT v;
          if (human) {
            HumanObservation seen;
            seen.t = t;
            seen.X_W_E = before.X_W_E;
            seen.target = before.target;
            const auto& stroop = trial.stroop();
            seen.stroop_word = stroop && stroop->current() ? stroop->current()->number : -1;
            v = person_model.command(seen);
          } else {
            v = pursuit.command(t, before.X_W_E, before.target);
          }
          const SimulationStep& s = trial.tick(v, secondsSince(start));
          answers.tick(trial, s.t);
        }
        trial.finish();
        ++result.trials;
        result.simulated_seconds += trial.simulation().time();
        const TrialMeasures& m = trial.measures();
        (m.completed ? result.completed_trials : result.aborted_trials) += 1;
        last_time = m.completed ? m.completion_time : -1.0;
        last_contacts = m.contacts + m.contacts_unprotected;
      } else if (step.kind == SessionStepKind::kQuestionnaire) {
        // rating the condition's last recorded trial
        const Questionnaire& q = *protocol.questionnaire;
        const int ordinal = session.steps()[session.stepIndex() - 1].ordinal + 1;
        std::vector<int> ratings;
        for (std::size_t item = 0; item < q.items.size(); ++item) {
          ratings.push_back(syntheticRating(person, last_time, ideal, last_contacts, q.scale_points,
                                            ratingSeed(options.seed, number, ordinal, item)));
        }
        session.submitAnswers(ratings);
        continue;
      }
      // instructions are read at once; practice given as a duration is not simulated
      session.next();
    }
    ++result.participants;
  }
  result.wall_seconds = secondsSince(start);
  return result;
}

}  // namespace glissade::study
