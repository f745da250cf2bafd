#include "glissade/controllers/qp_filter.h"

#include "glissade/controllers/nnls.h"
#include "glissade/controllers/orthogonal_complement.h"
#include "glissade/controllers/sliding_filter.h"

namespace glissade {

QpFilter::QpFilter(int task_dim, double stuck_ratio, double tolerance, int max_iterations)
    : task_dim_(task_dim), stuck_ratio_(stuck_ratio), tolerance_(tolerance),
      max_iterations_(max_iterations),
      moving_(task_dim, SlidingVariant::kTrTr, SlidingParameters{stuck_ratio, tolerance}) {}

FilterStatus QpFilter::update(const FilterInput& input, FilterOutput* output) const {
  const LimitationSet& set = *input.limitations;
  for (int i = 0; i < set.count; ++i) {
    if (set[i].rate != 0.0) return moving_.update(input, output);
  }
  const VectorT& u = input.v_user;
  const double tol = commandTolerance(input, tolerance_);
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
  const int iterations = solveNnls(N, minus_u, &lambda, max_iterations_);
  if (iterations < 0) return moving_.update(input, output);  // not the optimum: see the header
  output->iterations = iterations;
  // The optimum is v = u + N_A lambda_A with v orthogonal to the active normals (lambda > 0):
  // v is the part of u orthogonal to span(N_A), the same projection as the sliding filter's
  // (modified Gram-Schmidt). Formed so rather than as u + N lambda: for nearly parallel normals
  // the multipliers are large and cancel, and u + N lambda would lose the feasibility of v to
  // rounding.
  double active_normals[kMaxTaskDim * kMaxLimitations];
  for (int i = 0; i < set.count; ++i) {
    if (!(lambda[i] > 0.0)) continue;
    Eigen::Map<Eigen::VectorXd>(active_normals + static_cast<std::ptrdiff_t>(output->active_count) * task_dim_,
                        task_dim_) = set[i].normal;
    output->active[output->active_count++] = i;
  }
  VectorT v = projectOnComplement(active_normals, task_dim_, output->active_count, u);
  holdStillIfMovingInto(set, tol, &v);
  output->v_filtered = v;
  output->status = classifyOutput(u, v, output->active_count, stuck_ratio_);
  return output->status;
}

}  // namespace glissade
