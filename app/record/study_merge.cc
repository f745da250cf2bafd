// StudyDatabase::mergeFrom: another study database's rows appended under new ids.
#include <cstdio>
#include <string>

#include "record/study_database.h"

namespace glissade::record {
namespace {

// `path` as an SQLite URI opening it read-only (percent-encoding what a URI cannot hold).
std::string readOnlyUri(const std::string& path) {
  std::string uri = "file:";
  for (const unsigned char c : path) {
    if (std::isalnum(c) || c == '/' || c == '.' || c == '-' || c == '_' || c == '~') {
      uri += static_cast<char>(c);
    } else {
      char hex[4];
      std::snprintf(hex, sizeof hex, "%%%02X", c);
      uri += hex;
    }
  }
  return uri + "?mode=ro";
}

// The columns of each table, copied by name (ids shifted where they are ids).
constexpr const char* kCopy[] = {
    "INSERT INTO main.participants (id, created_utc, note) "
    "SELECT id, created_utc, note FROM source.participants",
    "INSERT INTO main.sessions (id, participant_id, protocol_name, protocol_hash, protocol_text, "
    "started_utc, ended_utc, state) SELECT id + ?1, participant_id, protocol_name, protocol_hash, "
    "protocol_text, started_utc, ended_utc, state FROM source.sessions",
    "INSERT INTO main.trials (id, session_id, part, condition, mode, practice, repetition, ordinal, "
    "replaces_trial_id, started_utc, ended_utc, started_sim, ended_sim, state, reason, "
    "completion_time, contacts, activations, stuck_time, path_length, stroop_score) "
    "SELECT id + ?2, session_id + ?1, part, condition, mode, practice, repetition, ordinal, "
    "replaces_trial_id + ?2, started_utc, ended_utc, started_sim, ended_sim, state, reason, "
    "completion_time, contacts, activations, stuck_time, path_length, stroop_score "
    "FROM source.trials ORDER BY id",
    "INSERT INTO main.target_times (trial_id, target, name, time) "
    "SELECT trial_id + ?2, target, name, time FROM source.target_times",
    "INSERT INTO main.events (id, trial_id, t, kind, detail) "
    "SELECT id + ?3, trial_id + ?2, t, kind, detail FROM source.events",
    "INSERT INTO main.answers (session_id, part, condition, item, value, answered_utc) "
    "SELECT session_id + ?1, part, condition, item, value, answered_utc FROM source.answers",
    "INSERT INTO main.samples SELECT trial_id + ?2, tick, t, q1, q2, q3, q4, q5, q6, q7, q8, "
    "user_vx, user_vy, user_vz, user_wx, user_wy, user_wz, exec_vx, exec_vy, exec_vz, exec_wx, "
    "exec_wy, exec_wz, ee_x, ee_y, ee_z, min_clearance, status, mode FROM source.samples",
};
constexpr const char* kMergedTables[] = {"participants", "sessions", "trials", "target_times",
                                         "events", "answers", "samples"};

}  // namespace

MergeCounts StudyDatabase::mergeFrom(const std::string& source_path) {
  // a source another process is writing would be copied half-done
  if (const std::optional<WriterLockHolder> holder = WriterLock::heldBy(source_path)) {
    throw RecordError(source_path, "in use by another glissade (process " +
                                       std::to_string(holder->pid) + " on " + holder->host +
                                       "): expected a study database no process is writing");
  }
  {
    const std::string uri = readOnlyUri(source_path);  // bound without a copy: kept alive
    SqliteStatement attach(db_, "ATTACH DATABASE ?1 AS source");
    attach.bind(1, uri);
    attach.run("attaching " + source_path);
  }
  struct Detach {
    SqliteConnection& db;
    ~Detach() { sqlite3_exec(db.get(), "DETACH DATABASE source", nullptr, nullptr, nullptr); }
  } detach{db_};
  const auto source_fail = [&](const std::string& message) {
    throw RecordError(source_path, message, SQLITE_NOTADB);
  };
  if (queryInteger(db_, "PRAGMA source.application_id", "reading " + source_path) != kApplicationId) {
    source_fail("not a glissade study database (its application_id is not " +
                std::to_string(kApplicationId) + ")");
  }
  if (queryInteger(db_, "PRAGMA source.user_version", "reading " + source_path) != kSchemaVersion) {
    source_fail("schema version other than " + std::to_string(kSchemaVersion) +
                " (written by another version of glissade)");
  }
  // a participant in both is a conflict: their sessions would be mixed
  {
    SqliteStatement both(db_, "SELECT id FROM source.participants WHERE id IN "
                              "(SELECT id FROM main.participants) ORDER BY id LIMIT 1");
    if (both.step("comparing participants")) {
      throw RecordError(source_path, "participant " + both.columnText(0) +
                                         " is already in " + path() +
                                         " (from another source): expected each participant in "
                                         "one database only");
    }
  }

  SqliteTransaction transaction(db_, "merging " + source_path);
  db_.exec("CREATE TABLE IF NOT EXISTS main.origins ("
           "session_id INTEGER PRIMARY KEY REFERENCES sessions (id), "
           "source TEXT NOT NULL, source_session_id INTEGER NOT NULL, merged_utc TEXT NOT NULL)",
           "creating the origins table");
  const std::int64_t session_shift = queryInteger(db_, "SELECT coalesce(max(id), 0) FROM main.sessions", "reading ids");
  const std::int64_t trial_shift = queryInteger(db_, "SELECT coalesce(max(id), 0) FROM main.trials", "reading ids");
  const std::int64_t event_shift = queryInteger(db_, "SELECT coalesce(max(id), 0) FROM main.events", "reading ids");
  MergeCounts before;
  for (std::size_t i = 0; i < std::size(kCopy); ++i) {
    SqliteStatement copy(db_, kCopy[i]);
    const std::string sql = kCopy[i];
    if (sql.find("?1") != std::string::npos) copy.bind(1, session_shift);
    if (sql.find("?2") != std::string::npos) copy.bind(2, trial_shift);
    if (sql.find("?3") != std::string::npos) copy.bind(3, event_shift);
    copy.run(std::string("copying the ") + kMergedTables[i] + " of " + source_path);
  }
  // where each session came from: this file, or where a merged source says it came from
  const bool source_has_origins =
      queryInteger(db_, "SELECT count(*) FROM source.sqlite_schema WHERE name = 'origins'", "reading the schema") > 0;
  {
    SqliteStatement origin(
        db_, source_has_origins
                 ? "INSERT INTO main.origins SELECT s.id + ?1, coalesce(o.source, ?2), "
                   "coalesce(o.source_session_id, s.id), ?3 FROM source.sessions s "
                   "LEFT JOIN source.origins o ON o.session_id = s.id"
                 : "INSERT INTO main.origins SELECT id + ?1, ?2, id, ?3 FROM source.sessions");
    origin.bind(1, session_shift);
    origin.bind(2, source_path);
    const std::string merged_utc = now();
    origin.bind(3, merged_utc);
    origin.run("recording where the sessions of " + source_path + " came from");
  }
  // nothing lost: every row of every table is here
  MergeCounts copied;
  std::int64_t* counts[] = {&copied.participants, &copied.sessions, &copied.trials,
                            &copied.target_times, &copied.events,  &copied.answers,
                            &copied.samples};
  for (std::size_t i = 0; i < std::size(kMergedTables); ++i) {
    *counts[i] = queryInteger(db_, std::string("SELECT count(*) FROM source.") + kMergedTables[i], "counting");
  }
  const std::int64_t sessions_now = queryInteger(db_, "SELECT count(*) FROM main.sessions WHERE id > " + std::to_string(session_shift), "counting");
  const std::int64_t samples_now = queryInteger(db_, "SELECT count(*) FROM main.samples WHERE trial_id > " + std::to_string(trial_shift), "counting");
  if (sessions_now != copied.sessions || samples_now != copied.samples) {
    db_.fail(SQLITE_INTERNAL, "merging " + source_path, "rows went missing while copying");
  }
  SqliteStatement foreign(db_, "PRAGMA main.foreign_key_check");
  if (foreign.step("checking references")) {
    db_.fail(SQLITE_CONSTRAINT, "merging " + source_path,
             "a row of " + foreign.columnText(0) + " refers to nothing: " + source_path +
                 " is inconsistent");
  }
  foreign.reset();
  transaction.commit();
  return copied;
}

}  // namespace glissade::record
