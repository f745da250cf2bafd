// `glissade replay DB --trial N`: plays a recorded trial back headless and checks that it
// reproduces its record tick for tick (optionally writing the replay's trace.csv); with --gui,
// plays it in the desktop app instead.
#pragma once

#include <cstdint>
#include <string>

#include <nlohmann/json.hpp>

namespace glissade {

struct ReplayOptions {
  std::string db;
  std::int64_t trial = 0;
  std::string out;  // directory for trace.csv of the replay ("" for none)
  bool gui = false;  // play it in the desktop app (real time)
  double exit_after = -1.0;  // --gui: quit after this much simulated time [s]; <0: the trial's
};

// Replays headless and returns {trial, ticks, identical, mismatched_ticks, max differences}.
nlohmann::json replay(const ReplayOptions& options);

// Plays the trial in the desktop app; returns the app's exit code.
int replayInGui(const ReplayOptions& options);

}  // namespace glissade
