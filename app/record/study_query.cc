#include "record/study_query.h"

#include <stdexcept>

#include "record/study_rows.h"

namespace glissade::record {
namespace {

// A RecordedTrial's columns: the participant, then the trial's.
const std::string kRecordedTrialColumns = std::string("sessions.participant_id, ") + kTrialColumns;

RecordedTrial readRecordedTrial(const SqliteStatement& q) {
  RecordedTrial r;
  r.participant_id = q.columnText(0);
  r.trial = readTrial(q, 1);
  return r;
}

}  // namespace

StudyQuery::StudyQuery(const std::string& path) : db_(path, SQLITE_OPEN_READONLY) {
  // the first read of the header: a file that is not SQLite fails here with SQLITE_NOTADB
  const std::int64_t application_id = queryInteger(db_, "PRAGMA application_id", "reading PRAGMA application_id");
  const std::int64_t version = queryInteger(db_, "PRAGMA user_version", "reading PRAGMA user_version");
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
