// What the participant is shown at each step of a session: only what the protocol allows. The
// condition is named by its label ("Condition B"), never by its mode or its identifier, unless
// the part reveals the mode (as the thesis did not: participants were not told which algorithm
// was on). The GUI draws this; a test reads it.
#pragma once

#include <optional>
#include <string>

#include "study/stroop_palette.h"
#include "study/study_session.h"
#include "study/trial_recorder.h"

namespace glissade::study {

// The Stroop word on the screen: the colour it spells, drawn in another's ink.
struct StroopDisplay {
  std::string word;  // upper case, e.g. "RED"
  StroopInk ink;
};

// What the app knows beside the session, for the participant's screen.
struct ParticipantContext {
  const TrialRecorder* trial = nullptr;  // the trial being recorded, if any
  double practice_left = 0.0;            // free practice: time left [s]
  bool paused = false;                   // the experimenter paused
  bool pad_connected = true;
};

// One screen of the participant's view.
struct ParticipantScreen {
  std::string heading;  // "Condition B", "Instructions", "Questionnaire", "Thank you", ...
  std::string status;   // a line under it: the target, the practice time left, "Paused"
  std::string text;     // instructions, or what to do now
  std::string prompt;   // how to go on ("Press A to continue"), "" where nothing is asked
  bool scene = false;   // the arm's 3-D view is shown
  std::optional<StroopDisplay> stroop;
};

// How the participant knows the condition: "Condition B", or with the part's reveal_mode
// "Condition B (TR-TR)".
std::string participantConditionName(const StudyPart& part, const StudyCondition& condition);

// The participant's screen at the session's current step.
ParticipantScreen participantScreen(const StudySession& session, const ParticipantContext& context);

}  // namespace glissade::study
