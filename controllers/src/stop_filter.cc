#include "glissade/controllers/stop_filter.h"

namespace glissade {

FilterStatus StopFilter::update(const FilterInput& input, FilterOutput* output) const {
  const LimitationSet& set = *input.limitations;
  const double tol = commandTolerance(input, tolerance_);
  output->active_count = 0;
  output->iterations = 1;
  for (int i = 0; i < set.count; ++i) {
    if (movesInto(set[i], input.v_user, tol)) output->active[output->active_count++] = i;
  }
  if (output->active_count == 0) {
    output->v_filtered = input.v_user;
    output->status = FilterStatus::kFree;
  } else {
    output->v_filtered = VectorT::Zero(input.v_user.size());
    output->status = FilterStatus::kBlocked;
  }
  return output->status;
}

}  // namespace glissade
