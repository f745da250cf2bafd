#include "glissade/controllers/filter_status.h"

namespace glissade {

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
