// The record side of a trial, fed the ticks of a simulation run here: a sample per tick (or per
// decimated tick), the clock's start, target times and measures as the meter and the
// simulation give them, the timeout, events, the Stroop task, and a trial stopped for a
// repetition.
#include "study/trial_recorder.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <iomanip>
#include <memory>
#include <sstream>
#include <string>
#include <vector>

#include "app/study/quick_trial_scene.h"
#include "app/test_files.h"
#include "glissade/kinematics/kinematics.h"

namespace glissade::study {
namespace {

using testing::writeFile;



// The quick-trial scene (quick_trial_scene.h).

// Part 0 without a secondary task, part 1 with the Stroop task (two colours: the ink is always
// the other one).
const std::string kProtocol = R"(name: recorder-test
instructions: Welcome.
parts:
  - name: reach
    task: {scene: reach.yaml}
    conditions:
      - {name: sliding, mode: tr-tr}
      - {name: stopping, mode: stop}
    order: {kind: latin_square}
  - name: divided
    task: {scene: reach.yaml}
    conditions:
      - {name: sliding, mode: tr-tr}
    order: {kind: latin_square}
    secondary_task:
      kind: stroop
      interval_s: 0.2
      colours: [red, green]
      penalties: {omission: 2, wrong_colour: 1, collision: 3}
)";

// A protocol, a database with a participant and a running session, in this test's directory.
class TrialRecorderTest : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = glissade::testing::testDirectory("trial_recorder_");
    testing::writeQuickTrialScene(dir_ + "/reach.yaml");
    writeFile(dir_ + "/protocol.yaml", kProtocol);
    protocol_ = loadProtocol(dir_ + "/protocol.yaml");
    db_ = std::make_unique<record::StudyDatabase>(dir_ + "/study.db");
    db_->addParticipant("P01");
    session_ = db_->startSession({"P01", protocol_.name, "hash", kProtocol});
  }

  // The plan of trial `ordinal` of `condition` in `part`.
  StudyTrialPlan plan(int part, int condition, int ordinal) const {
    StudyTrialPlan p;
    p.start = {session_, part, protocol_.parts[part].conditions[condition].name, "", false, 0,
               ordinal, 0.0};
    p.timeout = 30.0;
    return p;
  }

  // A recorder and the simulation of its setup, for condition `condition` of `part`.
  struct Run {
    TrialSetup setup;
    nlohmann::json setup_json;
    std::unique_ptr<TrialRecorder> recorder;
    std::unique_ptr<Simulation> sim;
    std::vector<SimulationStep> steps;  // the ticks recorded

    // One tick with `v`, recorded; `wall` is the recorder's wall clock [s].
    const SimulationStep& tick(const VectorT& v, double wall) {
      steps.push_back(sim->step(v));
      recorder->record(steps.back(), wall);
      return steps.back();
    }
    VectorT zero() const { return VectorT::Zero(sim->scene().robot.task_dim()); }
    // The command of a proportional pursuit of the current target (zero once all are reached).
    VectorT pursuit() const {
      const SimulationStep& last = sim->last();
      VectorT v = zero();
      if (last.target >= static_cast<int>(sim->scene().task.size())) return v;
      Eigen::Vector3d e = sim->scene().task[last.target].p_W - last.X_W_E.translation();
      e *= 5.0;
      if (e.norm() > 0.1) e *= 0.1 / e.norm();
      v.head<3>() = e;
      return v;
    }
    // Ticks until the recorder is done: `idle` ticks of no command, then the pursuit; the wall
    // clock advances 10 ms a tick.
    void drive(int idle = 0) {
      while (!recorder->done()) {
        const double wall = 0.01 * static_cast<double>(steps.size());
        tick(static_cast<int>(steps.size()) < idle ? zero() : pursuit(), wall);
      }
    }
  };

  Run start(int part, int condition, const StudyTrialPlan& p) {
    Run run;
    const StudyPart& pt = protocol_.parts[part];
    const StudyCondition& c = pt.conditions[condition];
    run.setup_json = setupToJson(pt, c, Dynamics::kKinematic);
    run.setup = trialSetup(pt, c, Dynamics::kKinematic);
    run.recorder = std::make_unique<TrialRecorder>(*db_, run.setup_json, run.setup, p);
    run.sim = std::make_unique<Simulation>(run.setup.scene, run.setup.options);
    return run;
  }

  std::vector<record::Event> eventsOfKind(std::int64_t trial, const std::string& kind) {
    std::vector<record::Event> out;
    for (const record::Event& e : db_->events(trial)) {
      if (e.kind == kind) out.push_back(e);
    }
    return out;
  }

  std::string dir_;
  StudyProtocol protocol_;
  std::unique_ptr<record::StudyDatabase> db_;
  std::int64_t session_ = 0;
};

TEST_F(TrialRecorderTest, ATrialIsRecordedTickByTickWithItsMeasures) {
  StudyTrialPlan p = plan(0, 0, 0);
  p.start.mode = "not-a-mode";  // the recorder records the setup's mode
  Run run = start(0, 0, p);
  const std::int64_t id = run.recorder->id();
  ASSERT_GT(id, 0);
  EXPECT_EQ(db_->trial(id).state, record::TrialState::kRunning);
  EXPECT_EQ(db_->trial(id).start.mode, "tr-tr");
  EXPECT_EQ(db_->trial(id).start.condition, "sliding");
  EXPECT_EQ(run.recorder->targets().size(), 2u);
  // the setup event, at once
  const std::vector<record::Event> setup = db_->events(id);
  ASSERT_EQ(setup.size(), 1u);
  EXPECT_EQ(setup[0].kind, "setup");
  EXPECT_EQ(setup[0].t, 0.0);
  EXPECT_EQ(nlohmann::json::parse(setup[0].detail), run.setup_json);

  const int idle = 6;
  run.drive(idle);
  const std::vector<SimulationStep>& steps = run.steps;
  ASSERT_TRUE(run.recorder->measures().completed);
  ASSERT_TRUE(run.sim->completed());
  const long n = static_cast<long>(steps.size());
  ASSERT_GT(n, idle + 10);
  EXPECT_EQ(run.recorder->ticks(), n);
  EXPECT_EQ(run.recorder->time(), steps.back().t);

  // the clock started with the tick that carried the first command, the one after the idle
  // ones: the event at that tick's time, the clock from the tick's beginning (the end of the
  // last idle tick)
  const std::vector<record::Event> clock = eventsOfKind(id, "clock_started");
  ASSERT_EQ(clock.size(), 1u);
  EXPECT_EQ(clock[0].t, steps[idle].t);
  const double t_start = steps[idle - 1].t;
  EXPECT_NEAR(run.recorder->measures().t_start, t_start, 1e-12);
  EXPECT_NEAR(steps[idle].t - t_start, run.sim->period(), 1e-12);
  // each target's time, from the clock's start, as the meter and the simulation have it
  const std::vector<record::TargetTime> targets = db_->targetTimes(id);
  ASSERT_EQ(targets.size(), 2u);
  ASSERT_EQ(run.recorder->measures().target_times.size(), 2u);
  ASSERT_EQ(run.sim->targetTimes().size(), 2u);
  for (int k = 0; k < 2; ++k) {
    EXPECT_EQ(targets[k].target, k);
    EXPECT_EQ(targets[k].name, run.setup.scene.task[k].name);
    EXPECT_EQ(targets[k].time, run.recorder->measures().target_times[k]);
    EXPECT_NEAR(targets[k].time, run.sim->targetTimes()[k] - t_start, 1e-9);
  }
  EXPECT_LT(targets[0].time, targets[1].time);

  // finishing: the last samples, the measures, completed
  EXPECT_FALSE(run.recorder->finished());
  EXPECT_EQ(run.recorder->finish(), id);
  EXPECT_TRUE(run.recorder->finished());
  EXPECT_EQ(db_->sampleCount(id), n);
  const std::vector<record::Sample> samples = db_->samples(id);
  ASSERT_EQ(static_cast<long>(samples.size()), n);
  for (long k = 0; k < n; ++k) {
    ASSERT_EQ(samples[k].tick, k);
    EXPECT_EQ(samples[k].t, steps[k].t) << "tick " << k;
    EXPECT_EQ(samples[k].dof, 3);
    EXPECT_EQ(samples[k].task_dim, 3);
    EXPECT_EQ(samples[k].q[1], steps[k].q[1]) << "tick " << k;
    EXPECT_EQ(samples[k].V_WE_user[0], steps[k].v_user[0]) << "tick " << k;
    EXPECT_EQ(samples[k].p_WE[2], steps[k].X_W_E.translation().z()) << "tick " << k;
    EXPECT_EQ(samples[k].mode, "tr-tr");
  }
  const record::Trial t = db_->trial(id);
  EXPECT_EQ(t.state, record::TrialState::kCompleted);
  EXPECT_TRUE(t.reason.empty()) << t.reason;
  ASSERT_TRUE(t.ended_sim.has_value());
  EXPECT_EQ(*t.ended_sim, steps.back().t);
  ASSERT_TRUE(t.metrics.has_value());
  ASSERT_TRUE(t.metrics->completion_time.has_value());
  EXPECT_EQ(*t.metrics->completion_time, run.recorder->measures().completion_time);
  EXPECT_NEAR(*t.metrics->completion_time, run.sim->completionTime() - t_start, 1e-9);
  EXPECT_NEAR(*t.metrics->completion_time, targets[1].time, 1e-12);
  EXPECT_EQ(t.metrics->contacts, 0);
  EXPECT_EQ(t.metrics->path_length, run.recorder->measures().path_length);
  EXPECT_GT(t.metrics->path_length, 0.03);  // at least the way to the first target's sphere
  EXPECT_FALSE(t.metrics->stroop_score.has_value());
  // finishing again changes nothing
  EXPECT_EQ(run.recorder->finish("again"), id);
  EXPECT_EQ(db_->trial(id).state, record::TrialState::kCompleted);
  EXPECT_TRUE(db_->trial(id).reason.empty());
}

TEST_F(TrialRecorderTest, DecimationKeepsEveryThirdTick) {
  StudyTrialPlan p = plan(0, 0, 0);
  p.sample_decimation = 3;
  Run run = start(0, 0, p);
  run.drive(4);
  const long n = static_cast<long>(run.steps.size());
  ASSERT_GT(n, 10);
  EXPECT_EQ(run.recorder->ticks(), n);
  const std::int64_t id = run.recorder->finish();
  EXPECT_EQ(db_->sampleCount(id), (n + 2) / 3);
  const std::vector<record::Sample> samples = db_->samples(id);
  ASSERT_EQ(static_cast<long>(samples.size()), (n + 2) / 3);
  for (std::size_t k = 0; k < samples.size(); ++k) {
    EXPECT_EQ(samples[k].tick, static_cast<std::int64_t>(3 * k));
    EXPECT_EQ(samples[k].t, run.steps[3 * k].t);
  }
  // the measures see every tick all the same
  EXPECT_EQ(db_->trial(id).state, record::TrialState::kCompleted);
  EXPECT_EQ(eventsOfKind(id, "clock_started").at(0).t, run.steps[4].t);
}

TEST_F(TrialRecorderTest, ATrialPastItsTimeoutIsAborted) {
  StudyTrialPlan p = plan(0, 1, 0);
  p.timeout = 0.25;
  Run run = start(0, 1, p);
  EXPECT_FALSE(run.recorder->done());
  run.drive(1000000);  // no command at all
  const long n = static_cast<long>(run.steps.size());
  ASSERT_GE(n, 2);
  EXPECT_GE(run.recorder->time(), 0.25);
  EXPECT_LT(run.steps[n - 2].t, 0.25);  // done at the first tick past the timeout
  EXPECT_FALSE(run.recorder->measures().started);
  const std::int64_t id = run.recorder->finish();
  const record::Trial t = db_->trial(id);
  EXPECT_EQ(t.state, record::TrialState::kAborted);
  EXPECT_NE(t.reason.find("timeout"), std::string::npos) << t.reason;
  EXPECT_NE(t.reason.find("0.25"), std::string::npos) << t.reason;
  ASSERT_TRUE(t.metrics.has_value());
  EXPECT_FALSE(t.metrics->completion_time.has_value());
  EXPECT_EQ(*t.ended_sim, run.steps.back().t);
  EXPECT_EQ(db_->sampleCount(id), n);
  EXPECT_TRUE(eventsOfKind(id, "clock_started").empty());
  EXPECT_TRUE(db_->targetTimes(id).empty());
}

TEST_F(TrialRecorderTest, ATrialStoppedEarlyIsAbortedWithTheReasonGiven) {
  Run run = start(0, 0, plan(0, 0, 0));
  for (int k = 0; k < 10; ++k) run.tick(run.pursuit(), 0.0);
  EXPECT_FALSE(run.recorder->done());
  const std::int64_t id = run.recorder->finish("stopped by the experimenter");
  const record::Trial t = db_->trial(id);
  EXPECT_EQ(t.state, record::TrialState::kAborted);
  EXPECT_EQ(t.reason, "stopped by the experimenter");
  EXPECT_EQ(*t.ended_sim, run.steps.back().t);
  EXPECT_EQ(db_->sampleCount(id), 10);
}

TEST_F(TrialRecorderTest, EventsTakeTheLastTicksTimeAndNoStroopMeansNoAnswers) {
  Run run = start(0, 0, plan(0, 0, 0));
  for (int k = 0; k < 7; ++k) run.tick(run.pursuit(), 0.0);
  const std::int64_t id = run.recorder->id();
  run.recorder->addEvent("pause", R"({"by": "experimenter"})");
  run.recorder->addEvent("gamepad_detached");
  std::vector<record::Event> events = db_->events(id);
  ASSERT_GE(events.size(), 2u);
  const record::Event& pause = events[events.size() - 2];
  EXPECT_EQ(pause.kind, "pause");
  EXPECT_EQ(pause.t, run.steps[6].t);
  EXPECT_EQ(nlohmann::json::parse(pause.detail), (nlohmann::json{{"by", "experimenter"}}));
  EXPECT_EQ(events.back().kind, "gamepad_detached");
  EXPECT_EQ(events.back().t, run.steps[6].t);
  EXPECT_EQ(nlohmann::json::parse(events.back().detail), nlohmann::json::object());
  // more ticks: the next event is at the new last tick
  run.tick(run.pursuit(), 0.0);
  run.recorder->addEvent("resume");
  EXPECT_EQ(db_->events(id).back().t, run.steps[7].t);
  EXPECT_NE(run.steps[7].t, run.steps[6].t);
  // no Stroop task in this part: answers are ignored and not recorded
  EXPECT_FALSE(run.recorder->stroop().has_value());
  const std::size_t before = db_->events(id).size();
  EXPECT_EQ(run.recorder->stroopAnswer(0), StroopAnswer::kIgnored);
  EXPECT_EQ(run.recorder->stroopAnswer(1), StroopAnswer::kIgnored);
  EXPECT_EQ(db_->events(id).size(), before);
  EXPECT_TRUE(eventsOfKind(id, "stroop_answer").empty());
  run.recorder->finish("done");
}

TEST_F(TrialRecorderTest, TheStroopTaskRunsFromTheClocksStartAndScores) {
  StudyTrialPlan p = plan(1, 0, 0);
  p.stroop = protocol_.parts[1].stroop;
  p.stroop_seed = 11;
  Run run = start(1, 0, p);
  const std::int64_t id = run.recorder->id();
  ASSERT_TRUE(run.recorder->stroop().has_value());
  // no word before the clock starts
  for (int k = 0; k < 3; ++k) run.tick(run.zero(), 0.0);
  EXPECT_FALSE(run.recorder->stroop()->current().has_value());
  EXPECT_EQ(run.recorder->stroopAnswer(0), StroopAnswer::kIgnored);
  EXPECT_TRUE(eventsOfKind(id, "stroop_answer").empty());
  // the first command starts the clock and shows the first word
  run.tick(run.pursuit(), 0.0);
  std::vector<record::Event> words = eventsOfKind(id, "stroop_word");
  ASSERT_EQ(words.size(), 1u);
  EXPECT_EQ(words[0].t, run.steps[3].t);
  ASSERT_TRUE(run.recorder->stroop()->current().has_value());
  const StroopWord word = *run.recorder->stroop()->current();
  const std::vector<std::string>& colours = protocol_.parts[1].stroop->colours;
  const nlohmann::json shown = nlohmann::json::parse(words[0].detail);
  EXPECT_EQ(shown.at("number"), 0);
  EXPECT_EQ(shown.at("word"), colours[word.word]);
  EXPECT_EQ(shown.at("ink"), colours[word.ink]);
  EXPECT_NE(shown.at("word"), shown.at("ink"));
  // the ink named: correct, recorded; a second answer to the same word is ignored
  EXPECT_EQ(run.recorder->stroopAnswer(word.ink), StroopAnswer::kCorrect);
  EXPECT_EQ(run.recorder->stroopAnswer(word.word), StroopAnswer::kIgnored);
  const std::vector<record::Event> answers = eventsOfKind(id, "stroop_answer");
  ASSERT_EQ(answers.size(), 1u);
  EXPECT_EQ(answers[0].t, run.steps[3].t);
  const nlohmann::json answer = nlohmann::json::parse(answers[0].detail);
  EXPECT_EQ(answer.at("colour"), colours[word.ink]);
  EXPECT_EQ(answer.at("correct"), true);
  // the rest of the trial unanswered: every later word an omission
  run.drive();
  ASSERT_TRUE(run.recorder->measures().completed);
  run.recorder->finish();
  words = eventsOfKind(id, "stroop_word");
  ASSERT_GE(words.size(), 2u);  // about 0.8 s at one word per 0.2 s
  for (std::size_t k = 1; k < words.size(); ++k) {
    EXPECT_EQ(nlohmann::json::parse(words[k].detail).at("number"), static_cast<int>(k));
    EXPECT_GE(words[k].t - words[k - 1].t, 0.2 - 0.01 - 1e-9);
  }
  const int omitted = static_cast<int>(words.size()) - 1;
  const record::Trial t = db_->trial(id);
  ASSERT_TRUE(t.metrics.has_value());
  ASSERT_TRUE(t.metrics->stroop_score.has_value());
  EXPECT_EQ(*t.metrics->stroop_score, 2.0 * omitted);  // omission penalty 2, no contact
  EXPECT_EQ(run.recorder->stroop()->tally().shown, static_cast<int>(words.size()));
  // after the end, answers are ignored
  EXPECT_EQ(run.recorder->stroopAnswer(0), StroopAnswer::kIgnored);
  EXPECT_EQ(eventsOfKind(id, "stroop_answer").size(), 1u);
}

TEST_F(TrialRecorderTest, AStopForARepeatCommitsAndLeavesTheRowToItsRepetition) {
  Run first = start(0, 0, plan(0, 0, 4));
  // the wall clock stands still: the first sample is committed at once, the others wait
  for (int k = 0; k < 20; ++k) first.tick(first.pursuit(), 0.0);
  const std::int64_t id = first.recorder->id();
  ASSERT_LT(db_->sampleCount(id), 20);
  EXPECT_EQ(first.recorder->stopForRepeat(), id);
  EXPECT_TRUE(first.recorder->finished());
  EXPECT_EQ(db_->sampleCount(id), 20);
  EXPECT_EQ(db_->trial(id).state, record::TrialState::kRunning);
  // a finish after the stop does not end the row either
  EXPECT_EQ(first.recorder->finish("late"), id);
  EXPECT_EQ(db_->trial(id).state, record::TrialState::kRunning);
  EXPECT_EQ(first.recorder->stroopAnswer(0), StroopAnswer::kIgnored);

  StudyTrialPlan p = plan(0, 0, 4);
  p.repeats = id;
  p.repeat_reason = "gamepad detached";
  Run second = start(0, 0, p);
  const std::int64_t repetition = second.recorder->id();
  EXPECT_NE(repetition, id);
  const record::Trial old = db_->trial(id);
  EXPECT_EQ(old.state, record::TrialState::kRepeated);
  EXPECT_EQ(old.reason, "gamepad detached");
  ASSERT_TRUE(old.ended_sim.has_value());
  EXPECT_EQ(*old.ended_sim, first.steps.back().t);
  const record::Trial now = db_->trial(repetition);
  EXPECT_EQ(now.state, record::TrialState::kRunning);
  EXPECT_EQ(now.replaces_trial_id, id);
  EXPECT_EQ(now.start.ordinal, 4);
  EXPECT_EQ(now.start.condition, "sliding");
  EXPECT_EQ(now.start.mode, "tr-tr");
  EXPECT_EQ(eventsOfKind(repetition, "setup").size(), 1u);
  // the repetition runs and finishes as any trial
  second.drive();
  second.recorder->finish();
  EXPECT_EQ(db_->trial(repetition).state, record::TrialState::kCompleted);
  EXPECT_EQ(db_->sampleCount(repetition), static_cast<std::int64_t>(second.steps.size()));
  EXPECT_EQ(db_->sampleCount(id), 20);
  const std::vector<record::Trial> trials = db_->trials(session_);
  ASSERT_EQ(trials.size(), 2u);
  EXPECT_EQ(trials[0].id, id);
  EXPECT_EQ(trials[1].id, repetition);
}

}  // namespace
}  // namespace glissade::study
