#include "glissade/controllers/damped_inverse.h"

#include <cmath>
#include <limits>

#include <Eigen/SVD>

namespace glissade {

void DampedInverse::compute(const MatrixTQ& J) {
  Eigen::JacobiSVD<MatrixTQ, Eigen::ColPivHouseholderQRPreconditioner> svd(
      J, Eigen::ComputeFullU | Eigen::ComputeFullV);
  const auto& s = svd.singularValues();
  const int r = static_cast<int>(s.size());
  sigma_min_ = r > 0 ? s[r - 1] : 0.0;
  if (r > 0) {
    u_min_ = svd.matrixU().col(r - 1);
    v_min_ = svd.matrixV().col(r - 1);
  }
  condition_number_ = sigma_min_ > 0.0 ? s[0] / sigma_min_
                                       : std::numeric_limits<double>::infinity();
  // adaptive damping: zero away from singularities, lambda_max at a singular configuration
  lambda_ = 0.0;
  if (sigma_min_ < params_.sigma_threshold) {
    const double ratio = sigma_min_ / params_.sigma_threshold;
    lambda_ = params_.lambda_max * std::sqrt(1.0 - ratio * ratio);
  }
  const double lambda2 = lambda_ * lambda_;
  J_pinv_.setZero(J.cols(), J.rows());
  for (int i = 0; i < r; ++i) {
    const double denom = s[i] * s[i] + lambda2;
    if (denom <= 0.0) continue;
    J_pinv_.noalias() += (s[i] / denom) * svd.matrixV().col(i) * svd.matrixU().col(i).transpose();
  }
}

bool DampedInverse::transfer(const RowQ& g, VectorT* normal, double* norm_out) const {
  *normal = (g * J_pinv_).transpose();
  const double norm = normal->norm();
  if (norm_out != nullptr) *norm_out = norm;
  if (!(norm > 1e-12)) return false;
  *normal /= norm;
  return true;
}

}  // namespace glissade
