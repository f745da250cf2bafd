#include "glissade/controllers/filter_status.h"

#include <algorithm>

namespace glissade {

FilterStatus classifyOutput(const VectorT& v_user, const VectorT& v_out, int active, double stuck_ratio) {
  if (active == 0) return FilterStatus::kFree;
  const double in = v_user.norm();
  const double out = v_out.norm();
  if (out <= 1e-12 * std::max(1.0, in)) return FilterStatus::kBlocked;
  if (out < stuck_ratio * in) return FilterStatus::kStuck;
  return FilterStatus::kSliding;
}

const char* toString(FilterStatus status) {
  switch (status) {
    case FilterStatus::kFree: return "free";
    case FilterStatus::kSliding: return "sliding";
    case FilterStatus::kBlocked: return "blocked";
    case FilterStatus::kStuck: return "stuck";
    case FilterStatus::kInvalidCommand: return "invalid_command";
    case FilterStatus::kInvalidState: return "invalid_state";
  }
  return "unknown";
}

}  // namespace glissade
