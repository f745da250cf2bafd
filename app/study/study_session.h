// One participant's session of a study: the walk through the protocol's steps (the
// instructions, each part's conditions in the participant's order, their practice, trials and
// questionnaire) and what it records at the session's level (the participant, the session,
// the answers). A participant whose session was cut short (a crash, kill -9, a power loss) is
// resumed: the trials done before are kept, the interrupted one is repeated in its place, and
// what was answered is not asked again.
//
// The session runs no simulation: the GUI runs each trial on its control thread and the
// synthetic study headless, both recording through a TrialRecorder set up from trialPlan().
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "record/study_database.h"
#include "study/protocol.h"
#include "study/trial_recorder.h"

namespace glissade::study {

// What a step asks of the participant.
enum class SessionStepKind {
  kInstructions,   // read the protocol's (part -1) or a part's instructions
  kPractice,       // free manipulation under a condition for `duration` (not recorded)
  kTrial,          // a recorded run of the task (practice ones marked so)
  kQuestionnaire,  // rate the condition just done
  kFinished,       // the session is over
};

// "instructions", "practice", "trial", "questionnaire" or "finished".
const char* toString(SessionStepKind kind);

// One step of the session's plan.
struct SessionStep {
  SessionStepKind kind = SessionStepKind::kFinished;
  int part = -1;         // index into the protocol's parts; -1 for the protocol's instructions
  int condition = -1;    // index into the part's conditions (practice, trial, questionnaire)
  bool practice = false; // kTrial: a practice run of the task
  int repetition = 0;    // kTrial: which run of the condition (practice runs counted apart)
  int ordinal = -1;      // kTrial: position in the session's sequence of trials, from 0
  double duration = 0.0; // kPractice [s]
  std::optional<record::Trial> kept;  // kTrial: recorded before an interruption, kept
};

struct StudySessionOptions {
  std::string participant;  // the id the experimenter types
  std::string note;         // stored with a new participant
  // The row of the parts' condition orders (a Latin square's row, the shuffle's participant);
  // -1: the participant's position among the database's participants (the first is row 0).
  int order_row = -1;
  unsigned seed = 1;          // seeds the Stroop words of each trial
  int sample_decimation = 1;  // 1: every control tick is a sample (replay needs it)
  Dynamics dynamics = Dynamics::kMultiBody;
  double trial_timeout = 300.0;  // a trial not done by then is aborted [s]
};

class StudySession {
 public:
  // Enrolls a new participant and starts their session, or resumes the participant's
  // interrupted session. InputError (naming the database and the participant) for a
  // participant whose sessions all ended; std::invalid_argument for a malformed id.
  StudySession(record::StudyDatabase& db, const StudyProtocol& protocol,
               const std::string& protocol_text, const StudySessionOptions& options);

  // The step to do now; kFinished once every step is done.
  const SessionStep& step() const { return steps_[index_]; }
  int stepIndex() const { return index_; }
  int stepCount() const { return static_cast<int>(steps_.size()); }
  const std::vector<SessionStep>& steps() const { return steps_; }
  bool finished() const { return step().kind == SessionStepKind::kFinished; }

  std::int64_t sessionId() const { return session_id_; }
  bool resumed() const { return resumed_; }
  int orderRow() const { return order_row_; }
  const StudyProtocol& protocol() const { return protocol_; }
  const StudySessionOptions& options() const { return options_; }
  // The part and condition of the current step (part -1: the protocol's instructions).
  const StudyPart* part() const;
  const StudyCondition* condition() const;

  // kTrial: where the trial is and how to record it (the repetition of an interrupted trial
  // when it takes that trial's place).
  StudyTrialPlan trialPlan() const;
  // kTrial, kPractice: the setup the condition gives, as recorded and as run.
  nlohmann::json setupJson() const;

  // kQuestionnaire: records one answer per item, in the items' order, each in 1..scale_points
  // (std::invalid_argument otherwise), then moves on.
  void submitAnswers(const std::vector<int>& values);
  // Moves on to the next step (a trial once it is recorded, or kept; instructions read;
  // practice over). After the last the session is ended as completed.
  void next();
  // Ends the session as aborted (the experimenter stops it); the running trial, if any, must be
  // finished first. The session is then finished.
  void abort();

 private:
  record::StudyDatabase& db_;
  StudyProtocol protocol_;
  StudySessionOptions options_;
  std::int64_t session_id_ = 0;
  bool resumed_ = false;
  int order_row_ = 0;
  std::int64_t interrupted_trial_ = 0;  // to be repeated at its ordinal
  int interrupted_ordinal_ = -1;
  std::vector<SessionStep> steps_;
  int index_ = 0;
};

// XXH3-128 of a protocol's text, in hex ("xxh3-128:..."): identifies the version run.
std::string protocolHash(const std::string& text);

}  // namespace glissade::study
