// What an experimenter does during a session, written down in advance: pause, abort or repeat
// a trial with a reason, key a Stroop answer. The app's study mode plays it
// with the synthetic operator (--experimenter-script), so that CI exercises every action of the
// experimenter's window through the same code its buttons and keys call.
//
// The file holds a YAML sequence of actions, each at a trial's ordinal and simulated time:
//   actions:
//   - {trial: 0, t: 0.4, action: pause, for_s: 0.3}    # resumes after 0.3 s of wall time
//   - {trial: 0, t: 0.8, action: repeat, reason: "the participant sneezed"}
//   - {trial: 1, t: 0.3, action: key, colour: blue}     # a Stroop answer keyed
//   - {trial: 1, t: 0.5, action: abort, reason: "the participant felt unwell"}
// An action fires once, at the first tick of the trial at or past `t`, in file order; after a
// repeat, the repetition (same ordinal) does not fire the actions already done.
#pragma once

#include <string>
#include <vector>

namespace glissade::study {

enum class ExperimenterActionKind { kPause, kAbort, kRepeat, kKey };

struct ExperimenterAction {
  int trial = 0;       // the trial's ordinal in the session
  double t = 0.0;      // the trial's simulated time [s]
  ExperimenterActionKind kind = ExperimenterActionKind::kPause;
  double for_s = 0.0;  // kPause: how long [s] of wall time
  std::string reason;  // kAbort, kRepeat
  std::string colour;  // kKey: a colour name of the part's Stroop task
  std::string file;    // where it was read, for errors found later
  int line = 0;
};

// Reads and validates a script; InputError naming the file, line, field and value otherwise.
std::vector<ExperimenterAction> loadExperimenterScript(const std::string& path);

}  // namespace glissade::study
