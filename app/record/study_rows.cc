#include "record/study_rows.h"

namespace glissade::record {

const char* const kTrialColumns =
    "trials.id, trials.session_id, trials.part, trials.condition, trials.mode, trials.practice, "
    "trials.repetition, trials.ordinal, trials.started_sim, trials.replaces_trial_id, "
    "trials.started_utc, trials.ended_utc, trials.ended_sim, trials.state, trials.reason, "
    "trials.completion_time, trials.contacts, trials.activations, trials.stuck_time, "
    "trials.path_length, trials.stroop_score";

const char* const kSessionColumns =
    "id, participant_id, protocol_name, protocol_hash, protocol_text, started_utc, ended_utc, "
    "state";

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

Trial readTrial(const SqliteStatement& q, int first) {
  Trial t;
  t.id = q.columnInt(first + 0);
  t.start.session_id = q.columnInt(first + 1);
  t.start.part = static_cast<int>(q.columnInt(first + 2));
  t.start.condition = q.columnText(first + 3);
  t.start.mode = q.columnText(first + 4);
  t.start.practice = q.columnInt(first + 5) != 0;
  t.start.repetition = static_cast<int>(q.columnInt(first + 6));
  t.start.ordinal = static_cast<int>(q.columnInt(first + 7));
  t.start.started_sim = q.columnDouble(first + 8);
  t.replaces_trial_id = q.columnOptionalInt(first + 9).value_or(0);
  t.started_utc = q.columnText(first + 10);
  t.ended_utc = q.columnText(first + 11);
  t.ended_sim = q.columnOptionalDouble(first + 12);
  parseTrialState(q.columnText(first + 13), &t.state);
  t.reason = q.columnText(first + 14);
  // the metrics are written together: contacts stands for all of them
  if (!q.isNull(first + 16)) {
    TrialMetrics m;
    m.completion_time = q.columnOptionalDouble(first + 15);
    m.contacts = static_cast<int>(q.columnInt(first + 16));
    m.activations = static_cast<int>(q.columnInt(first + 17));
    m.stuck_time = q.columnDouble(first + 18);
    m.path_length = q.columnDouble(first + 19);
    m.stroop_score = q.columnOptionalDouble(first + 20);
    t.metrics = m;
  }
  return t;
}

}  // namespace glissade::record
