#include "glissade/controllers/damped_inverse.h"

#include <cmath>
#include <limits>

#include <Eigen/SVD>

namespace glissade {

void DampedInverse::compute(const MatrixTQ& J) {
  const bool warm = computes_since_cold_start_ < kColdStartEvery && U_.rows() == J.rows() &&
                    V_.rows() == J.cols();
  MatrixTQ B;
  if (warm) {
    B.noalias() = U_.transpose() * J * V_;
    ++computes_since_cold_start_;
  } else {
    B = J;
    computes_since_cold_start_ = 0;
  }
  const Eigen::JacobiSVD<MatrixTQ, Eigen::ColPivHouseholderQRPreconditioner> svd(
      B, Eigen::ComputeFullU | Eigen::ComputeFullV);
  if (warm) {
    U_ = U_ * svd.matrixU();  // evaluated into a fixed-capacity temporary: no aliasing
    V_ = V_ * svd.matrixV();
  } else {
    U_ = svd.matrixU();
    V_ = svd.matrixV();
  }
  const auto& s = svd.singularValues();
  const int r = static_cast<int>(s.size());
  sigma_min_ = r > 0 ? s[r - 1] : 0.0;
  if (r > 0) {
    u_min_ = U_.col(r - 1);
    v_min_ = V_.col(r - 1);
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
  VectorT w(r);  // s / (s^2 + lambda^2), 0 for a zero singular value without damping
  for (int i = 0; i < r; ++i) {
    const double denom = s[i] * s[i] + lambda2;
    w[i] = denom > 0.0 ? s[i] / denom : 0.0;
  }
  J_pinv_.noalias() = V_.leftCols(r) * w.asDiagonal() * U_.leftCols(r).transpose();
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
