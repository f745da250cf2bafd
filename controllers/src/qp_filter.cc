#include "glissade/controllers/qp_filter.h"

#include "glissade/controllers/nnls.h"

namespace glissade {

QpFilter::QpFilter(int task_dim, double stuck_ratio, double tolerance)
    : task_dim_(task_dim), stuck_ratio_(stuck_ratio), tolerance_(tolerance) {}

FilterStatus QpFilter::update(const FilterInput& input, FilterOutput* output) const {
  const LimitationSet& set = *input.limitations;
  const VectorT& u = input.v_user;
  const double tol = tolerance_ * std::max(1e-12, u.norm());
  output->active_count = 0;
  output->iterations = 0;
  bool any = false;
  for (int i = 0; i < set.count && !any; ++i) any = movesInto(set[i], u, tol);
  if (!any) {
    output->v_filtered = u;
    output->status = FilterStatus::kFree;
    return output->status;
  }
  // v = u + N lambda with lambda = argmin_{lambda >= 0} |N lambda - (-u)|^2
  NnlsMatrix N(task_dim_, set.count);
  for (int i = 0; i < set.count; ++i) N.col(i) = set[i].normal;
  NnlsVector lambda;
  const VectorT minus_u = -u;
  const int iterations = solveNnls(N, minus_u, &lambda);
  output->iterations = iterations < 0 ? 200 : iterations;
  VectorT v = u + N * lambda;
  for (int i = 0; i < set.count; ++i) {
    if (lambda[i] > 0.0) output->active[output->active_count++] = i;
  }
  // guard: never move into a limitation, whatever the rounding
  for (int i = 0; i < set.count; ++i) {
    if (movesInto(set[i], v, 1e3 * tol)) {
      v.setZero();
      break;
    }
  }
  output->v_filtered = v;
  const double out = v.norm();
  const double in = u.norm();
  if (out <= 1e-12 * std::max(1.0, in)) {
    output->status = FilterStatus::kBlocked;
  } else if (out < stuck_ratio_ * in) {
    output->status = FilterStatus::kStuck;
  } else {
    output->status = FilterStatus::kSliding;
  }
  return output->status;
}

}  // namespace glissade
