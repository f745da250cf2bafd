// `glissade study PROTOCOL`: a study session. With --participant ID, the app's study mode
// (gui/study_gui.h) runs the participant's session; with --synthetic N, N synthetic
// participants run the protocol headless into the database.
#pragma once

#include <string>

#include <nlohmann/json.hpp>

namespace glissade {

struct StudyOptions {
  std::string protocol;     // a file, or a name in assets/studies/
  std::string db;           // the study database (default: PROTOCOL_NAME.sqlite here)
  std::string participant;  // a person's id (GUI study mode)
  int synthetic = 0;        // synthetic participants to run headless
  unsigned seed = 1;
  int first_participant = 1;
  std::string shard;  // "K/N" with --synthetic: only shard K of N of the participants
  int decimation = 1;       // keep every k-th tick as a sample (1: all, needed for replay)
  bool kinematic = false;
  double timeout = 180.0;   // a trial not done by then is aborted [s]
  // the app's study mode (--participant)
  int order_row = -1;       // the row of the condition orders; -1: by enrolment
  bool synthetic_operator = false;  // the synthetic operator drives (a demo; CI)
  std::string experimenter_script;  // experimenter actions to play
  std::string virtual_gamepad;      // a scripted virtual game controller drives the trials
  std::string mapping, controller_db;
  int width = 1280, height = 720;
  bool vsync = true;
  int msaa = -1;
  std::string screenshot, experimenter_screenshot, screens;
  long long db_max_pages = 0;  // rehearse a full disk past this many pages
};

// Runs the study and returns a summary; InputError for bad arguments or files.
nlohmann::json runStudy(const StudyOptions& options);

// Resolves a protocol argument: an existing file, or a name in assets/studies/.
std::string resolveProtocolPath(const std::string& name_or_path);

}  // namespace glissade
