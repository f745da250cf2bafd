#include "study_gui/automatic_experimenter.h"

#include <algorithm>
#include <optional>
#include <utility>

#include "glissade/io/input_error.h"
#include "study/protocol.h"

namespace glissade {

void AutomaticExperimenter::restart() {
  word_ = -1;
  answer_at_ = -1.0;
}

void AutomaticExperimenter::act(study::StudySession* session, study::TrialRecorder* trial,
                                std::size_t items, double in_step) {
  // read, answer and rate as a stated model would
  const study::SessionStep& step = session->step();
  if (step.kind == study::SessionStepKind::kInstructions && in_step > 0.5) session->next();
  if (step.kind == study::SessionStepKind::kQuestionnaire && in_step > 0.5) {
    // the scale's middle for every item
    session->submitAnswers(std::vector<int>(items, (session->protocol().questionnaire->scale_points + 1) / 2));
  }
  if (answers_stroop_ && trial != nullptr && trial->stroop() && trial->stroop()->current()) {
    // the ink, 0.6 s after the word is shown (or half its time on the screen)
    const study::StroopWord& w = *trial->stroop()->current();
    if (w.number != word_) {
      word_ = w.number;
      answer_at_ = trial->time() + std::min(0.6, 0.5 * trial->stroop()->task().interval_s);
    }
    if (answer_at_ >= 0.0 && trial->time() >= answer_at_) {
      trial->stroopAnswer(w.ink);
      answer_at_ = -1.0;
    }
  }
}

ExperimenterScriptPlayer::ExperimenterScriptPlayer(std::vector<study::ExperimenterAction> actions)
    : actions_(std::move(actions)), fired_(actions_.size(), false) {}

ExperimenterScriptPlayer ExperimenterScriptPlayer::load(const std::string& path,
                                                        const study::StudySession& session) {
  std::vector<study::ExperimenterAction> actions = study::loadExperimenterScript(path);
  for (const study::ExperimenterAction& a : actions) {
    if (a.kind != study::ExperimenterActionKind::kKey) continue;
    // the part of the trial it keys in, and its Stroop task's colours
    const study::StudyPart* part = nullptr;
    for (const study::SessionStep& s : session.steps()) {
      if (s.kind == study::SessionStepKind::kTrial && s.ordinal == a.trial) part = &session.protocol().parts[s.part];
    }
    const auto& stroop = part != nullptr ? part->stroop : std::nullopt;
    if (!stroop || std::find(stroop->colours.begin(), stroop->colours.end(), a.colour) == stroop->colours.end()) {
      throw InputError(a.file, a.line, "colour", a.colour,
                       "a colour of the Stroop task of trial " + std::to_string(a.trial) + "'s part");
    }
  }
  return ExperimenterScriptPlayer(std::move(actions));
}

ExperimenterScriptPlayer::Due ExperimenterScriptPlayer::play(const study::TrialRecorder* trial,
                                                             int ordinal) {
  Due due;
  // a scripted pause over
  if (paused_ && Clock::now() >= resume_at_) {
    paused_ = false;
    due.resume = true;
  }
  // the actions whose time has come, up to a pause, an abort or a repeat
  for (std::size_t i = 0; i < actions_.size(); ++i) {
    if (trial == nullptr || paused_) return due;
    const study::ExperimenterAction& a = actions_[i];
    if (fired_[i] || a.trial != ordinal || trial->time() < a.t - 1e-9) continue;
    fired_[i] = true;
    due.actions.push_back(a);
    switch (a.kind) {
      case study::ExperimenterActionKind::kPause:
        paused_ = true;
        resume_at_ = Clock::now() + std::chrono::microseconds(static_cast<long>(a.for_s * 1e6));
        break;
      case study::ExperimenterActionKind::kKey:
        break;
      case study::ExperimenterActionKind::kAbort:
      case study::ExperimenterActionKind::kRepeat:
        return due;
    }
  }
  return due;
}

}  // namespace glissade
