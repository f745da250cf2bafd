// `glissade study PROTOCOL --participant ID`: the desktop app in study mode. Two windows on one
// OpenGL context: the participant's (the arm, the condition's label but never its mode, the
// instructions, the Stroop word in its ink, the questionnaire) and the experimenter's (the
// participant, the progress, the condition's mode, the trial's measures, pause, abort or repeat
// a trial with a reason, the keys for the Stroop answers). The control loop runs each trial on
// its own thread; the ticks are recorded from the main thread (TrialRecorder), so a slow
// database commit never delays a tick. Quitting, or a crash, leaves the session to resume.
#pragma once

#include <string>

#include <nlohmann/json.hpp>

namespace glissade {

struct StudyGuiOptions {
  std::string protocol;          // the protocol file
  std::string db;                // the study database
  std::string participant;       // the participant's id
  int order_row = -1;            // the row of the condition orders; -1: by enrolment
  unsigned seed = 1;             // the Stroop words' (and the synthetic operator's) seed
  int decimation = 1;            // record every k-th tick (1: all, needed to replay)
  bool kinematic = false;        // exact integration instead of dynamics
  double timeout = 300.0;        // a trial not done by then is aborted [s]
  std::string mapping;           // pad mapping file (default: assets/input/default.yaml)
  std::string controller_db;     // an SDL game controller database
  // The synthetic operator drives and an automatic experimenter answers for the participant
  // (instructions, Stroop words, questionnaire): a demo, and the app's test in CI. The app
  // quits when the session is over.
  bool synthetic_operator = false;
  // A CSV driving SDL's virtual game controller (input/virtual_gamepad_script.h) in each
  // practice and trial, its time restarting with each; the loop then runs in lock-step with its
  // rows, each taking effect at its own tick. An automatic experimenter answers as with the
  // synthetic operator, and the app quits when the session is over. Tests and CI (a pad
  // unplugged mid-trial).
  std::string virtual_gamepad;
  // Experimenter actions to play (study/experimenter_script.h); with it, the Stroop answers
  // are the script's only.
  std::string experimenter_script;
  int width = 1280, height = 720;  // the participant's window [px]
  bool vsync = true;
  int msaa = -1;
  std::string screenshot;               // PNG of the participant's last frame, on exit
  std::string experimenter_screenshot;  // PNG of the experimenter's last frame, on exit
  // A directory for both windows' screens at each step (stepNN-KIND-participant.png and
  // -experimenter.png), taken once the step shows what it is for: what participants see, for a
  // protocol's documentation.
  std::string screens;
  // The most pages (4 KiB) the database may grow to, 0 for no limit: past it every write fails
  // as on a full disk (to rehearse one).
  long long db_max_pages = 0;
};

// Runs the session until it is over and the windows close (or, with the synthetic operator,
// until it is over). Returns what was done: the session, its state ("completed", "aborted",
// or "open" when left to resume) and the trials recorded. Throws InputError for bad arguments
// or files, RecordError when the database cannot be opened.
nlohmann::json runStudyGui(const StudyGuiOptions& options);

}  // namespace glissade
