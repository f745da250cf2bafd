// The experimenter the app stands in for. With the synthetic operator or a scripted pad nobody
// sits at the windows: the automatic experimenter answers for the participant (instructions,
// questionnaire, Stroop words). With --experimenter-script the experimenter's actions (pause,
// Stroop keys, abort, repeat) are played from a file at their trial's times, through the code
// the window's buttons and keys call.
#pragma once

#include <chrono>
#include <cstddef>
#include <string>
#include <vector>

#include "study/experimenter_script.h"
#include "study/study_session.h"
#include "study/trial_recorder.h"

namespace glissade {

// Answers for the participant as a stated model would: the instructions read and the
// questionnaire rated (every item at its scale's middle) 0.5 s into their step, and each Stroop
// word's ink keyed 0.6 s after it is shown (or half its time on the screen, if shorter).
class AutomaticExperimenter {
 public:
  // With `answers_stroop` false (a script keys the Stroop answers), the words are left alone.
  explicit AutomaticExperimenter(bool answers_stroop) : answers_stroop_(answers_stroop) {}

  // A new step: no Stroop word seen yet.
  void restart();
  // One frame, `in_step` [s] into the session's current step: goes on from its instructions,
  // submits its questionnaire of `items` items, or keys the Stroop word on the screen of `trial`
  // (the trial being recorded, or null) once due.
  void act(study::StudySession* session, study::TrialRecorder* trial, std::size_t items,
           double in_step);

 private:
  bool answers_stroop_;
  int word_ = -1;            // the number of the Stroop word last seen
  double answer_at_ = -1.0;  // the trial's time its answer is due [s]; < 0: none due
};

// Experimenter actions played from a script (study/experimenter_script.h): each fires once, at
// the first frame its trial's time is at or past its own, in file order. A scripted pause holds
// the actions after it until it ends (`for_s` of wall time).
class ExperimenterScriptPlayer {
 public:
  using Clock = std::chrono::steady_clock;

  // What is due in a frame, in the order it is to be carried out.
  struct Due {
    bool resume = false;  // a scripted pause is over: resume first
    std::vector<study::ExperimenterAction> actions;
  };

  // The actions to play (none: nothing is ever due).
  explicit ExperimenterScriptPlayer(std::vector<study::ExperimenterAction> actions);
  // The script at `path`, checked against the session's plan: every key names a colour of the
  // Stroop task of its trial's part. Throws InputError naming the file and line otherwise.
  static ExperimenterScriptPlayer load(const std::string& path, const study::StudySession& session);

  // The actions due now, in the session's trial of ordinal `ordinal` being recorded by `trial`
  // (null: none is); each is marked done. It stops after a pause, an abort or a repeat.
  Due play(const study::TrialRecorder* trial, int ordinal);

  // True if the script has no action.
  bool empty() const { return actions_.empty(); }

 private:
  std::vector<study::ExperimenterAction> actions_;
  std::vector<bool> fired_;    // the actions done
  bool paused_ = false;        // a scripted pause holds the trial
  Clock::time_point resume_at_{};  // when it ends
};

}  // namespace glissade
