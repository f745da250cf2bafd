// What a velocity filter did with the command of one tick.
#pragma once

#include <array>
#include <cstdint>

#include "glissade/controllers/limitation.h"

namespace glissade {

// The outcome of one filter update.
enum class FilterStatus : std::uint8_t {
  kFree,     // no limitation touched the command: it passes unchanged
  kSliding,  // part of the command was removed; the rest moves along the limitations
  kBlocked,  // nothing of the command is admissible: the output is zero
  kStuck,    // the admissible part is under `stuck_ratio` of the command: barely moving
  kInvalidCommand,  // the command was NaN, infinite or out of range: holding still
  kInvalidState,    // the measured state (q, or the Jacobian from it) was not finite: holding still
};

// Returns "free", "sliding", "blocked", "stuck", "invalid_command" or "invalid_state".
const char* toString(FilterStatus status);

// The status of a filter's output v_out for command v_user with `active` limitations shaping it:
// free with none, blocked when v_out vanishes (below 1e-12 of the command), stuck when under
// `stuck_ratio` of the command's speed, sliding otherwise.
FilterStatus classifyOutput(const VectorT& v_user, const VectorT& v_out, int active, double stuck_ratio);

// The result of one filter update.
struct FilterOutput {
  VectorT v_filtered;      // the admissible command, task space [m/s, rad/s]
  FilterStatus status = FilterStatus::kFree;
  int active_count = 0;    // number of limitations that shaped the output
  std::array<int, kMaxLimitations> active{};  // their indices in the LimitationSet
  int iterations = 0;      // projection rounds (the first plus re-projections)
};

}  // namespace glissade
