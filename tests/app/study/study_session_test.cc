// A participant's session: the plan of steps a protocol gives (instructions, practice, trials,
// questionnaires, in the participant's condition order), the trial plans, a whole session walked
// headless into a database, the resume of a session cut short, and the sessions that cannot be
// started again.
#include "study/study_session.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <iomanip>
#include <map>
#include <memory>
#include <set>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

#include "app/study/quick_trial_scene.h"
#include "app/test_files.h"
#include "glissade/io/input_error.h"
#include "glissade/kinematics/kinematics.h"
#include "study/condition_order.h"
#include "study/study_trial.h"

namespace glissade::study {
namespace {

using testing::writeFile;



std::string readFile(const std::string& path) {
  std::ifstream in(path);
  std::stringstream text;
  text << in.rdbuf();
  return text.str();
}

// The quick-trial scene (quick_trial_scene.h).

// Part 0: protocol and part instructions, three conditions in a Latin square, practice of both
// kinds, two recorded trials each, the questionnaire, the Stroop task. Part 1: two conditions
// in a seeded shuffle, one trial each, no practice, no questionnaire, no instructions.
const std::string kFullProtocol = R"(name: session-test
instructions: Welcome to the study.
questionnaire:
  scale_points: 5
  anchors: [disagree, agree]
  items:
    - {id: ease, text: "It was easy."}
    - {id: control, text: "I was in control."}
parts:
  - name: reach
    instructions: Reach the two points.
    task: {scene: reach.yaml}
    conditions:
      - {name: sliding, mode: tr-tr}
      - {name: stopping, mode: stop}
      - {name: unfiltered, mode: "off"}
    order: {kind: latin_square}
    practice: {duration_s: 30, trials: 1}
    trials: 2
    secondary_task:
      kind: stroop
      interval_s: 0.5
      colours: [red, green, blue]
      penalties: {omission: 2, wrong_colour: 1, collision: 3}
  - name: near
    task: {scene: reach.yaml, targets: [near]}
    conditions:
      - {name: sliding, mode: tr-tr}
      - {name: stopping, mode: stop}
    order: {kind: random, seed: 7}
    questionnaire: false
)";

// For the resume: two conditions, one trial each after a practice of a duration only, so that
// once the first trial is done the first condition is all kept.
const std::string kResumeProtocol = R"(name: resume-test
instructions: Welcome to the study.
questionnaire:
  scale_points: 7
  anchors: [disagree, agree]
  items:
    - {id: ease, text: "It was easy."}
    - {id: control, text: "I was in control."}
    - {id: again, text: "I would use it again."}
parts:
  - name: reach
    instructions: Reach the two points.
    task: {scene: reach.yaml}
    conditions:
      - {name: sliding, mode: tr-tr}
      - {name: stopping, mode: stop}
    order: {kind: latin_square}
    practice: {duration_s: 10}
    trials: 1
)";

// A protocol file and its text, with the scene next to it, in this test's own directory.
struct ProtocolFiles {
  std::string dir;
  std::string path;
  std::string text;
  StudyProtocol protocol;
  std::string db;  // a study database path in the same directory
};

ProtocolFiles writeProtocol(const std::string& text) {
  ProtocolFiles f;
  f.dir = glissade::testing::testDirectory("study_session_");
  testing::writeQuickTrialScene(f.dir + "/reach.yaml");
  f.path = f.dir + "/protocol.yaml";
  writeFile(f.path, text);
  f.text = readFile(f.path);
  f.protocol = loadProtocol(f.path);
  f.db = f.dir + "/study.db";
  return f;
}

StudySessionOptions sessionOptions(const std::string& participant, int order_row = -1) {
  StudySessionOptions o;
  o.participant = participant;
  o.order_row = order_row;
  o.seed = 3;
  o.dynamics = Dynamics::kKinematic;
  o.trial_timeout = 5.0;
  return o;
}

// The command of a proportional pursuit of the current target (zero once all are reached).
VectorT pursuit(const Simulation& sim) {
  const SimulationStep& last = sim.last();
  VectorT v = VectorT::Zero(sim.scene().robot.task_dim());
  if (last.target >= static_cast<int>(sim.scene().task.size())) return v;
  Eigen::Vector3d e = sim.scene().task[last.target].p_W - last.X_W_E.translation();
  e *= 5.0;
  if (e.norm() > 0.1) e *= 0.1 / e.norm();
  v.head<3>() = e;
  return v;
}

// Drives a trial to its end, with `idle` ticks of no command first; returns the ticks.
long drive(StudyTrial& trial, int idle = 0) {
  long ticks = 0;
  while (!trial.done()) {
    const VectorT v = ticks < idle ? VectorT::Zero(trial.simulation().scene().robot.task_dim())
                                   : pursuit(trial.simulation());
    trial.tick(v, 0.01 * static_cast<double>(ticks));
    ++ticks;
  }
  return ticks;
}

// The answers given to the questionnaire on `condition`: different for each condition and item.
std::vector<int> answersFor(const std::string& condition, std::size_t items, int scale_points) {
  std::vector<int> values;
  for (std::size_t i = 0; i < items; ++i) {
    values.push_back(1 + static_cast<int>((condition.size() * 3 + i * 2) % scale_points));
  }
  return values;
}

// Walks the session to its end: instructions and practice passed, trials driven and finished,
// questionnaires answered with answersFor. Returns the ids of the trials it recorded.
std::vector<std::int64_t> walk(StudySession& session, record::StudyDatabase& db) {
  std::vector<std::int64_t> ids;
  const StudyProtocol& protocol = session.protocol();
  while (!session.finished()) {
    const SessionStep& step = session.step();
    if (step.kind == SessionStepKind::kTrial && !step.kept) {
      StudyTrial trial(db, *session.part(), *session.condition(), Dynamics::kKinematic,
                       session.trialPlan());
      drive(trial);
      ids.push_back(trial.finish());
    } else if (step.kind == SessionStepKind::kQuestionnaire) {
      session.submitAnswers(answersFor(session.condition()->name, protocol.questionnaire->items.size(),
                                       protocol.questionnaire->scale_points));
      continue;
    }
    session.next();
  }
  return ids;
}


// A step as the test expects it, for a readable comparison.
struct Expected {
  SessionStepKind kind;
  int part = -1;
  int condition = -1;
  bool practice = false;
  int repetition = 0;
  int ordinal = -1;
  double duration = 0.0;
};

std::string describe(const SessionStepKind kind, int part, int condition, bool practice,
                     int repetition, int ordinal, double duration) {
  std::ostringstream out;
  out << toString(kind) << " part " << part << " condition " << condition << " practice "
      << practice << " repetition " << repetition << " ordinal " << ordinal << " duration "
      << duration;
  return out.str();
}

std::vector<std::string> describe(const std::vector<Expected>& steps) {
  std::vector<std::string> out;
  for (const Expected& e : steps) {
    out.push_back(describe(e.kind, e.part, e.condition, e.practice, e.repetition, e.ordinal, e.duration));
  }
  return out;
}

std::vector<std::string> describe(const std::vector<SessionStep>& steps) {
  std::vector<std::string> out;
  for (const SessionStep& s : steps) {
    out.push_back(describe(s.kind, s.part, s.condition, s.practice, s.repetition, s.ordinal, s.duration));
  }
  return out;
}

// The full protocol's steps for order row `row`, written out from the protocol above.
std::vector<Expected> fullProtocolSteps(const StudyProtocol& p, int row) {
  using K = SessionStepKind;
  std::vector<Expected> steps;
  steps.push_back({K::kInstructions, -1});
  steps.push_back({K::kInstructions, 0});
  int ordinal = 0;
  for (int c : conditionOrder(p.parts[0], row)) {
    steps.push_back({K::kPractice, 0, c, false, 0, -1, 30.0});
    steps.push_back({K::kTrial, 0, c, true, 0, ordinal++});
    steps.push_back({K::kTrial, 0, c, false, 0, ordinal++});
    steps.push_back({K::kTrial, 0, c, false, 1, ordinal++});
    steps.push_back({K::kQuestionnaire, 0, c});
  }
  for (int c : conditionOrder(p.parts[1], row)) steps.push_back({K::kTrial, 1, c, false, 0, ordinal++});
  steps.push_back({K::kFinished});
  return steps;
}

TEST(StudySessionTest, TheStepsFollowTheProtocolInTheParticipantsOrder) {
  const ProtocolFiles f = writeProtocol(kFullProtocol);
  // the orders must differ between rows for the test to tell them apart
  ASSERT_NE(conditionOrder(f.protocol.parts[0], 1), conditionOrder(f.protocol.parts[0], 0));
  record::StudyDatabase db(f.db);
  for (int row : {1, 4}) {
    const std::string id = "P" + std::to_string(row);
    StudySession session(db, f.protocol, f.text, sessionOptions(id, row));
    EXPECT_FALSE(session.resumed());
    EXPECT_EQ(session.orderRow(), row);
    EXPECT_EQ(session.stepIndex(), 0);
    EXPECT_EQ(describe(session.steps()), describe(fullProtocolSteps(f.protocol, row))) << "row " << row;
    EXPECT_EQ(session.stepCount(), 2 + 3 * 5 + 2 + 1);
    // ordinals run 0..n-1 over the trials, in order; no step is kept in a new session
    int next_ordinal = 0;
    for (const SessionStep& s : session.steps()) {
      EXPECT_FALSE(s.kept.has_value());
      if (s.kind == SessionStepKind::kTrial) {
        EXPECT_EQ(s.ordinal, next_ordinal++);
      } else {
        EXPECT_EQ(s.ordinal, -1);
      }
    }
    EXPECT_EQ(next_ordinal, 3 * 3 + 2);
    EXPECT_EQ(session.steps().back().kind, SessionStepKind::kFinished);
    // the session is recorded as running, with the protocol as run
    const record::Session stored = db.session(session.sessionId());
    EXPECT_EQ(stored.state, record::SessionState::kRunning);
    EXPECT_EQ(stored.start.participant_id, id);
    EXPECT_EQ(stored.start.protocol_name, "session-test");
    EXPECT_EQ(stored.start.protocol_text, f.text);
    EXPECT_EQ(stored.start.protocol_hash, protocolHash(f.text));
    // the part and condition of the steps
    EXPECT_EQ(session.part(), nullptr);
    EXPECT_EQ(session.condition(), nullptr);
    session.next();
    ASSERT_NE(session.part(), nullptr);
    EXPECT_EQ(session.part()->name, "reach");
    EXPECT_EQ(session.condition(), nullptr);
    session.next();
    ASSERT_EQ(session.step().kind, SessionStepKind::kPractice);
    ASSERT_NE(session.condition(), nullptr);
    EXPECT_EQ(session.condition()->name,
              f.protocol.parts[0].conditions[conditionOrder(f.protocol.parts[0], row)[0]].name);
    EXPECT_EQ(session.setupJson().at("mode").get<std::string>(),
              toString(session.condition()->mode));
    EXPECT_EQ(session.setupJson().at("dynamics").get<std::string>(), "kinematic");
    session.abort();
  }
  // the hash tells protocol texts apart
  EXPECT_NE(protocolHash(f.text), protocolHash(f.text + " "));
  EXPECT_EQ(protocolHash(f.text).rfind("xxh3-128:", 0), 0u);
  EXPECT_EQ(protocolHash(f.text).size(), 9u + 32u);
}

TEST(StudySessionTest, WithoutAnOrderRowTheParticipantsPositionIsTheRow) {
  const ProtocolFiles f = writeProtocol(kFullProtocol);
  record::StudyDatabase db(f.db);
  StudySession first(db, f.protocol, f.text, sessionOptions("P01"));
  StudySession second(db, f.protocol, f.text, sessionOptions("P02"));
  EXPECT_EQ(first.orderRow(), 0);
  EXPECT_EQ(second.orderRow(), 1);
  EXPECT_NE(first.sessionId(), second.sessionId());
  // the steps are those of the rows: P02 meets the conditions in row 1's order
  EXPECT_EQ(describe(first.steps()), describe(fullProtocolSteps(f.protocol, 0)));
  EXPECT_EQ(describe(second.steps()), describe(fullProtocolSteps(f.protocol, 1)));
  std::vector<int> met;
  for (const SessionStep& s : second.steps()) {
    if (s.kind == SessionStepKind::kQuestionnaire) met.push_back(s.condition);
  }
  EXPECT_EQ(met, conditionOrder(f.protocol.parts[0], 1));
  ASSERT_EQ(db.participants().size(), 2u);
  EXPECT_EQ(db.participants()[1].id, "P02");
}

TEST(StudySessionTest, TrialPlansSayWhereEachTrialIs) {
  const ProtocolFiles f = writeProtocol(kFullProtocol);
  record::StudyDatabase db(f.db);
  StudySessionOptions options = sessionOptions("P07", 2);
  options.sample_decimation = 4;
  options.trial_timeout = 42.0;
  StudySession session(db, f.protocol, f.text, options);
  EXPECT_THROW(session.trialPlan(), std::logic_error);  // the protocol's instructions
  const std::vector<Expected> expected = fullProtocolSteps(f.protocol, 2);
  std::set<unsigned> seeds;
  int trials = 0;
  for (int k = 0; !session.finished(); ++k, session.next()) {
    ASSERT_LT(k, static_cast<int>(expected.size()));
    const Expected& e = expected[k];
    if (session.step().kind != SessionStepKind::kTrial) {
      EXPECT_THROW(session.trialPlan(), std::logic_error) << "step " << k;
      continue;
    }
    ++trials;
    const StudyTrialPlan plan = session.trialPlan();
    const StudyPart& part = f.protocol.parts[e.part];
    EXPECT_EQ(plan.start.session_id, session.sessionId());
    EXPECT_EQ(plan.start.part, e.part);
    EXPECT_EQ(plan.start.condition, part.conditions[e.condition].name) << "step " << k;
    EXPECT_EQ(plan.start.practice, e.practice) << "step " << k;
    EXPECT_EQ(plan.start.repetition, e.repetition) << "step " << k;
    EXPECT_EQ(plan.start.ordinal, e.ordinal) << "step " << k;
    // the Stroop task in part 0's recorded trials only
    EXPECT_EQ(plan.stroop.has_value(), e.part == 0 && !e.practice) << "step " << k;
    if (plan.stroop) {
      EXPECT_DOUBLE_EQ(plan.stroop->interval_s, 0.5);
      EXPECT_EQ(plan.stroop->colours, (std::vector<std::string>{"red", "green", "blue"}));
    }
    seeds.insert(plan.stroop_seed);
    EXPECT_EQ(plan.sample_decimation, 4);
    EXPECT_DOUBLE_EQ(plan.timeout, 42.0);
    EXPECT_EQ(plan.repeats, 0);
    EXPECT_TRUE(plan.repeat_reason.empty());
  }
  EXPECT_EQ(trials, 11);
  EXPECT_EQ(seeds.size(), 11u);  // each trial its own Stroop words
  EXPECT_EQ(db.session(session.sessionId()).state, record::SessionState::kCompleted);
}

TEST(StudySessionTest, AWholeSessionWalkedHeadlessIsRecorded) {
  const ProtocolFiles f = writeProtocol(kFullProtocol);
  record::StudyDatabase db(f.db);
  StudySession session(db, f.protocol, f.text, sessionOptions("P01"));
  const std::vector<Expected> expected = fullProtocolSteps(f.protocol, 0);
  const Questionnaire& q = *f.protocol.questionnaire;

  // up to the first questionnaire, then a few bad answers: refused, nothing recorded
  std::vector<std::int64_t> ids;
  while (session.step().kind != SessionStepKind::kQuestionnaire) {
    ASSERT_FALSE(session.finished());
    if (session.step().kind == SessionStepKind::kTrial) {
      StudyTrial trial(db, *session.part(), *session.condition(), Dynamics::kKinematic,
                       session.trialPlan());
      drive(trial, 3);
      ids.push_back(trial.finish());
    }
    session.next();
  }
  const int at = session.stepIndex();
  EXPECT_THROW(session.submitAnswers({3}), std::invalid_argument);           // one answer of two
  EXPECT_THROW(session.submitAnswers({3, 3, 3}), std::invalid_argument);     // three of two
  EXPECT_THROW(session.submitAnswers({3, 0}), std::invalid_argument);        // below 1
  EXPECT_THROW(session.submitAnswers({q.scale_points + 1, 3}), std::invalid_argument);  // above
  EXPECT_THROW(session.submitAnswers({}), std::invalid_argument);
  EXPECT_EQ(session.stepIndex(), at);
  EXPECT_TRUE(db.answers(session.sessionId()).empty());
  // no trial plan at a questionnaire
  EXPECT_THROW(session.trialPlan(), std::logic_error);

  // the rest of the session
  for (std::int64_t id : walk(session, db)) ids.push_back(id);
  EXPECT_TRUE(session.finished());
  EXPECT_THROW(session.submitAnswers({3, 3}), std::logic_error);

  const record::Session stored = db.session(session.sessionId());
  EXPECT_EQ(stored.state, record::SessionState::kCompleted);
  EXPECT_FALSE(stored.ended_utc.empty());

  // one trial per trial step, in its place, each completed
  std::vector<Expected> trial_steps;
  for (const Expected& e : expected) {
    if (e.kind == SessionStepKind::kTrial) trial_steps.push_back(e);
  }
  const std::vector<record::Trial> trials = db.trials(session.sessionId());
  ASSERT_EQ(trials.size(), trial_steps.size());
  ASSERT_EQ(ids.size(), trial_steps.size());
  for (std::size_t k = 0; k < trials.size(); ++k) {
    const record::Trial& t = trials[k];
    const Expected& e = trial_steps[k];
    const StudyCondition& c = f.protocol.parts[e.part].conditions[e.condition];
    EXPECT_EQ(t.id, ids[k]);
    EXPECT_EQ(t.start.part, e.part) << "trial " << k;
    EXPECT_EQ(t.start.condition, c.name) << "trial " << k;
    EXPECT_EQ(t.start.mode, toString(c.mode)) << "trial " << k;
    EXPECT_EQ(t.start.practice, e.practice) << "trial " << k;
    EXPECT_EQ(t.start.repetition, e.repetition) << "trial " << k;
    EXPECT_EQ(t.start.ordinal, e.ordinal) << "trial " << k;
    EXPECT_EQ(t.state, record::TrialState::kCompleted) << "trial " << k << ": " << t.reason;
    ASSERT_TRUE(t.metrics.has_value());
    EXPECT_TRUE(t.metrics->completion_time.has_value()) << "trial " << k;
    // the Stroop task ran in part 0's recorded trials only: a word at the clock's start
    EXPECT_EQ(t.metrics->stroop_score.has_value(), e.part == 0 && !e.practice) << "trial " << k;
    int words = 0;
    for (const record::Event& ev : db.events(t.id)) words += ev.kind == "stroop_word" ? 1 : 0;
    EXPECT_EQ(words > 0, e.part == 0 && !e.practice) << "trial " << k;
    EXPECT_GT(db.sampleCount(t.id), 0);
  }

  // one answer per condition of part 0 and item, with the values given
  std::map<std::pair<std::string, std::string>, std::int64_t> answers;
  for (const record::Answer& a : db.answers(session.sessionId())) {
    EXPECT_EQ(a.part, 0);
    answers[{a.condition, a.item}] = a.value;
  }
  EXPECT_EQ(answers.size(), 3u * q.items.size());
  for (const StudyCondition& c : f.protocol.parts[0].conditions) {
    const std::vector<int> given = answersFor(c.name, q.items.size(), q.scale_points);
    for (std::size_t i = 0; i < q.items.size(); ++i) {
      const auto a = answers.find({c.name, q.items[i].id});
      ASSERT_NE(a, answers.end()) << c.name << " " << q.items[i].id;
      EXPECT_EQ(a->second, given[i]) << c.name << " " << q.items[i].id;
    }
  }
  // the values differ between conditions, so that a mix-up would show
  EXPECT_NE(answersFor("sliding", 2, 5), answersFor("stopping", 2, 5));
  EXPECT_NE(answersFor("stopping", 2, 5), answersFor("unfiltered", 2, 5));

  // next() past the end does nothing more
  session.next();
  EXPECT_TRUE(session.finished());
}

// Runs the resume protocol's session of P01 up to the first ticks of its second trial and
// leaves it there, as a crash would: the objects are destroyed without finishing anything.
struct Crash {
  std::int64_t session_id = 0;
  std::int64_t first_trial = 0;
  std::int64_t second_trial = 0;
  double last_t = 0.0;  // the second trial's last tick [s]
};

// With `time_out_first`, the first trial gets no command and is aborted at a short timeout.
Crash runAndCrash(const ProtocolFiles& f, int order_row, bool time_out_first = false) {
  Crash crash;
  auto db = std::make_unique<record::StudyDatabase>(f.db);
  auto session = std::make_unique<StudySession>(*db, f.protocol, f.text, sessionOptions("P01", order_row));
  crash.session_id = session->sessionId();
  // instructions, part instructions, practice, the first trial
  for (int k = 0; k < 3; ++k) {
    EXPECT_NE(session->step().kind, SessionStepKind::kTrial);
    session->next();
  }
  EXPECT_EQ(session->step().kind, SessionStepKind::kTrial);
  {
    StudyTrialPlan plan = session->trialPlan();
    if (time_out_first) plan.timeout = 0.3;
    StudyTrial trial(*db, *session->part(), *session->condition(), Dynamics::kKinematic, plan);
    drive(trial, time_out_first ? 1000000 : 0);
    crash.first_trial = trial.finish();
    EXPECT_EQ(trial.measures().completed, !time_out_first);
  }
  session->next();
  // the first condition's questionnaire
  EXPECT_EQ(session->step().kind, SessionStepKind::kQuestionnaire);
  const Questionnaire& q = *f.protocol.questionnaire;
  session->submitAnswers(answersFor(session->condition()->name, q.items.size(), q.scale_points));
  // the second condition's practice, and the start of its trial
  EXPECT_EQ(session->step().kind, SessionStepKind::kPractice);
  session->next();
  EXPECT_EQ(session->step().kind, SessionStepKind::kTrial);
  auto trial = std::make_unique<StudyTrial>(*db, *session->part(), *session->condition(),
                                            Dynamics::kKinematic, session->trialPlan());
  crash.second_trial = trial->id();
  for (int k = 0; k < 5; ++k) crash.last_t = trial->tick(pursuit(trial->simulation()), 0.0).t;
  // the crash: nothing finished, nothing ended
  trial.reset();
  session.reset();
  db.reset();
  return crash;
}

TEST(StudySessionTest, AnInterruptedSessionIsResumed) {
  const ProtocolFiles f = writeProtocol(kResumeProtocol);
  const Crash crash = runAndCrash(f, -1);
  const std::vector<int> order = conditionOrder(f.protocol.parts[0], 0);
  const std::string first = f.protocol.parts[0].conditions[order[0]].name;
  const std::string second = f.protocol.parts[0].conditions[order[1]].name;

  record::StudyDatabase db(f.db);
  // the first condition's answers were recorded before the crash
  ASSERT_EQ(db.answers(crash.session_id).size(), f.protocol.questionnaire->items.size());
  StudySession session(db, f.protocol, f.text, sessionOptions("P01"));
  EXPECT_TRUE(session.resumed());
  EXPECT_EQ(session.sessionId(), crash.session_id);
  EXPECT_EQ(session.orderRow(), 0);
  EXPECT_EQ(db.session(crash.session_id).state, record::SessionState::kRunning);
  EXPECT_EQ(db.trial(crash.second_trial).state, record::TrialState::kInterrupted);
  ASSERT_TRUE(db.trial(crash.second_trial).ended_sim.has_value());
  EXPECT_DOUBLE_EQ(*db.trial(crash.second_trial).ended_sim, crash.last_t);

  // the protocol's instructions again, the part's (not all kept), the first trial kept without
  // its practice or questionnaire, then the second condition from its practice
  using K = SessionStepKind;
  const std::vector<Expected> expected = {
      {K::kInstructions, -1},
      {K::kInstructions, 0},
      {K::kTrial, 0, order[0], false, 0, 0},
      {K::kPractice, 0, order[1], false, 0, -1, 10.0},
      {K::kTrial, 0, order[1], false, 0, 1},
      {K::kQuestionnaire, 0, order[1]},
      {K::kFinished},
  };
  EXPECT_EQ(describe(session.steps()), describe(expected));
  ASSERT_EQ(session.stepCount(), static_cast<int>(expected.size()));
  ASSERT_TRUE(session.steps()[2].kept.has_value());
  EXPECT_EQ(session.steps()[2].kept->id, crash.first_trial);
  EXPECT_EQ(session.steps()[2].kept->state, record::TrialState::kCompleted);
  EXPECT_EQ(session.steps()[2].kept->start.condition, first);
  EXPECT_FALSE(session.steps()[4].kept.has_value());

  // walk to the second trial: it repeats the interrupted one in its place
  session.next();
  session.next();
  ASSERT_EQ(session.step().kind, K::kTrial);
  EXPECT_TRUE(session.step().kept.has_value());
  EXPECT_EQ(session.trialPlan().repeats, 0);  // a kept trial repeats nothing
  session.next();
  ASSERT_EQ(session.step().kind, K::kPractice);
  session.next();
  ASSERT_EQ(session.step().kind, K::kTrial);
  const StudyTrialPlan plan = session.trialPlan();
  EXPECT_EQ(plan.repeats, crash.second_trial);
  EXPECT_EQ(plan.start.ordinal, 1);
  EXPECT_EQ(plan.start.condition, second);
  std::int64_t repetition = 0;
  {
    StudyTrial trial(db, *session.part(), *session.condition(), Dynamics::kKinematic, plan);
    drive(trial);
    repetition = trial.finish();
  }
  const record::Trial old = db.trial(crash.second_trial);
  EXPECT_EQ(old.state, record::TrialState::kRepeated);
  EXPECT_EQ(old.reason.rfind("interrupted", 0), 0u) << old.reason;
  const record::Trial repeated = db.trial(repetition);
  EXPECT_NE(repetition, crash.second_trial);
  EXPECT_EQ(repeated.replaces_trial_id, crash.second_trial);
  EXPECT_EQ(repeated.start.ordinal, 1);
  EXPECT_EQ(repeated.start.condition, second);
  EXPECT_EQ(repeated.state, record::TrialState::kCompleted);
  session.next();
  // the second condition's questionnaire, then the end
  ASSERT_EQ(session.step().kind, K::kQuestionnaire);
  EXPECT_EQ(session.condition()->name, second);
  const Questionnaire& q = *f.protocol.questionnaire;
  session.submitAnswers(answersFor(second, q.items.size(), q.scale_points));
  EXPECT_TRUE(session.finished());
  EXPECT_EQ(db.session(crash.session_id).state, record::SessionState::kCompleted);

  // the record: the kept trial, the interrupted one repeated, its repetition
  const std::vector<record::Trial> trials = db.trials(crash.session_id);
  ASSERT_EQ(trials.size(), 3u);
  EXPECT_EQ(trials[0].id, crash.first_trial);
  EXPECT_EQ(trials[0].state, record::TrialState::kCompleted);
  EXPECT_EQ(trials[1].id, crash.second_trial);
  EXPECT_EQ(trials[2].id, repetition);
  // both conditions answered once per item
  std::map<std::string, int> per_condition;
  for (const record::Answer& a : db.answers(crash.session_id)) ++per_condition[a.condition];
  EXPECT_EQ(per_condition, (std::map<std::string, int>{{first, 3}, {second, 3}}));
  // and the participant's one session
  EXPECT_EQ(db.sessions("P01").size(), 1u);
}

TEST(StudySessionTest, AnAbortedTrialBeforeTheCrashIsKeptToo) {
  const ProtocolFiles f = writeProtocol(kResumeProtocol);
  const Crash crash = runAndCrash(f, -1, true);
  record::StudyDatabase db(f.db);
  ASSERT_EQ(db.trial(crash.first_trial).state, record::TrialState::kAborted);
  StudySession session(db, f.protocol, f.text, sessionOptions("P01"));
  EXPECT_TRUE(session.resumed());
  const std::vector<int> order = conditionOrder(f.protocol.parts[0], 0);
  using K = SessionStepKind;
  const std::vector<Expected> expected = {
      {K::kInstructions, -1},
      {K::kInstructions, 0},
      {K::kTrial, 0, order[0], false, 0, 0},
      {K::kPractice, 0, order[1], false, 0, -1, 10.0},
      {K::kTrial, 0, order[1], false, 0, 1},
      {K::kQuestionnaire, 0, order[1]},
      {K::kFinished},
  };
  EXPECT_EQ(describe(session.steps()), describe(expected));
  ASSERT_GE(session.stepCount(), 3);
  ASSERT_TRUE(session.steps()[2].kept.has_value());
  EXPECT_EQ(session.steps()[2].kept->id, crash.first_trial);
  EXPECT_EQ(session.steps()[2].kept->state, record::TrialState::kAborted);
  session.next();
  session.next();
  session.next();
  session.next();
  ASSERT_EQ(session.step().kind, K::kTrial);
  EXPECT_EQ(session.trialPlan().repeats, crash.second_trial);
}

TEST(StudySessionTest, ACrashBetweenTrialsAsksAPartlyAnsweredQuestionnaireAgain) {
  // the crash right after the first trial, before its questionnaire: asked on resume
  const ProtocolFiles f = writeProtocol(kResumeProtocol);
  std::int64_t session_id = 0, first = 0;
  {
    record::StudyDatabase db(f.db);
    StudySession session(db, f.protocol, f.text, sessionOptions("P01"));
    session_id = session.sessionId();
    for (int k = 0; k < 3; ++k) session.next();
    StudyTrial trial(db, *session.part(), *session.condition(), Dynamics::kKinematic, session.trialPlan());
    drive(trial);
    first = trial.finish();
    session.next();
    // one answer of three recorded (a crash in the middle of the questionnaire)
    db.recordAnswer({session_id, 0, session.condition()->name, "ease", 2, ""});
  }
  record::StudyDatabase db(f.db);
  StudySession session(db, f.protocol, f.text, sessionOptions("P01"));
  EXPECT_TRUE(session.resumed());
  const std::vector<int> order = conditionOrder(f.protocol.parts[0], 0);
  using K = SessionStepKind;
  const std::vector<Expected> expected = {
      {K::kInstructions, -1},
      {K::kInstructions, 0},
      {K::kTrial, 0, order[0], false, 0, 0},
      {K::kQuestionnaire, 0, order[0]},
      {K::kPractice, 0, order[1], false, 0, -1, 10.0},
      {K::kTrial, 0, order[1], false, 0, 1},
      {K::kQuestionnaire, 0, order[1]},
      {K::kFinished},
  };
  EXPECT_EQ(describe(session.steps()), describe(expected));
  ASSERT_GE(session.stepCount(), 3);
  ASSERT_TRUE(session.steps()[2].kept.has_value());
  EXPECT_EQ(session.steps()[2].kept->id, first);
  // no trial was cut short: nothing to repeat
  for (int k = 0; k < 4; ++k) session.next();
  ASSERT_EQ(session.step().kind, K::kPractice);
  session.next();
  ASSERT_EQ(session.step().kind, K::kTrial);
  EXPECT_EQ(session.trialPlan().repeats, 0);
  session.abort();
}

TEST(StudySessionTest, AParticipantWhoseSessionEndedIsRefused) {
  const ProtocolFiles f = writeProtocol(kResumeProtocol);
  auto expectRefused = [&](record::StudyDatabase& db, const char* which) {
    try {
      StudySession again(db, f.protocol, f.text, sessionOptions("P01"));
      ADD_FAILURE() << which << ": a completed participant was started again";
    } catch (const InputError& e) {
      const std::string message = e.what();
      EXPECT_NE(message.find(f.db), std::string::npos) << which << ": " << message;
      EXPECT_NE(message.find("participant: P01"), std::string::npos) << which << ": " << message;
    }
    // nothing new recorded
    EXPECT_EQ(db.sessions("P01").size(), 1u) << which;
    EXPECT_EQ(db.participants().size(), 1u) << which;
  };
  record::StudyDatabase db(f.db);
  {
    StudySession session(db, f.protocol, f.text, sessionOptions("P01"));
    walk(session, db);
    ASSERT_EQ(db.session(session.sessionId()).state, record::SessionState::kCompleted);
  }
  expectRefused(db, "the same database");
  record::StudyDatabase reopened(f.db);
  expectRefused(reopened, "the database reopened");
  // a malformed id is refused as such
  EXPECT_THROW(StudySession(reopened, f.protocol, f.text, sessionOptions(" P02")), std::invalid_argument);
}

TEST(StudySessionTest, AnAbortedSessionIsStoredAbortedAndEnded) {
  const ProtocolFiles f = writeProtocol(kResumeProtocol);
  record::StudyDatabase db(f.db);
  std::int64_t id = 0;
  {
    StudySession session(db, f.protocol, f.text, sessionOptions("P01"));
    id = session.sessionId();
    session.next();
    session.next();
    EXPECT_FALSE(session.finished());
    session.abort();
    EXPECT_TRUE(session.finished());
    EXPECT_EQ(session.step().kind, SessionStepKind::kFinished);
    EXPECT_EQ(session.stepIndex(), session.stepCount() - 1);
    const record::Session stored = db.session(id);
    EXPECT_EQ(stored.state, record::SessionState::kAborted);
    EXPECT_FALSE(stored.ended_utc.empty());
    // aborting again, or moving on, changes nothing
    session.abort();
    session.next();
    EXPECT_EQ(db.session(id).state, record::SessionState::kAborted);
  }
  // an aborted participant is not resumed
  EXPECT_THROW(StudySession(db, f.protocol, f.text, sessionOptions("P01")), InputError);
}

TEST(StudySessionTest, ResumingWithAnotherOrderRowIsRefused) {
  const ProtocolFiles f = writeProtocol(kResumeProtocol);
  ASSERT_NE(conditionOrder(f.protocol.parts[0], 0)[0], conditionOrder(f.protocol.parts[0], 1)[0]);
  runAndCrash(f, 0);
  {
    record::StudyDatabase db(f.db);
    try {
      StudySession session(db, f.protocol, f.text, sessionOptions("P01", 1));
      ADD_FAILURE() << "resumed with another order row";
    } catch (const InputError& e) {
      const std::string message = e.what();
      EXPECT_NE(message.find("order row"), std::string::npos) << message;
      EXPECT_NE(message.find("P01"), std::string::npos) << message;
      EXPECT_NE(message.find(f.db), std::string::npos) << message;
    }
  }
  // with the row it started with (in another run of the program) it resumes
  record::StudyDatabase db(f.db);
  StudySession session(db, f.protocol, f.text, sessionOptions("P01", 0));
  EXPECT_TRUE(session.resumed());
  EXPECT_EQ(session.orderRow(), 0);
}

// A resume refused for its order row leaves the session interrupted: the experimenter can try
// again with the right row without restarting the program (the session is set running only
// once the record agrees with the plan).
TEST(StudySessionTest, AResumeRefusedForItsOrderRowCanBeRetriedThroughTheSameDatabase) {
  const ProtocolFiles f = writeProtocol(kResumeProtocol);
  runAndCrash(f, 0);
  record::StudyDatabase db(f.db);
  EXPECT_THROW(StudySession(db, f.protocol, f.text, sessionOptions("P01", 1)), InputError);
  try {
    StudySession session(db, f.protocol, f.text, sessionOptions("P01", 0));
    EXPECT_TRUE(session.resumed());
  } catch (const InputError& e) {
    ADD_FAILURE() << "the retry with the right order row was refused: " << e.what();
  }
}

TEST(StudySessionTest, AResumeWithNothingKeptAcceptsAnyOrderRow) {
  // the crash before any trial was finished: no recorded condition to contradict the row
  const ProtocolFiles f = writeProtocol(kResumeProtocol);
  std::int64_t session_id = 0;
  {
    record::StudyDatabase db(f.db);
    StudySession session(db, f.protocol, f.text, sessionOptions("P01", 0));
    session_id = session.sessionId();
    session.next();
  }
  record::StudyDatabase db(f.db);
  StudySession session(db, f.protocol, f.text, sessionOptions("P01", 1));
  EXPECT_TRUE(session.resumed());
  EXPECT_EQ(session.sessionId(), session_id);
  EXPECT_EQ(session.orderRow(), 1);
  // everything is done again: instructions, practice, trials, questionnaires
  EXPECT_EQ(session.stepCount(), 2 + 2 * 3 + 1);
  session.abort();
}

}  // namespace
}  // namespace glissade::study
