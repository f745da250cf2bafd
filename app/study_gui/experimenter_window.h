// The experimenter's window of the study app: the participant, the progress through the
// session's steps, the condition's mode (which the participant is not shown), the trial's
// measures, the controls (pause, continue, end the practice, abort or repeat the trial with a
// reason, abort the session) and the session's log. Drawn from what the frame shows; the
// controls used come back as requests for the session's driver to carry out after the frame.
#pragma once

#include <deque>
#include <string>
#include <vector>

#include "gui/control_loop.h"
#include "gui/gl_window.h"
#include "study/study_session.h"
#include "study/trial_recorder.h"

namespace glissade {

// What the experimenter's window keeps from one frame to the next: the reason being typed.
struct ExperimenterWindowState {
  char reason[256] = "";
};

// What the experimenter's window shows in one frame.
struct ExperimenterFrame {
  const study::StudySession* session = nullptr;
  const study::TrialRecorder* trial = nullptr;  // the trial being recorded, if any
  std::string study;             // the protocol's name
  std::string participant;       // the participant's id
  std::string database;          // the study database's path
  std::string recording_error;   // the record failed: why ("" while it works)
  bool running = false;          // a control loop runs (free practice or a trial)
  bool paused = false;           // the experimenter paused it
  double control_rate = 0.0;     // its scene's rate [Hz]
  ControlStats stats;            // its timing
  const std::vector<int>* answers = nullptr;  // the questionnaire's, 0: not yet answered
  std::string input;             // what drives the arm, in words
  int trials_recorded = 0;       // in this run of the app
  const std::deque<std::string>* log = nullptr;  // the session's last lines
  std::string screenshot;  // a PNG of this frame to write (the last one), if not empty
  std::string screen_png;  // the step's screen to write (--screens), if not empty
};

// The controls the experimenter used in a frame, in the order they are carried out.
struct ExperimenterRequests {
  bool toggle_pause = false;   // Pause / Resume
  bool next_step = false;      // Continue, from the instructions
  bool end_practice = false;   // End practice
  bool abort_trial = false;    // Abort trial, with `reason`
  bool repeat_trial = false;   // Repeat trial, with `reason`
  std::string reason;          // typed for the abort or the repeat
  bool abort_session = false;  // Abort the session
};

// Draws `frame` into `window` with its ImGui layer `ui` and shows it; the reason typed stays in
// `state`. Returns the controls used (none while the window is minimised).
ExperimenterRequests drawExperimenterWindow(const GlWindow& window, const ImGuiLayer& ui,
                                            const ExperimenterFrame& frame,
                                            ExperimenterWindowState* state);

}  // namespace glissade
