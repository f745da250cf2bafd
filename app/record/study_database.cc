#include "record/study_database.h"

#include "record/study_rows.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <ctime>
#include <limits>
#include <stdexcept>

namespace glissade::record {
namespace {

// The schema of version 1. The CHECKs keep the states and flags to their few values, and the
// partial unique indexes keep one running trial per session and one live trial per ordinal.
constexpr const char* kSchema = R"sql(
CREATE TABLE participants (
  id TEXT PRIMARY KEY NOT NULL CHECK (length(id) > 0 AND id = trim(id, ' ' || char(9, 10, 13))),
  created_utc TEXT NOT NULL,
  note TEXT NOT NULL DEFAULT ''
);
CREATE TABLE sessions (
  id INTEGER PRIMARY KEY,
  participant_id TEXT NOT NULL REFERENCES participants (id),
  protocol_name TEXT NOT NULL,
  protocol_hash TEXT NOT NULL DEFAULT '',
  protocol_text TEXT NOT NULL DEFAULT '',
  started_utc TEXT NOT NULL,
  ended_utc TEXT,
  state TEXT NOT NULL DEFAULT 'running'
    CHECK (state IN ('running', 'completed', 'aborted', 'interrupted'))
);
CREATE INDEX sessions_by_participant ON sessions (participant_id);
CREATE TABLE trials (
  id INTEGER PRIMARY KEY,
  session_id INTEGER NOT NULL REFERENCES sessions (id),
  part INTEGER NOT NULL CHECK (part >= 0),
  condition TEXT NOT NULL,
  mode TEXT NOT NULL,
  practice INTEGER NOT NULL CHECK (practice IN (0, 1)),
  repetition INTEGER NOT NULL CHECK (repetition >= 0),
  ordinal INTEGER NOT NULL CHECK (ordinal >= 0),
  replaces_trial_id INTEGER REFERENCES trials (id),
  started_utc TEXT NOT NULL,
  ended_utc TEXT,
  started_sim REAL NOT NULL,
  ended_sim REAL,
  state TEXT NOT NULL DEFAULT 'running'
    CHECK (state IN ('running', 'completed', 'aborted', 'interrupted', 'repeated')),
  reason TEXT NOT NULL DEFAULT '',
  completion_time REAL,
  contacts INTEGER,
  activations INTEGER,
  stuck_time REAL,
  path_length REAL,
  stroop_score REAL
);
CREATE INDEX trials_by_session ON trials (session_id);
CREATE UNIQUE INDEX trials_one_running ON trials (session_id) WHERE state = 'running';
CREATE UNIQUE INDEX trials_one_per_ordinal ON trials (session_id, ordinal)
  WHERE state <> 'repeated';
CREATE TABLE target_times (
  trial_id INTEGER NOT NULL REFERENCES trials (id),
  target INTEGER NOT NULL CHECK (target >= 0),
  name TEXT NOT NULL,
  time REAL NOT NULL,
  PRIMARY KEY (trial_id, target)
);
CREATE TABLE events (
  id INTEGER PRIMARY KEY,
  trial_id INTEGER NOT NULL REFERENCES trials (id),
  t REAL NOT NULL,
  kind TEXT NOT NULL CHECK (length(kind) > 0),
  detail TEXT NOT NULL DEFAULT '{}' CHECK (json_valid(detail))
);
CREATE INDEX events_by_trial ON events (trial_id);
CREATE TABLE answers (
  session_id INTEGER NOT NULL REFERENCES sessions (id),
  part INTEGER NOT NULL CHECK (part >= 0),
  condition TEXT NOT NULL,
  item TEXT NOT NULL CHECK (length(item) > 0),
  value INTEGER NOT NULL,
  answered_utc TEXT NOT NULL,
  PRIMARY KEY (session_id, part, condition, item)
);
CREATE TABLE samples (
  trial_id INTEGER NOT NULL REFERENCES trials (id),
  tick INTEGER NOT NULL,
  t REAL NOT NULL,
  q1 REAL, q2 REAL, q3 REAL, q4 REAL, q5 REAL, q6 REAL, q7 REAL, q8 REAL,
  user_vx REAL, user_vy REAL, user_vz REAL, user_wx REAL, user_wy REAL, user_wz REAL,
  exec_vx REAL, exec_vy REAL, exec_vz REAL, exec_wx REAL, exec_wy REAL, exec_wz REAL,
  ee_x REAL, ee_y REAL, ee_z REAL,
  min_clearance REAL,
  status TEXT NOT NULL,
  mode TEXT NOT NULL,
  PRIMARY KEY (trial_id, tick)
);
)sql";

const char* kSessionStateNames[] = {"running", "completed", "aborted", "interrupted"};
const char* kTrialStateNames[] = {"running", "completed", "aborted", "interrupted", "repeated"};

std::string isoUtc(double seconds_since_epoch) {
  // whole seconds and milliseconds, the rounding carried into the seconds
  double whole = std::floor(seconds_since_epoch);
  int ms = static_cast<int>(std::lround((seconds_since_epoch - whole) * 1000.0));
  if (ms == 1000) {
    whole += 1.0;
    ms = 0;
  }
  const std::time_t t = static_cast<std::time_t>(whole);
  std::tm utc{};
  gmtime_r(&t, &utc);
  char text[64];  // room for any int the compiler imagines in the fields
  std::snprintf(text, sizeof text, "%04d-%02d-%02dT%02d:%02d:%02d.%03dZ", utc.tm_year + 1900,
                utc.tm_mon + 1, utc.tm_mday, utc.tm_hour, utc.tm_min, utc.tm_sec, ms);
  return text;
}

std::string quoted(const std::string& text) { return "'" + text + "'"; }

TrialPosition readPosition(const SqliteStatement& q) {
  TrialPosition p;
  p.trial_id = q.columnInt(0);
  p.part = static_cast<int>(q.columnInt(1));
  p.condition = q.columnText(2);
  p.ordinal = static_cast<int>(q.columnInt(3));
  return p;
}

// The system clock: seconds since 1970-01-01 UTC.
double systemSeconds() {
  const auto since_epoch = std::chrono::system_clock::now().time_since_epoch();
  return std::chrono::duration<double>(since_epoch).count();
}

}  // namespace

const char* toString(SessionState state) { return kSessionStateNames[static_cast<int>(state)]; }

const char* toString(TrialState state) { return kTrialStateNames[static_cast<int>(state)]; }

bool parseSessionState(std::string_view name, SessionState* state) {
  for (int i = 0; i < 4; ++i) {
    if (name == kSessionStateNames[i]) {
      *state = static_cast<SessionState>(i);
      return true;
    }
  }
  return false;
}

bool parseTrialState(std::string_view name, TrialState* state) {
  for (int i = 0; i < 5; ++i) {
    if (name == kTrialStateNames[i]) {
      *state = static_cast<TrialState>(i);
      return true;
    }
  }
  return false;
}

StudyDatabase::StudyDatabase(const std::string& path, StudyDatabaseOptions options)
    : options_(std::move(options)),
      db_(path, SQLITE_OPEN_READWRITE | SQLITE_OPEN_CREATE | SQLITE_OPEN_URI) {
  // SQLite opens a file it may not write read-only without a word: refuse it here
  if (sqlite3_db_readonly(db_.get(), "main") == 1) {
    db_.fail(SQLITE_READONLY, "opening for writing", "the file is read-only");
  }
  // one writer: refused here, before anything is written, if another process has it
  lock_.emplace(path, isoUtc(systemSeconds()));  // the real time, whatever the clock
  sqlite3_busy_timeout(db_.get(), static_cast<int>(options_.busy_timeout * 1000.0));

  // a new file, one of ours, or something else
  const std::int64_t application_id = std::stoll(pragma("application_id"));
  const int version = std::stoi(pragma("user_version"));
  SqliteStatement tables(db_, "SELECT count(*) FROM sqlite_schema");
  tables.step("reading the schema");
  const bool fresh = application_id == 0 && version == 0 && tables.columnInt(0) == 0;
  tables.reset();
  if (!fresh && application_id != kApplicationId) {
    db_.fail(SQLITE_NOTADB, "opening",
             "not a glissade study database (application_id " + std::to_string(application_id) +
                 ", expected " + std::to_string(kApplicationId) + ")");
  }
  if (!fresh && version != kSchemaVersion) {
    db_.fail(SQLITE_NOTADB, "opening",
             "schema version " + std::to_string(version) + ", expected " +
                 std::to_string(kSchemaVersion) + " (written by another version of glissade)");
  }

  // crash safety: the write-ahead log, synced at checkpoints; foreign keys per connection
  const std::string journal = runPragma("journal_mode=WAL");
  if (journal != "wal") {
    db_.fail(SQLITE_CANTOPEN, "setting journal_mode=WAL", "the journal mode stays " + journal);
  }
  db_.exec("PRAGMA synchronous=NORMAL; PRAGMA foreign_keys=ON", "setting the pragmas");
  if (options_.max_pages > 0) {
    runPragma("max_page_count=" + std::to_string(options_.max_pages));
  }
  if (fresh) createSchema();
}

void StudyDatabase::createSchema() {
  SqliteTransaction transaction(db_, "creating the schema");
  // another program may have created it since the check
  SqliteStatement tables(db_, "SELECT count(*) FROM sqlite_schema");
  tables.step("reading the schema");
  if (tables.columnInt(0) != 0) return;
  tables.reset();
  db_.exec(kSchema, "creating the schema");
  db_.exec(("PRAGMA application_id=" + std::to_string(kApplicationId) +
            "; PRAGMA user_version=" + std::to_string(kSchemaVersion))
               .c_str(),
           "setting the schema version");
  transaction.commit();
}

std::string StudyDatabase::now() {
  return isoUtc(options_.wall_clock ? options_.wall_clock() : systemSeconds());
}

std::string StudyDatabase::pragma(std::string_view name) {
  // a name only: a caller reads the settings but cannot change them
  const bool plain = !name.empty() && std::all_of(name.begin(), name.end(), [](char c) {
    return (c >= 'a' && c <= 'z') || c == '_';
  });
  if (!plain) {
    throw std::invalid_argument("StudyDatabase::pragma: '" + std::string(name) +
                                "': expected a pragma's name");
  }
  return runPragma(std::string(name));
}

std::string StudyDatabase::runPragma(const std::string& pragma) {
  const std::string sql = "PRAGMA " + pragma;
  SqliteStatement q(db_, sql.c_str());
  if (!q.step(sql)) return "";
  const std::string value = q.columnText(0);
  q.reset();
  return value;
}

SessionState StudyDatabase::sessionState(std::int64_t session_id) {
  SqliteStatement q(db_, "SELECT state FROM sessions WHERE id = ?");
  q.bind(1, session_id);
  if (!q.step("reading a session")) {
    throw std::invalid_argument("session " + std::to_string(session_id) + ": no such session in " +
                                path());
  }
  SessionState state = SessionState::kRunning;
  parseSessionState(q.columnText(0), &state);
  q.reset();
  return state;
}

TrialState StudyDatabase::trialState(std::int64_t trial_id) {
  SqliteStatement q(db_, "SELECT state FROM trials WHERE id = ?");
  q.bind(1, trial_id);
  if (!q.step("reading a trial")) {
    throw std::invalid_argument("trial " + std::to_string(trial_id) + ": no such trial in " +
                                path());
  }
  TrialState state = TrialState::kRunning;
  parseTrialState(q.columnText(0), &state);
  q.reset();
  return state;
}

void StudyDatabase::addParticipant(const std::string& id, const std::string& note) {
  const char* blank = " \t\n\r";
  if (id.empty() || std::string(blank).find(id.front()) != std::string::npos ||
      std::string(blank).find(id.back()) != std::string::npos) {
    throw std::invalid_argument("participant id " + quoted(id) +
                                ": expected a non-empty id without leading or trailing blanks");
  }
  if (participant(id)) {
    throw std::invalid_argument("participant " + quoted(id) + " exists already in " + path());
  }
  SqliteStatement q(db_, "INSERT INTO participants (id, created_utc, note) VALUES (?, ?, ?)");
  const std::string created = now();
  q.bind(1, id);
  q.bind(2, created);
  q.bind(3, note);
  q.run("adding participant " + quoted(id));
}

std::optional<Participant> StudyDatabase::participant(const std::string& id) {
  SqliteStatement q(db_, "SELECT id, created_utc, note FROM participants WHERE id = ?");
  q.bind(1, id);
  if (!q.step("reading a participant")) return std::nullopt;
  Participant p{q.columnText(0), q.columnText(1), q.columnText(2)};
  q.reset();
  return p;
}

std::vector<Participant> StudyDatabase::participants() {
  SqliteStatement q(db_, "SELECT id, created_utc, note FROM participants ORDER BY rowid");
  std::vector<Participant> out;
  while (q.step("reading the participants")) {
    out.push_back({q.columnText(0), q.columnText(1), q.columnText(2)});
  }
  return out;
}

std::int64_t StudyDatabase::startSession(const SessionStart& start) {
  if (!participant(start.participant_id)) {
    throw std::invalid_argument("startSession: participant " + quoted(start.participant_id) +
                                ": no such participant in " + path());
  }
  SqliteStatement q(db_,
                    "INSERT INTO sessions (participant_id, protocol_name, protocol_hash, "
                    "protocol_text, started_utc) VALUES (?, ?, ?, ?, ?)");
  const std::string started = now();
  q.bind(1, start.participant_id);
  q.bind(2, start.protocol_name);
  q.bind(3, start.protocol_hash);
  q.bind(4, start.protocol_text);
  q.bind(5, started);
  q.run("starting a session of " + quoted(start.participant_id));
  const std::int64_t id = sqlite3_last_insert_rowid(db_.get());
  own_sessions_.push_back(id);
  return id;
}

void StudyDatabase::endSession(std::int64_t session_id, SessionState state) {
  if (state != SessionState::kCompleted && state != SessionState::kAborted) {
    throw std::invalid_argument("endSession: state " + std::string(toString(state)) +
                                ": expected completed or aborted");
  }
  const SessionState current = sessionState(session_id);
  if (current != SessionState::kRunning) {
    throw std::invalid_argument("endSession: session " + std::to_string(session_id) + " is " +
                                toString(current) + ", expected running");
  }
  SqliteStatement running(db_, "SELECT id FROM trials WHERE session_id = ? AND state = 'running'");
  running.bind(1, session_id);
  if (running.step("reading the running trial")) {
    throw std::invalid_argument("endSession: session " + std::to_string(session_id) +
                                " has trial " + std::to_string(running.columnInt(0)) +
                                " still running: finish it first");
  }
  SqliteStatement q(db_, "UPDATE sessions SET state = ?, ended_utc = ? WHERE id = ?");
  const std::string ended = now();
  q.bind(1, toString(state));
  q.bind(2, ended);
  q.bind(3, session_id);
  q.run("ending session " + std::to_string(session_id));
  std::erase(own_sessions_, session_id);
}

Session StudyDatabase::session(std::int64_t session_id) {
  SqliteStatement q(db_, (std::string("SELECT ") + kSessionColumns +
                          " FROM sessions WHERE id = ?").c_str());
  q.bind(1, session_id);
  if (!q.step("reading a session")) {
    throw std::invalid_argument("session " + std::to_string(session_id) + ": no such session in " +
                                path());
  }
  Session s = readSession(q);
  q.reset();
  return s;
}

std::vector<Session> StudyDatabase::sessions(const std::string& participant_id) {
  SqliteStatement q(db_, (std::string("SELECT ") + kSessionColumns +
                          " FROM sessions WHERE participant_id = ? ORDER BY id").c_str());
  q.bind(1, participant_id);
  std::vector<Session> result;
  while (q.step("reading sessions")) result.push_back(readSession(q));
  return result;
}

std::optional<ResumePoint> StudyDatabase::findInterruptedSession(
    const std::string& participant_id) {
  // sessions left running by another process, now dead, with their running trial
  {
    SqliteTransaction transaction(db_, "marking interrupted sessions");
    SqliteStatement running(
        db_, "SELECT id FROM sessions WHERE participant_id = ? AND state = 'running'");
    running.bind(1, participant_id);
    std::vector<std::int64_t> left;
    while (running.step("reading running sessions")) {
      const std::int64_t id = running.columnInt(0);
      if (std::find(own_sessions_.begin(), own_sessions_.end(), id) == own_sessions_.end()) {
        left.push_back(id);
      }
    }
    SqliteStatement mark_trial(db_,
                               "UPDATE trials SET state = 'interrupted', ended_sim = "
                               "(SELECT max(t) FROM samples WHERE trial_id = trials.id) "
                               "WHERE session_id = ? AND state = 'running'");
    SqliteStatement mark_session(db_, "UPDATE sessions SET state = 'interrupted' WHERE id = ?");
    for (std::int64_t id : left) {
      mark_trial.bind(1, id);
      mark_trial.run("marking the trial of session " + std::to_string(id) + " interrupted");
      mark_session.bind(1, id);
      mark_session.run("marking session " + std::to_string(id) + " interrupted");
    }
    transaction.commit();
  }

  // the participant's latest session, if it is one of them
  SqliteStatement latest(db_,
                         "SELECT id, state FROM sessions WHERE participant_id = ? "
                         "ORDER BY id DESC LIMIT 1");
  latest.bind(1, participant_id);
  if (!latest.step("reading the latest session") || latest.columnText(1) != "interrupted") {
    return std::nullopt;
  }
  ResumePoint point;
  point.session_id = latest.columnInt(0);
  latest.reset();

  // the last trial completed and the one cut short
  SqliteStatement last(db_,
                       "SELECT id, part, condition, ordinal FROM trials WHERE session_id = ? "
                       "AND state = ? ORDER BY id DESC LIMIT 1");
  for (auto [state, position] : {std::pair{"completed", &point.last_completed},
                                 std::pair{"interrupted", &point.interrupted}}) {
    last.bind(1, point.session_id);
    last.bind(2, state);
    if (last.step("reading the session's trials")) *position = readPosition(last);
    last.reset();
  }
  return point;
}

void StudyDatabase::resumeSession(std::int64_t session_id) {
  const SessionState current = sessionState(session_id);
  if (current != SessionState::kInterrupted) {
    throw std::invalid_argument("resumeSession: session " + std::to_string(session_id) + " is " +
                                toString(current) + ", expected interrupted");
  }
  SqliteStatement q(db_, "UPDATE sessions SET state = 'running' WHERE id = ?");
  q.bind(1, session_id);
  q.run("resuming session " + std::to_string(session_id));
  own_sessions_.push_back(session_id);
}

std::int64_t StudyDatabase::startTrial(const TrialStart& start) {
  const SessionState session = sessionState(start.session_id);
  if (session != SessionState::kRunning) {
    throw std::invalid_argument("startTrial: session " + std::to_string(start.session_id) +
                                " is " + toString(session) + ", expected running");
  }
  if (start.part < 0 || start.repetition < 0 || start.ordinal < 0) {
    throw std::invalid_argument("startTrial: part " + std::to_string(start.part) +
                                ", repetition " + std::to_string(start.repetition) +
                                ", ordinal " + std::to_string(start.ordinal) +
                                ": expected all >= 0");
  }
  SqliteStatement clash(db_,
                        "SELECT id, state, ordinal FROM trials WHERE session_id = ? AND "
                        "(state = 'running' OR (ordinal = ? AND state <> 'repeated'))");
  clash.bind(1, start.session_id);
  clash.bind(2, start.ordinal);
  if (clash.step("reading the session's trials")) {
    throw std::invalid_argument(
        "startTrial: session " + std::to_string(start.session_id) + " has trial " +
        std::to_string(clash.columnInt(0)) + " (" + clash.columnText(1) + ", ordinal " +
        std::to_string(clash.columnInt(2)) +
        "): one trial runs at a time, and an ordinal is taken until its trial is repeated");
  }
  SqliteStatement q(db_,
                    "INSERT INTO trials (session_id, part, condition, mode, practice, "
                    "repetition, ordinal, started_sim, started_utc) "
                    "VALUES (?, ?, ?, ?, ?, ?, ?, ?, ?)");
  const std::string started = now();
  q.bind(1, start.session_id);
  q.bind(2, start.part);
  q.bind(3, start.condition);
  q.bind(4, start.mode);
  q.bind(5, start.practice ? 1 : 0);
  q.bind(6, start.repetition);
  q.bind(7, start.ordinal);
  q.bind(8, start.started_sim);
  q.bind(9, started);
  q.run("starting a trial of session " + std::to_string(start.session_id));
  return sqlite3_last_insert_rowid(db_.get());
}

void StudyDatabase::finishTrial(std::int64_t trial_id, TrialState state, double ended_sim,
                                const TrialMetrics& metrics, const std::string& reason) {
  if (state != TrialState::kCompleted && state != TrialState::kAborted) {
    throw std::invalid_argument("finishTrial: state " + std::string(toString(state)) +
                                ": expected completed or aborted");
  }
  const TrialState current = trialState(trial_id);
  if (current != TrialState::kRunning) {
    throw std::invalid_argument("finishTrial: trial " + std::to_string(trial_id) + " is " +
                                toString(current) + ", expected running");
  }
  SqliteStatement q(db_,
                    "UPDATE trials SET state = ?, reason = ?, ended_utc = ?, ended_sim = ?, "
                    "completion_time = ?, contacts = ?, activations = ?, stuck_time = ?, "
                    "path_length = ?, stroop_score = ? WHERE id = ?");
  const std::string ended = now();
  q.bind(1, toString(state));
  q.bind(2, reason);
  q.bind(3, ended);
  q.bind(4, ended_sim);
  q.bind(5, metrics.completion_time);
  q.bind(6, metrics.contacts);
  q.bind(7, metrics.activations);
  q.bind(8, metrics.stuck_time);
  q.bind(9, metrics.path_length);
  q.bind(10, metrics.stroop_score);
  q.bind(11, trial_id);
  q.run("finishing trial " + std::to_string(trial_id));
}

std::int64_t StudyDatabase::repeatTrial(std::int64_t trial_id, const std::string& reason,
                                        double started_sim) {
  if (reason.empty()) {
    throw std::invalid_argument("repeatTrial: trial " + std::to_string(trial_id) +
                                ": expected a reason");
  }
  const Trial old = trial(trial_id);
  if (old.state == TrialState::kRepeated) {
    throw std::invalid_argument("repeatTrial: trial " + std::to_string(trial_id) +
                                " was repeated already");
  }
  const SessionState session = sessionState(old.start.session_id);
  if (session != SessionState::kRunning) {
    throw std::invalid_argument("repeatTrial: session " + std::to_string(old.start.session_id) +
                                " is " + toString(session) + ", expected running");
  }

  // the old trial gives up its place and the new one takes it, in one transaction
  SqliteTransaction transaction(db_, "repeating trial " + std::to_string(trial_id));
  const std::string at = now();
  SqliteStatement mark(db_,
                       "UPDATE trials SET state = 'repeated', reason = ?, "
                       "ended_utc = coalesce(ended_utc, ?), ended_sim = coalesce(ended_sim, "
                       "(SELECT max(t) FROM samples WHERE trial_id = trials.id)) WHERE id = ?");
  mark.bind(1, reason);
  mark.bind(2, at);
  mark.bind(3, trial_id);
  mark.run("marking trial " + std::to_string(trial_id) + " repeated");
  SqliteStatement insert(db_,
                         "INSERT INTO trials (session_id, part, condition, mode, practice, "
                         "repetition, ordinal, started_sim, started_utc, replaces_trial_id) "
                         "SELECT session_id, part, condition, mode, practice, repetition, "
                         "ordinal, ?, ?, id FROM trials WHERE id = ?");
  insert.bind(1, started_sim);
  insert.bind(2, at);
  insert.bind(3, trial_id);
  insert.run("starting the repetition of trial " + std::to_string(trial_id));
  const std::int64_t id = sqlite3_last_insert_rowid(db_.get());
  transaction.commit();
  return id;
}

Trial StudyDatabase::trial(std::int64_t trial_id) {
  SqliteStatement q(db_, (std::string("SELECT ") + kTrialColumns + " FROM trials WHERE id = ?")
                             .c_str());
  q.bind(1, trial_id);
  if (!q.step("reading a trial")) {
    throw std::invalid_argument("trial " + std::to_string(trial_id) + ": no such trial in " +
                                path());
  }
  Trial t = readTrial(q);
  q.reset();
  return t;
}

std::vector<Trial> StudyDatabase::trials(std::int64_t session_id) {
  SqliteStatement q(db_, (std::string("SELECT ") + kTrialColumns +
                          " FROM trials WHERE session_id = ? ORDER BY id").c_str());
  q.bind(1, session_id);
  std::vector<Trial> result;
  while (q.step("reading trials")) result.push_back(readTrial(q));
  return result;
}

void StudyDatabase::addTargetTime(std::int64_t trial_id, const TargetTime& target_time) {
  trialState(trial_id);  // throws for an unknown trial
  if (target_time.target < 0) {
    throw std::invalid_argument("addTargetTime: trial " + std::to_string(trial_id) + ": target " +
                                std::to_string(target_time.target) + ": expected >= 0");
  }
  SqliteStatement q(db_,
                    "INSERT INTO target_times (trial_id, target, name, time) VALUES (?, ?, ?, ?)");
  q.bind(1, trial_id);
  q.bind(2, target_time.target);
  q.bind(3, target_time.name);
  q.bind(4, target_time.time);
  q.run("adding a target time to trial " + std::to_string(trial_id));
}

std::vector<TargetTime> StudyDatabase::targetTimes(std::int64_t trial_id) {
  SqliteStatement q(db_,
                    "SELECT target, name, time FROM target_times WHERE trial_id = ? "
                    "ORDER BY target");
  q.bind(1, trial_id);
  std::vector<TargetTime> result;
  while (q.step("reading target times")) {
    result.push_back({static_cast<int>(q.columnInt(0)), q.columnText(1), q.columnDouble(2)});
  }
  return result;
}

void StudyDatabase::addEvent(std::int64_t trial_id, const Event& event) {
  trialState(trial_id);  // throws for an unknown trial
  const std::string detail = event.detail.empty() ? "{}" : event.detail;
  SqliteStatement valid(db_, "SELECT json_valid(?)");
  valid.bind(1, detail);
  valid.step("checking an event's detail");
  const bool json = valid.columnInt(0) == 1;
  valid.reset();
  if (event.kind.empty() || !json) {
    throw std::invalid_argument("addEvent: trial " + std::to_string(trial_id) + ": kind " +
                                quoted(event.kind) + ", detail " + quoted(detail) +
                                ": expected a kind and a JSON detail");
  }
  SqliteStatement q(db_, "INSERT INTO events (trial_id, t, kind, detail) VALUES (?, ?, ?, ?)");
  q.bind(1, trial_id);
  q.bind(2, event.t);
  q.bind(3, event.kind);
  q.bind(4, detail);
  q.run("adding an event to trial " + std::to_string(trial_id));
}

std::vector<Event> StudyDatabase::events(std::int64_t trial_id) {
  SqliteStatement q(db_, "SELECT t, kind, detail FROM events WHERE trial_id = ? ORDER BY id");
  q.bind(1, trial_id);
  std::vector<Event> result;
  while (q.step("reading events")) {
    result.push_back({q.columnDouble(0), q.columnText(1), q.columnText(2)});
  }
  return result;
}

void StudyDatabase::recordAnswer(const Answer& answer) {
  sessionState(answer.session_id);  // throws for an unknown session
  if (answer.item.empty() || answer.part < 0) {
    throw std::invalid_argument("recordAnswer: session " + std::to_string(answer.session_id) +
                                ": part " + std::to_string(answer.part) + ", item " +
                                quoted(answer.item) + ": expected a part >= 0 and an item");
  }
  SqliteStatement q(db_,
                    "INSERT INTO answers (session_id, part, condition, item, value, answered_utc) "
                    "VALUES (?, ?, ?, ?, ?, ?) ON CONFLICT (session_id, part, condition, item) "
                    "DO UPDATE SET value = excluded.value, answered_utc = excluded.answered_utc");
  const std::string answered = now();
  q.bind(1, answer.session_id);
  q.bind(2, answer.part);
  q.bind(3, answer.condition);
  q.bind(4, answer.item);
  q.bind(5, answer.value);
  q.bind(6, answered);
  q.run("recording answer " + quoted(answer.item));
}

std::vector<Answer> StudyDatabase::answers(std::int64_t session_id) {
  SqliteStatement q(db_,
                    "SELECT session_id, part, condition, item, value, answered_utc FROM answers "
                    "WHERE session_id = ? ORDER BY part, condition, item");
  q.bind(1, session_id);
  std::vector<Answer> result;
  while (q.step("reading answers")) {
    result.push_back({q.columnInt(0), static_cast<int>(q.columnInt(1)), q.columnText(2),
                      q.columnText(3), q.columnInt(4), q.columnText(5)});
  }
  return result;
}

std::vector<Sample> StudyDatabase::samples(std::int64_t trial_id) {
  SqliteStatement q(db_,
                    "SELECT tick, t, q1, q2, q3, q4, q5, q6, q7, q8, "
                    "user_vx, user_vy, user_vz, user_wx, user_wy, user_wz, "
                    "exec_vx, exec_vy, exec_vz, exec_wx, exec_wy, exec_wz, "
                    "ee_x, ee_y, ee_z, min_clearance, status, mode "
                    "FROM samples WHERE trial_id = ? ORDER BY tick");
  q.bind(1, trial_id);
  std::vector<Sample> result;
  while (q.step("reading samples")) {
    Sample s;
    s.tick = q.columnInt(0);
    s.t = q.columnDouble(1);
    // NULL is NaN; dof and task_dim reach to the last column that is not
    const auto value = [&q](int column) {
      return q.columnOptionalDouble(column).value_or(std::numeric_limits<double>::quiet_NaN());
    };
    int c = 2;
    for (int i = 0; i < kSampleMaxDof; ++i, ++c) {
      s.q[i] = value(c);
      if (!q.isNull(c)) s.dof = i + 1;
    }
    for (auto* twist : {&s.V_WE_user, &s.V_WE_executed}) {
      for (int i = 0; i < kSampleMaxTaskDim; ++i, ++c) {
        (*twist)[i] = value(c);
        if (!q.isNull(c)) s.task_dim = std::max(s.task_dim, i + 1);
      }
    }
    for (int i = s.dof; i < kSampleMaxDof; ++i) s.q[i] = 0.0;
    for (int i = s.task_dim; i < kSampleMaxTaskDim; ++i) s.V_WE_user[i] = s.V_WE_executed[i] = 0.0;
    for (double& x : s.p_WE) x = value(c++);
    s.min_clearance = value(c++);
    s.status = names_.intern(q.columnText(c++));
    s.mode = names_.intern(q.columnText(c++));
    result.push_back(s);
  }
  return result;
}

std::int64_t StudyDatabase::sampleCount(std::int64_t trial_id) {
  SqliteStatement q(db_, "SELECT count(*) FROM samples WHERE trial_id = ?");
  q.bind(1, trial_id);
  q.step("counting samples");
  const std::int64_t n = q.columnInt(0);
  q.reset();
  return n;
}

}  // namespace glissade::record
