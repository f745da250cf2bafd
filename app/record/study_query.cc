#include "record/study_query.h"

#include <stdexcept>

namespace glissade::record {
namespace {

// The columns a RecordedTrial is read from, in readRecordedTrial's order: the participant, then
// the trial's columns as study_database.cc reads them.
constexpr const char* kRecordedTrialColumns =
    "sessions.participant_id, trials.id, trials.session_id, trials.part, trials.condition, "
    "trials.mode, trials.practice, trials.repetition, trials.ordinal, trials.started_sim, "
    "trials.replaces_trial_id, trials.started_utc, trials.ended_utc, trials.ended_sim, "
    "trials.state, trials.reason, trials.completion_time, trials.contacts, trials.activations, "
    "trials.stuck_time, trials.path_length, trials.stroop_score";

constexpr const char* kSessionColumns =
    "id, participant_id, protocol_name, protocol_hash, protocol_text, started_utc, ended_utc, "
    "state";

RecordedTrial readRecordedTrial(const SqliteStatement& q) {
  RecordedTrial r;
  r.participant_id = q.columnText(0);
  Trial& t = r.trial;
  t.id = q.columnInt(1);
  t.start.session_id = q.columnInt(2);
  t.start.part = static_cast<int>(q.columnInt(3));
  t.start.condition = q.columnText(4);
  t.start.mode = q.columnText(5);
  t.start.practice = q.columnInt(6) != 0;
  t.start.repetition = static_cast<int>(q.columnInt(7));
  t.start.ordinal = static_cast<int>(q.columnInt(8));
  t.start.started_sim = q.columnDouble(9);
  t.replaces_trial_id = q.columnOptionalInt(10).value_or(0);
  t.started_utc = q.columnText(11);
  t.ended_utc = q.columnText(12);
  t.ended_sim = q.columnOptionalDouble(13);
  parseTrialState(q.columnText(14), &t.state);
  t.reason = q.columnText(15);
  // the metrics are written together: contacts stands for all of them
  if (!q.isNull(17)) {
    TrialMetrics m;
    m.completion_time = q.columnOptionalDouble(16);
    m.contacts = static_cast<int>(q.columnInt(17));
    m.activations = static_cast<int>(q.columnInt(18));
    m.stuck_time = q.columnDouble(19);
    m.path_length = q.columnDouble(20);
    m.stroop_score = q.columnOptionalDouble(21);
    t.metrics = m;
  }
  return r;
}

Session readSession(const SqliteStatement& q) {
  Session s;
  s.id = q.columnInt(0);
  s.start.participant_id = q.columnText(1);
  s.start.protocol_name = q.columnText(2);
  s.start.protocol_hash = q.columnText(3);
  s.start.protocol_text = q.columnText(4);
  s.started_utc = q.columnText(5);
  s.ended_utc = q.columnText(6);
  parseSessionState(q.columnText(7), &s.state);
  return s;
}

// The integer a pragma answers.
std::int64_t pragmaValue(SqliteConnection& db, const char* pragma) {
  SqliteStatement q(db, pragma);
  const std::int64_t value = q.step(std::string("reading ") + pragma) ? q.columnInt(0) : 0;
  q.reset();
  return value;
}

}  // namespace

StudyQuery::StudyQuery(const std::string& path) : db_(path, SQLITE_OPEN_READONLY) {
  // the first read of the header: a file that is not SQLite fails here with SQLITE_NOTADB
  const std::int64_t application_id = pragmaValue(db_, "PRAGMA application_id");
  const std::int64_t version = pragmaValue(db_, "PRAGMA user_version");
  if (application_id != kApplicationId) {
    db_.fail(SQLITE_NOTADB, "opening for analysis",
             "not a glissade study database (application_id " + std::to_string(application_id) +
                 ", expected " + std::to_string(kApplicationId) + ")");
  }
  if (version != kSchemaVersion) {
    db_.fail(SQLITE_NOTADB, "opening for analysis",
             "schema version " + std::to_string(version) + ", expected " +
                 std::to_string(kSchemaVersion) + " (written by another version of glissade)");
  }
  // belt and braces: nothing here is meant to write
  db_.exec("PRAGMA query_only=ON", "setting query_only");
}

std::vector<Participant> StudyQuery::participants() {
  SqliteStatement q(db_, "SELECT id, created_utc, note FROM participants ORDER BY id");
  std::vector<Participant> result;
  while (q.step("reading participants")) {
    result.push_back({q.columnText(0), q.columnText(1), q.columnText(2)});
  }
  return result;
}

std::vector<Session> StudyQuery::sessions() {
  SqliteStatement q(
      db_, (std::string("SELECT ") + kSessionColumns + " FROM sessions ORDER BY id").c_str());
  std::vector<Session> result;
  while (q.step("reading sessions")) result.push_back(readSession(q));
  return result;
}

std::vector<RecordedTrial> StudyQuery::readTrials(const char* sql) {
  SqliteStatement q(db_, sql);
  std::vector<RecordedTrial> result;
  while (q.step("reading trials")) result.push_back(readRecordedTrial(q));
  return result;
}

std::vector<RecordedTrial> StudyQuery::recordedTrials() {
  const std::string sql = std::string("SELECT ") + kRecordedTrialColumns +
                          " FROM trials JOIN sessions ON sessions.id = trials.session_id"
                          " WHERE trials.practice = 0 ORDER BY trials.session_id, trials.id";
  return readTrials(sql.c_str());
}

std::vector<RecordedTrial> StudyQuery::completedTrials() {
  const std::string sql = std::string("SELECT ") + kRecordedTrialColumns +
                          " FROM trials JOIN sessions ON sessions.id = trials.session_id"
                          " WHERE trials.practice = 0 AND trials.state = 'completed'"
                          " ORDER BY trials.session_id, trials.id";
  return readTrials(sql.c_str());
}

std::vector<Answer> StudyQuery::answers() {
  SqliteStatement q(db_,
                    "SELECT session_id, part, condition, item, value, answered_utc FROM answers "
                    "ORDER BY session_id, part, condition, item");
  std::vector<Answer> result;
  while (q.step("reading answers")) {
    Answer a;
    a.session_id = q.columnInt(0);
    a.part = static_cast<int>(q.columnInt(1));
    a.condition = q.columnText(2);
    a.item = q.columnText(3);
    a.value = q.columnInt(4);
    a.answered_utc = q.columnText(5);
    result.push_back(std::move(a));
  }
  return result;
}

std::string StudyQuery::protocolText(std::int64_t session_id) {
  SqliteStatement q(db_, "SELECT protocol_text FROM sessions WHERE id = ?");
  q.bind(1, session_id);
  if (!q.step("reading a session's protocol")) {
    throw std::invalid_argument("session " + std::to_string(session_id) + ": no such session in " +
                                path());
  }
  std::string text = q.columnText(0);
  q.reset();
  return text;
}

}  // namespace glissade::record
