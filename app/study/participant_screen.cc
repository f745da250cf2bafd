#include "study/participant_screen.h"

#include <algorithm>
#include <cctype>
#include <cmath>

namespace glissade::study {
namespace {

std::string upper(std::string s) {
  for (char& c : s) c = static_cast<char>(std::toupper(static_cast<unsigned char>(c)));
  return s;
}

const char* kContinue = "Press A on the gamepad to continue.";

}  // namespace

std::string participantConditionName(const StudyPart& part, const StudyCondition& condition) {
  std::string name = "Condition " + condition.label;
  if (part.reveal_mode) name += std::string(" (") + upper(toString(condition.mode)) + ")";
  return name;
}

ParticipantScreen participantScreen(const StudySession& session, const ParticipantContext& context) {
  ParticipantScreen screen;
  const SessionStep& step = session.step();
  const StudyPart* part = session.part();
  const StudyCondition* condition = session.condition();
  switch (step.kind) {
    case SessionStepKind::kInstructions:
      screen.heading = part != nullptr ? "Instructions: part " + std::to_string(step.part + 1)
                                       : "Welcome";
      screen.text = part != nullptr ? part->instructions : session.protocol().instructions;
      screen.prompt = kContinue;
      break;
    case SessionStepKind::kPractice:
      screen.heading = "Practice: " + participantConditionName(*part, *condition);
      screen.status = std::to_string(static_cast<int>(std::ceil(std::max(0.0, context.practice_left)))) +
                      " s left";
      screen.text = "Get to know this condition: move the arm freely.";
      screen.scene = true;
      break;
    case SessionStepKind::kTrial: {
      screen.heading = participantConditionName(*part, *condition);
      if (step.practice) screen.heading += ": practice run";
      screen.scene = true;
      const TrialRecorder* trial = context.trial;
      if (trial != nullptr) {
        const int reached = static_cast<int>(trial->measures().target_times.size());
        const int n = static_cast<int>(trial->targets().size());
        screen.status = reached < n ? "Target " + std::to_string(reached + 1) + " of " + std::to_string(n)
                                    : "Done";
        screen.text = trial->measures().started ? "" : "Reach the highlighted target. The clock starts when you move.";
        if (trial->stroop() && trial->stroop()->current() && !trial->measures().completed) {
          const StroopWord& w = *trial->stroop()->current();
          const auto& colours = trial->stroop()->task().colours;
          if (const StroopInk* ink = findStroopInk(colours[w.ink])) {
            screen.stroop = StroopDisplay{upper(colours[w.word]), *ink};
          }
        }
      }
      break;
    }
    case SessionStepKind::kQuestionnaire:
      screen.heading = "Questionnaire: " + participantConditionName(*part, *condition);
      screen.text = "Rate each statement about the condition you just used.";
      break;
    case SessionStepKind::kFinished:
      screen.heading = "Thank you";
      screen.text = "The session is over.";
      break;
  }
  if (context.paused) screen.status = "Paused";
  if (!context.pad_connected && screen.scene) {
    screen.status = "The gamepad is unplugged: the arm is halted.";
  }
  return screen;
}

}  // namespace glissade::study
