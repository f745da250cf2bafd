// The results of a user study per participant, part and condition, read from its database:
// what a study's tables, figures and tests are computed from.
//
// Which trials count. Only recorded trials (not practice) in state `completed` give values. A
// trial the experimenter repeated is in state `repeated` and its replacement stands in its place
// (study_database.h, repeatTrial), so a repeated trial counts once, by its last run. An aborted
// or interrupted trial gives no value: when a participant has no completed trial of a condition
// the condition is a missing value for them (never a zero, never a time-out), and they drop out
// of the paired tests of that condition. When a part runs a condition several times (the
// protocol's `trials`), the participant's value is the mean over their completed trials of it;
// a completed trial without a completion time (the last target not reached) adds nothing to
// the time but counts for the contacts. Trials are pooled over all of a participant's sessions.
//
// Which part a trial belongs to. The database keys a trial by the index of its part in the
// session's protocol; the protocol text stored with the session names that part and lists its
// conditions and the questionnaire's items in order. Parts are matched across sessions by name;
// a session whose protocol text is missing or unreadable names its parts "part-<index>", and
// conditions or items the protocol does not list come after its own, sorted by name.
#pragma once

#include <optional>
#include <string>
#include <vector>

namespace glissade::analysis {

// One participant's result under one condition of a part. An empty optional is a missing value.
struct ConditionResult {
  std::optional<double> completion_time;  // mean over the completed trials [s]
  std::optional<double> contacts;         // mean contact onsets per completed trial
  std::optional<double> stroop_score;     // mean Stroop score (mistakes) where the task ran
  std::vector<std::optional<double>> likert;  // per item of PartResults::items (a mean if the
                                              // item was answered in several sessions)
  int completed_trials = 0;  // completed recorded trials used
  int timed_trials = 0;      // of them, those with a completion time
  int unfinished_trials = 0; // aborted or interrupted recorded trials (missing values)
  int repeated_trials = 0;   // recorded trials replaced by a repetition
};

// The results of one part: a participants x conditions table.
struct PartResults {
  std::string name;                       // the protocol's part name
  std::vector<std::string> conditions;    // in the protocol's order; the first is the reference
  std::vector<std::string> items;         // questionnaire items answered, in the protocol's order
  std::vector<std::string> participants;  // every participant with a recorded trial or an
                                          // answer in the part, by id
  std::vector<std::vector<ConditionResult>> cells;  // [participant][condition]
};

// The results of a whole study.
struct StudyResults {
  std::string path;           // the database read
  std::string protocol_name;  // of the first session ("" if none)
  int scale_points = 7;       // of the Likert questionnaire (the protocol's; 7 if it has none)
  std::vector<PartResults> parts;  // in the first protocol's order, parts with data only
  int participants = 0;            // in the database
  int sessions = 0;                // in the database
  // What a reader of the results must know and the tables do not show: other protocols,
  // unreadable protocol texts, answers without a condition, parts without data.
  std::vector<std::string> notes;
};

// Reads the results of the study in the database at `db_path`. Throws InputError naming the
// file when it cannot be read, is not a study database, or holds no completed recorded trial.
StudyResults loadStudyResults(const std::string& db_path);

// The index of `condition` in `part.conditions`, or -1.
int conditionIndex(const PartResults& part, const std::string& condition);

}  // namespace glissade::analysis
