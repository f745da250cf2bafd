#include "glissade/controllers/qp_filter.h"

#include "glissade/controllers/nnls.h"
#include "glissade/controllers/sliding_filter.h"

#include <Eigen/QR>

namespace glissade {

QpFilter::QpFilter(int task_dim, double stuck_ratio, double tolerance)
    : task_dim_(task_dim), stuck_ratio_(stuck_ratio), tolerance_(tolerance),
      moving_(task_dim, SlidingVariant::kTrTr, SlidingParameters{stuck_ratio, tolerance}) {}

FilterStatus QpFilter::update(const FilterInput& input, FilterOutput* output) const {
  const LimitationSet& set = *input.limitations;
  for (int i = 0; i < set.count; ++i) {
    if (set[i].rate != 0.0) return moving_.update(input, output);
  }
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
  // The optimum is v = u + N_A lambda_A with v orthogonal to the active normals (lambda > 0):
  // v is the part of u orthogonal to span(N_A). Form it through an orthonormal basis of that
  // span rather than as u + N lambda: for nearly parallel normals the multipliers are large and
  // cancel, and u + N lambda would lose the feasibility of v to rounding.
  NnlsMatrix active_normals(task_dim_, set.count);
  for (int i = 0; i < set.count; ++i) {
    if (lambda[i] > 0.0) {
      active_normals.col(output->active_count) = set[i].normal;
      output->active[output->active_count++] = i;
    }
  }
  VectorT v = u;
  if (output->active_count > 0) {
    active_normals.conservativeResize(task_dim_, output->active_count);
    const Eigen::ColPivHouseholderQR<NnlsMatrix> qr(active_normals);
    v = qr.householderQ().transpose() * u;
    v.head(qr.rank()).setZero();
    v.applyOnTheLeft(qr.householderQ());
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
