// The industrial baseline: stop when the command moves into any active limitation.
#pragma once

#include "glissade/controllers/filter_input.h"
#include "glissade/controllers/filter_status.h"

namespace glissade {

// A command with any component into a limitation within its activation distance gives zero;
// a command that moves away from all of them passes unchanged.
class StopFilter {
 public:
  explicit StopFilter(double tolerance = 1e-9) : tolerance_(tolerance) {}

  FilterStatus update(const FilterInput& input, FilterOutput* output) const;

 private:
  double tolerance_;
};

}  // namespace glissade
