// The study database: its schema, a session read back exactly, the batches of the sample
// writer under an injected clock, a writer process killed with SIGKILL, the resume of the
// session it left, and the files it cannot write.
#include "record/study_database.h"

#include <fcntl.h>
#include <grp.h>
#include <gtest/gtest.h>
#include <signal.h>
#include <sqlite3.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

#include <atomic>
#include <chrono>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <functional>
#include <limits>
#include <new>
#include <random>
#include <set>
#include <string>
#include <vector>

#include "app/test_files.h"
#include "record/sample_writer.h"

// every allocation of this program is counted, for the test that adding and committing
// samples allocates nothing
#include "allocation_counter.h"

namespace glissade::record {
namespace {

// 2024-05-01T09:30:00.250Z [s since 1970]
constexpr double kStudyStart = 1714555800.25;

// A wall clock that starts at kStudyStart and advances one second per reading.
StudyDatabaseOptions steppingClock() {
  StudyDatabaseOptions options;
  auto t = std::make_shared<double>(kStudyStart - 1.0);
  options.wall_clock = [t] { return *t += 1.0; };
  return options;
}

std::string databasePath(const std::string& name = "study.db") {
  return glissade::testing::testDirectory("record_") + "/" + name;
}

// The sample of `tick` as a writer that runs at 1 kHz would record it: a pure function of the
// tick, so that a parent can check what its killed child wrote.
Sample sampleAt(std::int64_t tick, int dof = 6, int task_dim = 6) {
  Sample s;
  s.tick = tick;
  s.t = static_cast<double>(tick) * 0.001;
  s.dof = dof;
  for (int i = 0; i < dof; ++i) s.q[i] = std::sin(s.t + i);
  s.task_dim = task_dim;
  for (int i = 0; i < task_dim; ++i) {
    s.V_WE_user[i] = std::cos(s.t * (i + 1));
    s.V_WE_executed[i] = 0.5 * std::cos(s.t * (i + 1)) + 1e-17 * i;
  }
  s.p_WE = {0.4 + 0.1 * std::sin(s.t), -0.2, 0.3 + tick * 1e-6};
  s.min_clearance = 0.25 - tick * 1e-5;
  s.status = tick % 3 == 0 ? "sliding" : "free";
  s.mode = "trtr";
  return s;
}

// A sample of seeded random doubles over their whole range of digits.
Sample randomSample(std::int64_t tick, std::mt19937_64& rng, int dof, int task_dim) {
  std::uniform_real_distribution<double> value(-3.0, 3.0);
  Sample s;
  s.tick = tick;
  s.t = tick / 500.0;
  s.dof = dof;
  for (int i = 0; i < dof; ++i) s.q[i] = value(rng);
  s.task_dim = task_dim;
  for (int i = 0; i < task_dim; ++i) {
    s.V_WE_user[i] = value(rng);
    s.V_WE_executed[i] = value(rng) * 1e-9;
  }
  for (double& x : s.p_WE) x = value(rng);
  s.min_clearance = value(rng);
  s.status = tick % 2 == 0 ? "free" : "invalid_command";
  s.mode = "vsd";
  return s;
}

void expectSameSample(const Sample& expected, const Sample& actual) {
  SCOPED_TRACE("tick " + std::to_string(expected.tick));
  EXPECT_EQ(expected.tick, actual.tick);
  EXPECT_EQ(expected.t, actual.t);
  ASSERT_EQ(expected.dof, actual.dof);
  for (int i = 0; i < expected.dof; ++i) EXPECT_EQ(expected.q[i], actual.q[i]);
  ASSERT_EQ(expected.task_dim, actual.task_dim);
  for (int i = 0; i < expected.task_dim; ++i) {
    EXPECT_EQ(expected.V_WE_user[i], actual.V_WE_user[i]);
    EXPECT_EQ(expected.V_WE_executed[i], actual.V_WE_executed[i]);
  }
  EXPECT_EQ(expected.p_WE, actual.p_WE);
  EXPECT_EQ(expected.min_clearance, actual.min_clearance);
  EXPECT_EQ(expected.status, actual.status);
  EXPECT_EQ(expected.mode, actual.mode);
}

// A participant with a running session and trial, and the trial's id.
struct RunningTrial {
  std::int64_t session_id = 0;
  std::int64_t trial_id = 0;
};

RunningTrial startRunningTrial(StudyDatabase& db, const std::string& participant, int ordinal = 0) {
  db.addParticipant(participant);
  RunningTrial r;
  r.session_id = db.startSession({participant, "ch3-within", "abc123", "parts: []\n"});
  r.trial_id = db.startTrial({r.session_id, 0, "shared-control", "trtr", false, 0, ordinal, 0.0});
  return r;
}

// The rows of a query through a connection of the test's own: a check that does not go
// through the code under test.
std::vector<std::string> column(const std::string& path, const std::string& sql) {
  sqlite3* db = nullptr;
  EXPECT_EQ(sqlite3_open_v2(path.c_str(), &db, SQLITE_OPEN_READONLY, nullptr), SQLITE_OK);
  sqlite3_stmt* q = nullptr;
  EXPECT_EQ(sqlite3_prepare_v2(db, sql.c_str(), -1, &q, nullptr), SQLITE_OK) << sqlite3_errmsg(db);
  std::vector<std::string> values;
  while (sqlite3_step(q) == SQLITE_ROW) {
    const unsigned char* text = sqlite3_column_text(q, 0);
    values.push_back(text != nullptr ? reinterpret_cast<const char*>(text) : "NULL");
  }
  sqlite3_finalize(q);
  sqlite3_close(db);
  return values;
}

TEST(StudyDatabase, CreatesTheSchemaInWalModeWithForeignKeys) {
  const std::string path = databasePath();
  StudyDatabase db(path);

  EXPECT_EQ(column(path, "SELECT name FROM sqlite_schema WHERE type = 'table' ORDER BY name"),
            (std::vector<std::string>{"answers", "events", "participants", "samples", "sessions",
                                      "target_times", "trials"}));
  EXPECT_EQ(column(path, "PRAGMA user_version"), std::vector<std::string>{"1"});
  EXPECT_EQ(column(path, "PRAGMA application_id"),
            std::vector<std::string>{std::to_string(kApplicationId)});
  // WAL is a property of the file, seen by every connection; the rest are the writer's own
  EXPECT_EQ(column(path, "PRAGMA journal_mode"), std::vector<std::string>{"wal"});
  EXPECT_EQ(db.pragma("journal_mode"), "wal");
  EXPECT_EQ(db.pragma("synchronous"), "1");  // NORMAL
  EXPECT_EQ(db.pragma("foreign_keys"), "1");
  EXPECT_EQ(column(path, "SELECT \"table\" FROM pragma_foreign_key_list('samples')"),
            std::vector<std::string>{"trials"});
  EXPECT_EQ(column(path, "SELECT \"table\" FROM pragma_foreign_key_list('trials') ORDER BY 1"),
            (std::vector<std::string>{"sessions", "trials"}));
  EXPECT_THROW(db.pragma("integrity_check; DROP TABLE samples"), std::invalid_argument);

  // opening it again finds the schema and leaves it as it is
  StudyDatabase again(path);
  EXPECT_EQ(again.pragma("integrity_check"), "ok");
}

TEST(StudyDatabase, RefusesFilesThatAreNotStudyDatabases) {
  const std::string dir = glissade::testing::testDirectory("record_");
  const std::string other = dir + "/other.db";
  sqlite3* raw = nullptr;
  ASSERT_EQ(sqlite3_open(other.c_str(), &raw), SQLITE_OK);
  ASSERT_EQ(sqlite3_exec(raw, "CREATE TABLE x (y)", nullptr, nullptr, nullptr), SQLITE_OK);
  sqlite3_close(raw);
  try {
    StudyDatabase db(other);
    FAIL() << "opened " << other;
  } catch (const RecordError& e) {
    EXPECT_NE(std::string(e.what()).find(other), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("not a glissade study database"), std::string::npos)
        << e.what();
  }

  const std::string text = dir + "/notes.txt";
  { std::ofstream(text) << "participant P01 was left-handed, not a database at all\n"; }
  try {
    StudyDatabase db(text);
    FAIL() << "opened " << text;
  } catch (const RecordError& e) {
    EXPECT_EQ(e.code() & 0xff, SQLITE_NOTADB) << e.what();
    EXPECT_EQ(e.path(), text);
  }
}

TEST(StudyDatabase, ReadsASessionBackExactly) {
  const std::string path = databasePath();
  StudyDatabase db(path, steppingClock());
  std::mt19937_64 rng(42);

  db.addParticipant("P01", "left-handed");
  const std::int64_t session_id =
      db.startSession({"P01", "ch3-within", "9f86d081", "name: ch3-within\nparts:\n  - x\n"});

  // a practice trial, completed, with targets, events and samples of a 6-joint arm
  const std::int64_t practice =
      db.startTrial({session_id, 0, "manual", "off", true, 0, 0, 0.0});
  db.addTargetTime(practice, {0, "shelf", 3.25});
  db.addTargetTime(practice, {1, "bin", 7.5});
  db.addEvent(practice, {1.5, "contact", R"({"obstacle": "table", "link": 4})"});
  db.addEvent(practice, {2.0, "gamepad_detached", ""});
  db.addEvent(practice, {2.5, "stroop_answer", R"({"word": "red", "correct": true})"});
  std::vector<Sample> practice_samples;
  {
    SampleWriter writer(db, practice);
    for (int tick = 0; tick < 700; ++tick) {
      practice_samples.push_back(randomSample(tick, rng, 6, 6));
      writer.add(practice_samples.back());
      writer.flushIfDue(tick * 0.002);
    }
    writer.flush();
  }
  TrialMetrics practice_metrics{7.5, 2, 14, 0.375, 1.25, 0.875};
  db.finishTrial(practice, TrialState::kCompleted, 7.5, practice_metrics);

  // a trial of a 3-joint arm with a 3-D task, aborted, without completion time or Stroop score
  const std::int64_t aborted =
      db.startTrial({session_id, 1, "shared-control", "trtr", false, 2, 1, 10.0});
  std::vector<Sample> aborted_samples;
  {
    SampleWriter writer(db, aborted);
    for (int tick = 0; tick < 50; ++tick) {
      aborted_samples.push_back(randomSample(tick, rng, 3, 3));
      writer.add(aborted_samples.back());
    }
  }  // the destructor commits what is left
  const std::string reason = "participant said: \"stop, please\"\nand left";
  TrialMetrics aborted_metrics;
  aborted_metrics.contacts = 5;
  aborted_metrics.activations = 3;
  aborted_metrics.stuck_time = 1.0 / 3.0;
  aborted_metrics.path_length = 0.1;
  db.finishTrial(aborted, TrialState::kAborted, 12.125, aborted_metrics, reason);

  // answers, one of them given twice: the second counts
  db.recordAnswer({session_id, 1, "shared-control", "tlx.effort", 12, ""});
  db.recordAnswer({session_id, 1, "shared-control", "tlx.frustration", 3, ""});
  db.recordAnswer({session_id, 1, "shared-control", "tlx.effort", 14, ""});
  db.recordAnswer({session_id, 2, "", "preference", -1, ""});
  db.endSession(session_id, SessionState::kCompleted);

  // read back, in another connection
  StudyDatabase reader(path);
  const auto p = reader.participant("P01");
  ASSERT_TRUE(p);
  EXPECT_EQ(p->note, "left-handed");
  EXPECT_EQ(p->created_utc, "2024-05-01T09:30:00.250Z");
  EXPECT_FALSE(reader.participant("P02"));

  const Session s = reader.session(session_id);
  EXPECT_EQ(s.start.participant_id, "P01");
  EXPECT_EQ(s.start.protocol_name, "ch3-within");
  EXPECT_EQ(s.start.protocol_hash, "9f86d081");
  EXPECT_EQ(s.start.protocol_text, "name: ch3-within\nparts:\n  - x\n");
  EXPECT_EQ(s.started_utc, "2024-05-01T09:30:01.250Z");
  EXPECT_FALSE(s.ended_utc.empty());
  EXPECT_EQ(s.state, SessionState::kCompleted);
  ASSERT_EQ(reader.sessions("P01").size(), 1u);

  const std::vector<Trial> trials = reader.trials(session_id);
  ASSERT_EQ(trials.size(), 2u);
  const Trial& t0 = trials[0];
  EXPECT_EQ(t0.id, practice);
  EXPECT_EQ(t0.start.part, 0);
  EXPECT_EQ(t0.start.condition, "manual");
  EXPECT_EQ(t0.start.mode, "off");
  EXPECT_TRUE(t0.start.practice);
  EXPECT_EQ(t0.state, TrialState::kCompleted);
  EXPECT_EQ(t0.ended_sim, 7.5);
  ASSERT_TRUE(t0.metrics);
  EXPECT_EQ(t0.metrics->completion_time, 7.5);
  EXPECT_EQ(t0.metrics->contacts, 2);
  EXPECT_EQ(t0.metrics->activations, 14);
  EXPECT_EQ(t0.metrics->stuck_time, 0.375);
  EXPECT_EQ(t0.metrics->path_length, 1.25);
  EXPECT_EQ(t0.metrics->stroop_score, 0.875);
  const Trial& t1 = trials[1];
  EXPECT_EQ(t1.start.part, 1);
  EXPECT_EQ(t1.start.repetition, 2);
  EXPECT_EQ(t1.start.ordinal, 1);
  EXPECT_FALSE(t1.start.practice);
  EXPECT_EQ(t1.start.started_sim, 10.0);
  EXPECT_EQ(t1.state, TrialState::kAborted);
  EXPECT_EQ(t1.reason, reason);
  ASSERT_TRUE(t1.metrics);
  EXPECT_FALSE(t1.metrics->completion_time);
  EXPECT_FALSE(t1.metrics->stroop_score);
  EXPECT_EQ(t1.metrics->stuck_time, 1.0 / 3.0);
  EXPECT_EQ(t1.metrics->path_length, 0.1);
  EXPECT_EQ(t1.replaces_trial_id, 0);

  const std::vector<TargetTime> targets = reader.targetTimes(practice);
  ASSERT_EQ(targets.size(), 2u);
  EXPECT_EQ(targets[1].name, "bin");
  EXPECT_EQ(targets[1].time, 7.5);

  const std::vector<Event> events = reader.events(practice);
  ASSERT_EQ(events.size(), 3u);
  EXPECT_EQ(events[0].kind, "contact");
  EXPECT_EQ(events[0].detail, R"({"obstacle": "table", "link": 4})");
  EXPECT_EQ(events[1].detail, "{}");
  EXPECT_EQ(events[2].t, 2.5);

  const std::vector<Answer> answers = reader.answers(session_id);
  ASSERT_EQ(answers.size(), 3u);
  EXPECT_EQ(answers[0].item, "tlx.effort");
  EXPECT_EQ(answers[0].value, 14);
  EXPECT_EQ(answers[1].item, "tlx.frustration");
  EXPECT_EQ(answers[2].condition, "");
  EXPECT_EQ(answers[2].value, -1);

  const std::vector<Sample> read_practice = reader.samples(practice);
  ASSERT_EQ(read_practice.size(), practice_samples.size());
  for (std::size_t i = 0; i < read_practice.size(); ++i) {
    expectSameSample(practice_samples[i], read_practice[i]);
  }
  const std::vector<Sample> read_aborted = reader.samples(aborted);
  ASSERT_EQ(read_aborted.size(), aborted_samples.size());
  for (std::size_t i = 0; i < read_aborted.size(); ++i) {
    expectSameSample(aborted_samples[i], read_aborted[i]);
  }
  // the joints and twist components the arm lacks are NULL
  EXPECT_EQ(column(path, "SELECT count(*) FROM samples WHERE trial_id = " +
                             std::to_string(aborted) + " AND q4 IS NULL AND q8 IS NULL AND "
                             "user_wx IS NULL AND exec_wz IS NULL AND q3 IS NOT NULL"),
            std::vector<std::string>{"50"});
  EXPECT_EQ(reader.pragma("foreign_key_check"), "");
  EXPECT_EQ(reader.pragma("integrity_check"), "ok");
}

TEST(StudyDatabase, RejectsBadArgumentsNamingThem) {
  StudyDatabase db(databasePath());
  const RunningTrial r = startRunningTrial(db, "P01");

  EXPECT_THROW(db.addParticipant("P01"), std::invalid_argument);
  EXPECT_THROW(db.addParticipant(" P02"), std::invalid_argument);
  EXPECT_THROW(db.addParticipant(""), std::invalid_argument);
  EXPECT_THROW(db.startSession({"P99", "x", "", ""}), std::invalid_argument);
  // one running trial per session, one live trial per ordinal
  EXPECT_THROW(db.startTrial({r.session_id, 0, "manual", "off", false, 0, 1, 0.0}),
               std::invalid_argument);
  EXPECT_THROW(db.endSession(r.session_id, SessionState::kCompleted), std::invalid_argument);
  db.finishTrial(r.trial_id, TrialState::kCompleted, 3.0, {});
  EXPECT_THROW(db.finishTrial(r.trial_id, TrialState::kCompleted, 3.0, {}), std::invalid_argument);
  EXPECT_THROW(db.startTrial({r.session_id, 0, "manual", "off", false, 0, 0, 0.0}),
               std::invalid_argument);
  EXPECT_THROW(db.finishTrial(r.trial_id + 100, TrialState::kCompleted, 3.0, {}),
               std::invalid_argument);
  EXPECT_THROW(db.addEvent(r.trial_id, {1.0, "contact", "{not json"}), std::invalid_argument);
  EXPECT_THROW(db.addEvent(r.trial_id, {1.0, "", "{}"}), std::invalid_argument);
  EXPECT_THROW(db.repeatTrial(r.trial_id, "", 0.0), std::invalid_argument);
  EXPECT_THROW(SampleWriter(db, r.trial_id).flush(), std::invalid_argument);  // not running
  try {
    db.trial(4242);
    FAIL();
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("trial 4242"), std::string::npos) << e.what();
  }
}

TEST(StudyDatabase, RepeatsATrialWithAReason) {
  StudyDatabase db(databasePath());
  const RunningTrial r = startRunningTrial(db, "P01", 3);
  {
    SampleWriter writer(db, r.trial_id);
    for (int tick = 0; tick < 10; ++tick) writer.add(sampleAt(tick));
    writer.flush();
  }
  const std::string reason = "gamepad unplugged, \"by the cat\"";
  const std::int64_t again = db.repeatTrial(r.trial_id, reason, 0.0);

  const Trial old = db.trial(r.trial_id);
  EXPECT_EQ(old.state, TrialState::kRepeated);
  EXPECT_EQ(old.reason, reason);
  EXPECT_EQ(old.ended_sim, 9 * 0.001);  // its last sample
  const Trial repeat = db.trial(again);
  EXPECT_EQ(repeat.state, TrialState::kRunning);
  EXPECT_EQ(repeat.replaces_trial_id, r.trial_id);
  EXPECT_EQ(repeat.start.ordinal, 3);
  EXPECT_EQ(repeat.start.condition, "shared-control");
  EXPECT_EQ(repeat.start.mode, "trtr");
  EXPECT_THROW(db.repeatTrial(r.trial_id, "twice", 0.0), std::invalid_argument);
}

TEST(SampleWriter, CommitsWhenThePeriodIsDueOnAnInjectedClock) {
  const std::string path = databasePath();
  StudyDatabase db(path);
  const RunningTrial r = startRunningTrial(db, "P01");
  StudyDatabase reader(path);  // a second connection sees only what is committed

  // a 1024 Hz tick and a 125 ms period, both exact in binary: a commit every 128 ticks
  SampleWriterOptions options;
  options.commit_period = 0.125;
  SampleWriter writer(db, r.trial_id, options);
  std::int64_t last_commit_tick = -1;
  for (int tick = 0; tick < 2048; ++tick) {
    writer.add(sampleAt(tick));
    const bool committed = writer.flushIfDue(tick / 1024.0);
    // the first call commits at once, then every period
    EXPECT_EQ(committed, tick % 128 == 0) << "tick " << tick;
    if (committed) last_commit_tick = tick;
    ASSERT_EQ(reader.sampleCount(r.trial_id), last_commit_tick + 1) << "tick " << tick;
    EXPECT_EQ(writer.pending(), tick - last_commit_tick);
  }
  EXPECT_EQ(writer.commits(), 16);
  EXPECT_EQ(writer.committedSamples(), 1921);
  writer.flush();
  EXPECT_EQ(reader.sampleCount(r.trial_id), 2048);
}

TEST(SampleWriter, NoSampleWaitsLongerThanTheDefault100ms) {
  const std::string path = databasePath();
  StudyDatabase db(path);
  const RunningTrial r = startRunningTrial(db, "P01");
  StudyDatabase reader(path);

  SampleWriter writer(db, r.trial_id);  // 100 ms
  const double dt = 0.001;              // a 1 kHz control loop
  for (int tick = 0; tick < 3000; ++tick) {
    writer.add(sampleAt(tick));
    const double now = tick * dt;
    writer.flushIfDue(now);
    // every sample added 100 ms ago or earlier is in the file
    const std::int64_t old_enough = static_cast<std::int64_t>(std::floor((now - 0.1) / dt)) + 1;
    ASSERT_GE(reader.sampleCount(r.trial_id), std::max<std::int64_t>(old_enough, 1))
        << "tick " << tick;
    ASSERT_LE(writer.pending(), 101) << "tick " << tick;
  }
  // and the commits are no more frequent than needed: one per 100 ms (a tick more for rounding)
  EXPECT_GE(writer.commits(), 29);
  EXPECT_LE(writer.commits(), 31);
}

TEST(SampleWriter, CommitsAFullBufferAndKeepsOneTickInN) {
  const std::string path = databasePath();
  StudyDatabase db(path);
  const RunningTrial r = startRunningTrial(db, "P01");

  SampleWriterOptions options;
  options.capacity = 10;
  options.decimation = 4;
  SampleWriter writer(db, r.trial_id, options);
  for (int tick = 0; tick < 100; ++tick) writer.add(sampleAt(tick));
  // 25 ticks kept: two full buffers committed, five waiting
  EXPECT_EQ(writer.commits(), 2);
  EXPECT_EQ(writer.pending(), 5);
  EXPECT_EQ(db.sampleCount(r.trial_id), 20);
  writer.flush();
  const std::vector<Sample> kept = db.samples(r.trial_id);
  ASSERT_EQ(kept.size(), 25u);
  for (std::size_t i = 0; i < kept.size(); ++i) expectSameSample(sampleAt(4 * i), kept[i]);
}

TEST(SampleWriter, RecordsANanStateAsMissingAndRefusesANanTime) {
  StudyDatabase db(databasePath());
  const RunningTrial r = startRunningTrial(db, "P01");
  const double nan = std::numeric_limits<double>::quiet_NaN();
  SampleWriter writer(db, r.trial_id);
  Sample broken = sampleAt(0);
  broken.q[1] = nan;
  broken.V_WE_executed[5] = nan;  // the last component: task_dim reads back shorter
  broken.p_WE[1] = nan;
  broken.min_clearance = nan;
  writer.add(broken);
  writer.add(sampleAt(1));
  Sample timeless = sampleAt(2);
  timeless.t = nan;
  EXPECT_THROW(writer.add(timeless), std::invalid_argument);
  writer.flush();

  const std::vector<Sample> samples = db.samples(r.trial_id);
  ASSERT_EQ(samples.size(), 2u);
  const Sample& s = samples[0];
  EXPECT_EQ(s.dof, 6);
  EXPECT_TRUE(std::isnan(s.q[1]));
  EXPECT_EQ(s.q[2], broken.q[2]);
  EXPECT_EQ(s.task_dim, 6);  // the user's twist is whole
  EXPECT_TRUE(std::isnan(s.V_WE_executed[5]));
  EXPECT_TRUE(std::isnan(s.p_WE[1]));
  EXPECT_EQ(s.p_WE[2], broken.p_WE[2]);
  EXPECT_TRUE(std::isnan(s.min_clearance));
  expectSameSample(sampleAt(1), samples[1]);
}

TEST(SampleWriter, AddsAndCommitsWithoutAllocating) {
  StudyDatabase db(databasePath());
  const RunningTrial r = startRunningTrial(db, "P01");
  SampleWriter writer(db, r.trial_id);
  // the first batch sees the names and warms SQLite's statement
  writer.add(sampleAt(0));
  writer.add(sampleAt(1));
  writer.flush();

  std::vector<Sample> samples;
  for (int tick = 2; tick < 1002; ++tick) samples.push_back(sampleAt(tick));
  const long before = glissade::testing::allocations();
  for (const Sample& s : samples) writer.add(s);
  writer.flush();
  EXPECT_EQ(glissade::testing::allocations() - before, 0);
  EXPECT_EQ(db.sampleCount(r.trial_id), 1002);
}

// The parent's end of a child process that writes samples until it is killed.
struct WriterChild {
  pid_t pid = -1;
  int reports = -1;  // read end of the pipe on which the child writes each committed tick

  ~WriterChild() {
    // whatever the test's outcome, no child outlives it
    if (pid > 0) {
      kill(pid, SIGKILL);
      waitpid(pid, nullptr, 0);
    }
    if (reports >= 0) close(reports);
  }
};

// Forks a child that opens `path` and writes samples of `trial_id` at a simulated 1 kHz, with
// flushIfDue(t) after each, reporting the last tick of each commit on a pipe, forever.
void startWriterChild(const std::string& path, std::int64_t trial_id, WriterChild* child) {
  int fds[2];
  ASSERT_EQ(pipe(fds), 0);
  const pid_t pid = fork();
  ASSERT_GE(pid, 0);
  if (pid == 0) {
    close(fds[0]);
    try {
      StudyDatabase db(path);
      SampleWriter writer(db, trial_id);
      for (std::int64_t tick = 0;; ++tick) {
        writer.add(sampleAt(tick));
        if (writer.flushIfDue(tick * 0.001)) {
          if (write(fds[1], &tick, sizeof tick) != sizeof tick) _exit(3);
        }
      }
    } catch (...) {
      _exit(2);
    }
  }
  close(fds[1]);
  child->pid = pid;
  child->reports = fds[0];
}

// Reads one reported tick; false at the end of the pipe.
bool readReport(int fd, std::int64_t* tick) {
  std::size_t got = 0;
  char* bytes = reinterpret_cast<char*>(tick);
  while (got < sizeof *tick) {
    const ssize_t n = read(fd, bytes + got, sizeof *tick - got);
    if (n <= 0) return false;
    got += static_cast<std::size_t>(n);
  }
  return true;
}

TEST(SampleWriter, AProcessKilledWithSigkillLosesNoCommittedBatch) {
  const std::string path = databasePath();
  std::mt19937 rng(42);
  // kill after a few, some and many commits, at a random moment after that: most of the
  // child's time goes to the inserts and commits of its batches, so most kills land in one
  int round = 0;
  for (const int commits_before_kill : {3, 17, 40, 111, 250}) {
    SCOPED_TRACE("killed after " + std::to_string(commits_before_kill) + " commits");
    const std::string participant = "K" + std::to_string(++round);
    RunningTrial r;
    {
      // the parent sets up the trial and closes its connection before forking
      StudyDatabase db(path);
      r = startRunningTrial(db, participant);
    }

    WriterChild child;
    startWriterChild(path, r.trial_id, &child);
    ASSERT_GT(child.pid, 0);
    std::int64_t reported = -1;
    for (int i = 0; i < commits_before_kill; ++i) {
      ASSERT_TRUE(readReport(child.reports, &reported)) << "the writer died by itself";
    }
    // spin a random 0..2 ms so that the kill lands anywhere in an insert or a commit
    const auto until = std::chrono::steady_clock::now() +
                       std::chrono::microseconds(std::uniform_int_distribution<int>(0, 2000)(rng));
    while (std::chrono::steady_clock::now() < until) {
    }
    ASSERT_EQ(kill(child.pid, SIGKILL), 0);
    int status = 0;
    ASSERT_EQ(waitpid(child.pid, &status, 0), child.pid);
    child.pid = -1;
    ASSERT_TRUE(WIFSIGNALED(status) && WTERMSIG(status) == SIGKILL) << "status " << status;
    // the commits it reported before it died
    for (std::int64_t tick = 0; readReport(child.reports, &tick);) reported = tick;

    // the writer left its log behind: opening recovers from it
    EXPECT_TRUE(std::filesystem::exists(path + "-wal"));
    StudyDatabase db(path);
    EXPECT_EQ(db.pragma("integrity_check"), "ok");

    // every reported batch is there, and at most the one batch it had no time to report
    const std::vector<Sample> samples = db.samples(r.trial_id);
    ASSERT_FALSE(samples.empty());
    const std::int64_t last = samples.back().tick;
    EXPECT_GE(last, reported);
    EXPECT_LE(last, reported + 101);
    ASSERT_EQ(static_cast<std::int64_t>(samples.size()), last + 1);  // no gap
    for (const Sample& s : samples) expectSameSample(sampleAt(s.tick), s);

    // reopening finds the session it left running, and marks it and its trial
    const std::optional<ResumePoint> point = db.findInterruptedSession(participant);
    ASSERT_TRUE(point);
    EXPECT_EQ(point->session_id, r.session_id);
    EXPECT_FALSE(point->last_completed);
    ASSERT_TRUE(point->interrupted);
    EXPECT_EQ(point->interrupted->trial_id, r.trial_id);
    EXPECT_EQ(db.session(r.session_id).state, SessionState::kInterrupted);
    const Trial cut = db.trial(r.trial_id);
    EXPECT_EQ(cut.state, TrialState::kInterrupted);
    EXPECT_EQ(cut.ended_sim, last * 0.001);

    // and the study goes on: resumed, the interrupted trial repeated
    db.resumeSession(r.session_id);
    const std::int64_t again = db.repeatTrial(r.trial_id, "interrupted: writer killed", 0.0);
    EXPECT_EQ(db.trial(r.trial_id).state, TrialState::kRepeated);
    EXPECT_EQ(db.trial(again).state, TrialState::kRunning);
    db.finishTrial(again, TrialState::kCompleted, 5.0, {});
    db.endSession(r.session_id, SessionState::kCompleted);
  }
}

TEST(StudyDatabase, FindsTheSessionACrashLeftAndWhereItStopped) {
  const std::string path = databasePath();
  std::int64_t session_id = 0;
  std::int64_t second = 0;
  std::int64_t third = 0;
  {
    StudyDatabase db(path);
    db.addParticipant("P03");
    session_id = db.startSession({"P03", "ch3-within", "", ""});
    const std::int64_t first = db.startTrial({session_id, 0, "manual", "off", true, 0, 0, 0.0});
    db.finishTrial(first, TrialState::kCompleted, 4.0, {});
    second = db.startTrial({session_id, 1, "vsd", "vsd", false, 0, 1, 0.0});
    db.finishTrial(second, TrialState::kCompleted, 4.0, {});
    third = db.startTrial({session_id, 1, "trtr", "trtr", false, 0, 2, 0.0});
    // a session that this object runs is not interrupted
    EXPECT_FALSE(db.findInterruptedSession("P03"));
    EXPECT_EQ(db.session(session_id).state, SessionState::kRunning);
  }  // the program ends without ending the session: a crash, as far as the record knows

  StudyDatabase db(path);
  const std::optional<ResumePoint> point = db.findInterruptedSession("P03");
  ASSERT_TRUE(point);
  EXPECT_EQ(point->session_id, session_id);
  ASSERT_TRUE(point->last_completed);
  EXPECT_EQ(point->last_completed->trial_id, second);
  EXPECT_EQ(point->last_completed->part, 1);
  EXPECT_EQ(point->last_completed->condition, "vsd");
  EXPECT_EQ(point->last_completed->ordinal, 1);
  ASSERT_TRUE(point->interrupted);
  EXPECT_EQ(point->interrupted->trial_id, third);
  EXPECT_EQ(point->interrupted->ordinal, 2);
  EXPECT_EQ(db.trial(third).state, TrialState::kInterrupted);
  EXPECT_FALSE(db.trial(third).ended_sim);  // it had no samples
  // asking again finds the same, already marked; another participant has nothing
  EXPECT_EQ(db.findInterruptedSession("P03")->interrupted->trial_id, third);
  EXPECT_FALSE(db.findInterruptedSession("P04"));
  // an interrupted session takes no trials until resumed
  EXPECT_THROW(db.startTrial({session_id, 1, "trtr", "trtr", false, 0, 2, 0.0}),
               std::invalid_argument);
  db.resumeSession(session_id);
  // the interrupted trial still holds its ordinal: it is repeated, not started afresh
  EXPECT_THROW(db.startTrial({session_id, 1, "trtr", "trtr", false, 0, 2, 0.0}),
               std::invalid_argument);
  db.repeatTrial(third, "interrupted", 0.0);
  EXPECT_FALSE(db.findInterruptedSession("P03"));
}

// What a child process saw: the RecordError it caught (or "no error").
struct ChildOutcome {
  int exit_code = -1;
  std::string text;
};

// Runs `body` in a forked child process (as user nobody with `unprivileged` when this one is
// root, since root writes read-only files and directories regardless); returns the RecordError
// it caught, or "no error".
ChildOutcome runInChild(const std::function<void()>& body, bool unprivileged = false) {
  int fds[2];
  if (pipe(fds) != 0) return {};
  const pid_t pid = fork();
  if (pid == 0) {
    close(fds[0]);
    std::string text = "no error";
    const bool drop = unprivileged && geteuid() == 0;
    if (drop && (setgroups(0, nullptr) != 0 || setgid(65534) != 0 || setuid(65534) != 0)) {
      text = "could not become nobody";
    } else {
      try {
        body();
      } catch (const RecordError& e) {
        text = "RecordError " + (unprivileged ? std::to_string(e.code() & 0xff) + " " : std::string()) + e.what();
      } catch (const std::exception& e) {
        text = std::string("other exception ") + e.what();
      }
    }
    const ssize_t written = write(fds[1], text.data(), text.size());
    _exit(written == static_cast<ssize_t>(text.size()) ? 0 : 1);
  }
  close(fds[1]);
  ChildOutcome outcome;
  char buffer[4096];
  for (ssize_t n; (n = read(fds[0], buffer, sizeof buffer)) > 0;) outcome.text.append(buffer, n);
  close(fds[0]);
  int status = 0;
  waitpid(pid, &status, 0);
  outcome.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  return outcome;
}

ChildOutcome runUnprivileged(const std::function<void()>& body) { return runInChild(body, true); }

TEST(StudyDatabase, OneProcessWritesAtATimeAndADeadOneHoldsNothing) {
  const std::string path = databasePath();
  {
    StudyDatabase db(path);
    db.addParticipant("P01");
    // another process is refused, naming this one; this process may open it again (a reader)
    const ChildOutcome other = runInChild([&] { StudyDatabase second(path); });
    EXPECT_EQ(other.exit_code, 0);
    EXPECT_EQ(other.text.rfind("RecordError " + path + ": in use by another glissade (process " +
                                   std::to_string(getpid()) + " on ", 0),
              0u)
        << other.text;
    StudyDatabase reader(path);
    EXPECT_TRUE(reader.participant("P01"));
  }
  // closed: another process may open it now
  EXPECT_EQ(runInChild([&] { StudyDatabase second(path); }).text, "no error");

  // a holder killed with SIGKILL leaves its lock file, but no lock
  int ready[2];
  ASSERT_EQ(pipe(ready), 0);
  const pid_t holder = fork();
  ASSERT_GE(holder, 0);
  if (holder == 0) {
    close(ready[0]);
    StudyDatabase db(path);
    const char byte = 1;
    if (write(ready[1], &byte, 1) != 1) _exit(3);
    for (;;) pause();
  }
  close(ready[1]);
  char byte = 0;
  ASSERT_EQ(read(ready[0], &byte, 1), 1);
  close(ready[0]);
  EXPECT_EQ(WriterLock::readHolder(WriterLock::lockPath(path)).pid, holder);
  EXPECT_NE(runInChild([&] { StudyDatabase second(path); }).text.find("in use"), std::string::npos);
  ASSERT_EQ(kill(holder, SIGKILL), 0);
  waitpid(holder, nullptr, 0);
  EXPECT_TRUE(std::filesystem::exists(WriterLock::lockPath(path)));
  EXPECT_EQ(runInChild([&] { StudyDatabase second(path); }).text, "no error");
  StudyDatabase db(path);
  EXPECT_TRUE(db.participant("P01"));
}

TEST(StudyDatabase, AReadOnlyFileGivesARecordErrorNamingIt) {
  const std::string path = databasePath();
  std::int64_t trial_id = 0;
  {
    StudyDatabase db(path);
    trial_id = startRunningTrial(db, "P01").trial_id;
    SampleWriter writer(db, trial_id);
    for (int tick = 0; tick < 300; ++tick) writer.add(sampleAt(tick));
    writer.flush();
  }
  ASSERT_EQ(chmod(path.c_str(), 0444), 0);
  const ChildOutcome outcome = runUnprivileged([&] { StudyDatabase db(path); });
  EXPECT_EQ(outcome.exit_code, 0);
  EXPECT_EQ(outcome.text.rfind("RecordError " + std::to_string(SQLITE_READONLY) + " " + path, 0),
            0u)
      << outcome.text;
  EXPECT_NE(outcome.text.find("read-only"), std::string::npos) << outcome.text;

  // nothing committed is lost
  ASSERT_EQ(chmod(path.c_str(), 0644), 0);
  StudyDatabase db(path);
  EXPECT_EQ(db.pragma("integrity_check"), "ok");
  EXPECT_EQ(db.sampleCount(trial_id), 300);
}

TEST(StudyDatabase, AnUnwritableDirectoryGivesARecordErrorNamingTheFile) {
  const std::string dir = glissade::testing::testDirectory("record_") + "/locked";
  std::filesystem::create_directories(dir);
  ASSERT_EQ(chmod(dir.c_str(), 0555), 0);
  const std::string path = dir + "/study.db";
  const ChildOutcome outcome = runUnprivileged([&] { StudyDatabase db(path); });
  ASSERT_EQ(chmod(dir.c_str(), 0755), 0);
  EXPECT_EQ(outcome.exit_code, 0);
  EXPECT_EQ(outcome.text.rfind("RecordError " + std::to_string(SQLITE_CANTOPEN) + " " + path, 0),
            0u)
      << outcome.text;
  EXPECT_FALSE(std::filesystem::exists(path));
}

TEST(SampleWriter, AFullDiskGivesARecordErrorAndKeepsEveryEarlierBatch) {
  const std::string path = databasePath();
  std::int64_t trial_id = 0;
  {
    StudyDatabase db(path);
    trial_id = startRunningTrial(db, "P01").trial_id;
  }
  // a file that may grow by a few pages only fills up like a disk
  StudyDatabaseOptions options;
  options.max_pages = std::stoll(StudyDatabase(path).pragma("page_count")) + 40;
  StudyDatabase db(path, options);
  SampleWriter writer(db, trial_id);
  std::int64_t committed = 0;
  int tick = 0;
  try {
    for (; tick < 100000; ++tick) {
      writer.add(sampleAt(tick));
      if (writer.flushIfDue(tick * 0.001)) committed = writer.committedSamples();
    }
    FAIL() << "the file never filled";
  } catch (const RecordError& e) {
    EXPECT_EQ(e.code() & 0xff, SQLITE_FULL) << e.what();
    EXPECT_EQ(e.path(), path);
    EXPECT_EQ(std::string(e.what()).rfind(path + ": trial ", 0), 0u) << e.what();
    EXPECT_NE(std::string(e.what()).find("SQLITE_FULL"), std::string::npos) << e.what();
  }
  EXPECT_GT(committed, 0);
  EXPECT_EQ(writer.committedSamples(), committed);
  EXPECT_GT(writer.pending(), 0);  // the failed batch waits for another try

  // in the file: every batch before the failed one, intact
  StudyDatabase reader(path);
  EXPECT_EQ(reader.pragma("integrity_check"), "ok");
  const std::vector<Sample> samples = reader.samples(trial_id);
  ASSERT_EQ(static_cast<std::int64_t>(samples.size()), committed);
  for (const Sample& s : samples) expectSameSample(sampleAt(s.tick), s);
}

}  // namespace
}  // namespace glissade::record
