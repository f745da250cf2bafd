// `glissade study PROTOCOL`: a study session. With --synthetic N, N synthetic participants run
// the protocol headless into the database (the GUI's study mode with people is still to come).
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
  int decimation = 1;       // keep every k-th tick as a sample (1: all, needed for replay)
  bool kinematic = false;
  double timeout = 180.0;   // a trial not done by then is aborted [s]
};

// Runs the study and returns a summary; InputError for bad arguments or files.
nlohmann::json runStudy(const StudyOptions& options);

// Resolves a protocol argument: an existing file, or a name in assets/studies/.
std::string resolveProtocolPath(const std::string& name_or_path);

}  // namespace glissade
