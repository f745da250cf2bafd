// Read-only queries over a whole study database, for its analysis: every participant, every
// session, the recorded trials with whose they are, every answer and a session's protocol text.
// StudyDatabase answers per participant or per session and opens the file for writing; the
// analysis reads the whole study at once, and must not change, lock for long or create the
// file it is given (it may be a copy on a read-only disk, or a study still running).
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "record/sqlite_handles.h"
#include "record/study_database.h"

namespace glissade::record {

// A recorded (not practice) trial together with the participant whose session holds it.
struct RecordedTrial {
  std::string participant_id;
  Trial trial;  // trial.start.session_id is its session
};

// A study database opened read-only. Every query reads the committed state at the time of the
// call (a study still running elsewhere is seen as of its last commit). The database file is
// never written; as with any read-only connection to a WAL database, SQLite may leave an empty
// -wal and a -shm file beside it, which the next writer takes over.
class StudyQuery {
 public:
  // Opens `path` read-only. Throws RecordError naming the file if it does not exist or cannot
  // be read (SQLITE_CANTOPEN), is not an SQLite file or not a study database (SQLITE_NOTADB,
  // also for an empty file) or was written by another schema version.
  explicit StudyQuery(const std::string& path);

  const std::string& path() const { return db_.path(); }

  // Returns every participant, by id.
  std::vector<Participant> participants();
  // Returns every session, by id (the order they were started in).
  std::vector<Session> sessions();
  // Returns every recorded trial (practice = 0) whatever its state, by session and then in the
  // order the trials were started.
  std::vector<RecordedTrial> recordedTrials();
  // Returns the recorded trials in state `completed`, in the order of recordedTrials().
  std::vector<RecordedTrial> completedTrials();
  // Returns the answers of every session, by session, part, condition and item.
  std::vector<Answer> answers();
  // Returns the protocol text the session was started with ("" if none was stored); throws
  // std::invalid_argument if there is no such session.
  std::string protocolText(std::int64_t session_id);

 private:
  std::vector<RecordedTrial> readTrials(const char* sql);

  SqliteConnection db_;
};

}  // namespace glissade::record
