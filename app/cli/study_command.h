// `glissade study PROTOCOL`: a study session. With --participant ID, the app's study mode
// (gui/study_gui.h) runs the participant's session; with --synthetic N, N synthetic
// participants run the protocol headless into the database.
#pragma once

#include <string>
#include <vector>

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
  bool synthetic_operator = false;  // --operator given: the synthetic operator drives (a demo; CI)
  // --operator's value: "" (none given), "pursuit" or "human"; with --synthetic it picks the
  // synthetic participants' operator model (default pursuit)
  std::string operator_kind;
  std::vector<std::string> human;  // NAME=VALUE settings of the human model's nominal person
  std::string experimenter_script;  // experimenter actions to play
  std::string virtual_gamepad;      // a scripted virtual game controller drives the trials
  std::string mapping, controller_db;
  int width = 1280, height = 720;
  bool vsync = true;
  int msaa = -1;
  std::string screenshot, experimenter_screenshot, screens;
  long long db_max_pages = 0;  // rehearse a full disk past this many pages
  // the power analysis (--power): the synthetic study at each size, seeds seed, seed + 1, ...
  bool power = false;
  std::vector<int> power_participants;  // --participants 8,13,20,30
  int power_seeds = 10;                 // --seeds K
};

// Runs the study and returns a summary; InputError for bad arguments or files.
nlohmann::json runStudy(const StudyOptions& options);

// Runs the power analysis of --power (cli/study_power.h) into --db (a directory; default
// PROTOCOL_NAME-power), writes power.json there and returns the table to print.
std::string runStudyPowerCommand(const StudyOptions& options);

// Resolves a protocol argument: an existing file, or a name in assets/studies/.
std::string resolveProtocolPath(const std::string& name_or_path);

}  // namespace glissade
