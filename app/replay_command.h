// `glissade replay DB --trial N`: plays a recorded trial back headless and checks that it
// reproduces its record tick for tick (optionally writing the replay's trace.csv).
#pragma once

#include <cstdint>
#include <string>

#include <nlohmann/json.hpp>

namespace glissade {

struct ReplayOptions {
  std::string db;
  std::int64_t trial = 0;
  std::string out;  // directory for trace.csv of the replay ("" for none)
};

// Replays and returns {trial, ticks, identical, mismatched_ticks, max differences}.
nlohmann::json replay(const ReplayOptions& options);

}  // namespace glissade
