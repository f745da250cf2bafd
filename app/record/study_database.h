// The crash-safe record of a user study: one SQLite database per study, holding its
// participants, sessions, trials, target times, events, questionnaire answers and samples.
//
// Every call commits before it returns (samples in batches, see sample_writer.h), in WAL mode
// with synchronous=NORMAL: a crash of the program (kill -9, a segfault) loses nothing that was
// committed, and a power loss may lose the last commits but never corrupts the file. A session
// still `running` when the database is opened again was cut short that way;
// findInterruptedSession() marks it and says where to resume.
//
// The schema (version kSchemaVersion, in PRAGMA user_version; PRAGMA application_id is
// kApplicationId), foreign keys enforced:
//   participants (id TEXT PRIMARY KEY as typed, created_utc, note)
//   sessions     (id, participant_id, protocol_name, protocol_hash, protocol_text,
//                 started_utc, ended_utc, state: running|completed|aborted|interrupted)
//   trials       (id, session_id, part, condition, mode, practice 0|1, repetition, ordinal,
//                 replaces_trial_id, started_utc, ended_utc, started_sim, ended_sim [s],
//                 state: running|completed|aborted|interrupted|repeated, reason,
//                 completion_time [s], contacts, activations, stuck_time [s],
//                 path_length [m], stroop_score), at most one running trial per session and
//                 one trial per ordinal that is not `repeated`
//   target_times (trial_id, target, name, time [s])
//   events       (id, trial_id, t [s], kind, detail: JSON text)
//   answers      (session_id, part, condition, item, value INTEGER, answered_utc)
//   samples      (trial_id, tick, t [s], q1..q8 [rad], user_vx..user_wz and exec_vx..exec_wz
//                 [m/s, rad/s], ee_x, ee_y, ee_z [m], min_clearance [m], status, mode)
//   origins      (session_id, source, source_session_id, merged_utc): only in a database that
//                 mergeFrom made, where each session came from
// Wall-clock times are ISO 8601 UTC with milliseconds ("2024-05-01T09:30:00.250Z"); sim times
// are the simulation's clock [s]. Samples keep the joint positions in 8 nullable columns
// q1..q8 (the engine's kMaxDof, numbered like trace.csv and the robot files' joint_1...), NULL
// past the robot's dof, and the twists in 6 nullable columns each, NULL past the task dimension:
// plain columns that R and pandas read without parsing, and no allocation per sample. Every
// double reads back as itself, except that SQLite stores -0.0 as 0.0, and NaN as NULL (so a
// NaN state is recorded as missing, never refused: a sample's columns other than trial_id,
// tick, t, status and mode are nullable).
//
// One process writes a database at a time: opening one that another process has open is
// refused at once, naming that process (writer_lock.h). A StudyDatabase and its SampleWriters
// are used from one thread.
#pragma once

#include <cstdint>
#include <functional>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "record/record_error.h"
#include "record/sample.h"
#include "record/sqlite_handles.h"
#include "record/writer_lock.h"

namespace glissade::record {

// PRAGMA application_id of a study database ("glsd"): any other SQLite file is refused.
inline constexpr std::int32_t kApplicationId = 0x676c7364;
// PRAGMA user_version of the schema this code writes.
inline constexpr int kSchemaVersion = 1;

// Where a session stands.
enum class SessionState { kRunning, kCompleted, kAborted, kInterrupted };
// Where a trial stands; kRepeated: replaced by a later trial (see repeatTrial).
enum class TrialState { kRunning, kCompleted, kAborted, kInterrupted, kRepeated };

// Returns the name stored in the database: "running", "completed", ...
const char* toString(SessionState state);
const char* toString(TrialState state);
// Reads a stored name; false if `name` is none of them.
bool parseSessionState(std::string_view name, SessionState* state);
bool parseTrialState(std::string_view name, TrialState* state);

// A participant, by the id the experimenter types (e.g. "P07").
struct Participant {
  std::string id;           // non-empty, no leading or trailing white space
  std::string created_utc;  // when first added, ISO 8601 UTC
  std::string note;
};

// What a session is started with.
struct SessionStart {
  std::string participant_id;
  std::string protocol_name;  // e.g. "ch3-within"
  std::string protocol_hash;  // e.g. the SHA-256 of protocol_text, in hex (the caller's)
  std::string protocol_text;  // the protocol file as run, so that the record stands alone
};

// A session as stored.
struct Session {
  std::int64_t id = 0;
  SessionStart start;
  std::string started_utc;
  std::string ended_utc;  // empty while running or when interrupted
  SessionState state = SessionState::kRunning;
};

// What a trial is started with: its place in the protocol.
struct TrialStart {
  std::int64_t session_id = 0;
  int part = 0;           // index of the protocol's part
  std::string condition;  // e.g. "shared-control"
  std::string mode;       // filter mode, e.g. "trtr"
  bool practice = false;
  int repetition = 0;     // which repetition of the condition within the part, from 0
  int ordinal = 0;        // position in the session's planned sequence, from 0
  double started_sim = 0.0;  // simulation time at the start [s]
};

// What a finished trial measured.
struct TrialMetrics {
  std::optional<double> completion_time;  // time to the last target [s]; none if not reached
  int contacts = 0;                       // contact onsets with protected obstacles
  int activations = 0;                    // limitation activations
  double stuck_time = 0.0;                // time the filter reported stuck [s]
  double path_length = 0.0;               // end-effector path length [m]
  std::optional<double> stroop_score;     // the secondary task's score, if it ran
};

// A trial as stored.
struct Trial {
  std::int64_t id = 0;
  TrialStart start;
  std::int64_t replaces_trial_id = 0;  // the trial this one repeats, 0 if none
  std::string started_utc;
  std::string ended_utc;              // empty while running or when interrupted
  std::optional<double> ended_sim;    // [s]; for an interrupted trial its last sample's t
  TrialState state = TrialState::kRunning;
  std::string reason;                 // why it was aborted or repeated
  std::optional<TrialMetrics> metrics;  // present once finished (completed or aborted)
};

// The time a target was reached in a trial.
struct TargetTime {
  int target = 0;    // index in the task
  std::string name;  // the target's name in the scene
  double time = 0.0; // [s] since the trial started
};

// Something that happened during a trial.
struct Event {
  double t = 0.0;      // simulation time [s]
  std::string kind;    // contact, activation, gamepad_detached, stroop_word, pause, abort, ...
  std::string detail;  // a JSON text, "{}" when there is nothing more to say
};

// One questionnaire answer.
struct Answer {
  std::int64_t session_id = 0;
  int part = 0;
  std::string condition;  // the condition it rates; empty for a part-level questionnaire
  std::string item;       // the item's id, e.g. "nasa_tlx.effort"
  std::int64_t value = 0;
  std::string answered_utc;  // set by recordAnswer
};

// A trial's place, as findInterruptedSession reports it.
struct TrialPosition {
  std::int64_t trial_id = 0;
  int part = 0;
  std::string condition;
  int ordinal = 0;
};

// Where an interrupted session stopped.
struct ResumePoint {
  std::int64_t session_id = 0;
  std::optional<TrialPosition> last_completed;  // the session's latest completed trial
  std::optional<TrialPosition> interrupted;     // the trial cut short, to be repeated
};

// The rows mergeFrom copied, by table.
struct MergeCounts {
  std::int64_t participants = 0, sessions = 0, trials = 0, target_times = 0, events = 0,
               answers = 0, samples = 0;
};

// Settings of a StudyDatabase.
struct StudyDatabaseOptions {
  // The wall clock: seconds since 1970-01-01 UTC; the system clock when empty.
  std::function<double()> wall_clock;
  // The most pages the file may grow to (PRAGMA max_page_count; 4096 bytes each), 0 for no
  // limit; past it writes fail with SQLITE_FULL as on a full disk.
  std::int64_t max_pages = 0;
  // How long a write waits for another connection's lock [s].
  double busy_timeout = 5.0;
};

// One study's database, open for reading and writing. Bad arguments (an unknown id, a trial
// that is not running, a detail that is not JSON) throw std::invalid_argument naming them;
// a file that cannot be opened or written throws RecordError.
class StudyDatabase {
 public:
  // Opens `path`, creating the file and the schema if it does not exist. Throws RecordError
  // naming the file if another process has it open (and who), if it cannot be opened for
  // writing (SQLITE_CANTOPEN, SQLITE_READONLY), is not a study database or was written by a
  // newer schema.
  explicit StudyDatabase(const std::string& path, StudyDatabaseOptions options = {});

  const std::string& path() const { return db_.path(); }

  // Adds a participant; throws std::invalid_argument if the id exists or is malformed.
  void addParticipant(const std::string& id, const std::string& note = "");
  // Returns the participant `id`, if there is one.
  std::optional<Participant> participant(const std::string& id);
  // Returns every participant, in the order they were added.
  std::vector<Participant> participants();

  // Starts a running session and returns its id.
  std::int64_t startSession(const SessionStart& start);
  // Ends a running session as kCompleted or kAborted; its trials must be finished.
  void endSession(std::int64_t session_id, SessionState state);
  // Returns the session `id`; throws std::invalid_argument if there is none.
  Session session(std::int64_t session_id);
  // Returns the participant's sessions, oldest first.
  std::vector<Session> sessions(const std::string& participant_id);

  // Looks for a session of the participant cut short by a crash: marks every session of theirs
  // still `running` (other than those started or resumed through this object) as interrupted,
  // with its running trial, whose ended_sim becomes its last sample's t. Returns where the
  // participant's latest session stopped if it is interrupted, else nothing.
  std::optional<ResumePoint> findInterruptedSession(const std::string& participant_id);
  // Sets an interrupted session running again, to go on from its ResumePoint.
  void resumeSession(std::int64_t session_id);

  // Starts a running trial in a running session and returns its id.
  std::int64_t startTrial(const TrialStart& start);
  // Finishes a running trial as kCompleted or kAborted (`reason` says why it was aborted).
  void finishTrial(std::int64_t trial_id, TrialState state, double ended_sim,
                   const TrialMetrics& metrics, const std::string& reason = "");
  // Repeats a trial of a running session: marks it kRepeated with `reason` (required) and
  // starts a new running trial in the same place (part, condition, mode, practice, repetition,
  // ordinal), replacing it, at `started_sim`. Returns the new trial's id.
  std::int64_t repeatTrial(std::int64_t trial_id, const std::string& reason, double started_sim);
  // Returns the trial `id`; throws std::invalid_argument if there is none.
  Trial trial(std::int64_t trial_id);
  // Returns the session's trials in the order they were started.
  std::vector<Trial> trials(std::int64_t session_id);

  // Records when a target of a trial was reached.
  void addTargetTime(std::int64_t trial_id, const TargetTime& target_time);
  std::vector<TargetTime> targetTimes(std::int64_t trial_id);

  // Records an event of a trial; `detail` must be JSON (empty means "{}").
  void addEvent(std::int64_t trial_id, const Event& event);
  // Returns the trial's events in the order they were recorded.
  std::vector<Event> events(std::int64_t trial_id);

  // Records an answer, replacing an earlier answer to the same item (session, part, condition,
  // item): the questionnaire may be shown again after a resume.
  void recordAnswer(const Answer& answer);
  // Returns the session's answers by part, condition and item.
  std::vector<Answer> answers(std::int64_t session_id);

  // Returns the trial's samples by tick; their status and mode point into this object.
  std::vector<Sample> samples(std::int64_t trial_id);
  std::int64_t sampleCount(std::int64_t trial_id);

  // Appends another study database (a shard's, another site's) in one transaction: its
  // participants, sessions, trials, target times, events, answers and samples under new ids
  // (the same rows otherwise, the wall-clock times included), and where each session came from
  // in the table origins (session_id, source, source_session_id, merged_utc; a merged source's
  // origins carried on). Throws RecordError naming the source, with nothing written, if it is
  // not a study database of this schema, if a process is writing it, or if one of its
  // participants is already here (a participant's sessions are never mixed).
  MergeCounts mergeFrom(const std::string& source_path);

  // Returns the first value a pragma answers, e.g. pragma("journal_mode") == "wal",
  // pragma("integrity_check") == "ok"; `name` is a pragma's name, nothing else.
  std::string pragma(std::string_view name);

 private:
  friend class SampleWriter;

  std::string now();  // the wall clock, ISO 8601 UTC
  std::string runPragma(const std::string& pragma);  // "name" or "name=value"
  void createSchema();
  TrialState trialState(std::int64_t trial_id);
  SessionState sessionState(std::int64_t session_id);

  StudyDatabaseOptions options_;
  std::optional<WriterLock> lock_;  // taken before the first write, released after closing
  SqliteConnection db_;
  std::vector<std::int64_t> own_sessions_;  // running through this object: not interrupted
  NameTable names_;                         // status and mode of read-back samples
};

}  // namespace glissade::record
