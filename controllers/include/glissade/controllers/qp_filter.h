// The exact closest admissible command (a variant beyond the thesis).
#pragma once

#include "glissade/controllers/filter_input.h"
#include "glissade/controllers/filter_status.h"
#include "glissade/controllers/sliding_filter.h"

namespace glissade {

// Solves min |v - v_user|^2 subject to normal_i . v >= 0 for every limitation in the input:
// the Euclidean projection of the command on the cone of admissible velocities. By Moreau's
// decomposition v = v_user + N lambda, lambda = argmin_{lambda >= 0} |v_user + N lambda|^2, a
// non-negative least-squares problem solved exactly by Lawson-Hanson. Where the sliding filter
// can over-constrain (it projects on the complement of every active normal), this keeps every
// admissible component of the command. With moving limitations (a nonzero rate) the admissible
// set is no longer a cone; the filter then answers with the TR-TR projection and its rate
// correction, which meets every rate but is not the exact optimum. So it does when
// Lawson-Hanson has not converged within `max_iterations` (its multipliers are then not the
// optimum's): the status says what the output is, never "sliding" for a capped solve.
class QpFilter {
 public:
  explicit QpFilter(int task_dim, double stuck_ratio = 0.05, double tolerance = 1e-9,
                    int max_iterations = 200);

  FilterStatus update(const FilterInput& input, FilterOutput* output) const;

 private:
  int task_dim_;
  double stuck_ratio_;
  double tolerance_;
  int max_iterations_;
  SlidingFilter moving_;  // for sets with moving limitations, and capped solves
};

}  // namespace glissade
