#include "glissade/controllers/damped_inverse.h"

#include <algorithm>
#include <array>
#include <utility>
#include <cmath>
#include <limits>

#include <Eigen/Jacobi>

namespace glissade {
namespace {

// Cyclic one-sided Jacobi sweeps (Hestenes) on W = [A; V], A the first `task_rows` rows: plane
// rotations of column pairs of W (so of A and of V alike), until every pair of A's columns is
// orthogonal to rounding. Pairs whose coupling is below `floor` (rounding of the whole matrix)
// are left: they cannot change a singular value above the rounding level. At most kMaxSweeps
// sweeps (only a J with NaNs in it needs them all). TaskRows is task_rows when known at compile
// time (Eigen::Dynamic otherwise). A and V stacked make each rotation one pass over contiguous
// columns, which is most of the factorisation's cost.
template <int TaskRows, class Stacked>
void orthogonaliseColumns(Stacked* W, int task_rows, double floor) {
  constexpr double kTolerance = 4.0 * std::numeric_limits<double>::epsilon();
  const int n = static_cast<int>(W->cols());
  using Column = Eigen::Matrix<double, Stacked::RowsAtCompileTime, 1, Eigen::ColMajor,
                               Stacked::MaxRowsAtCompileTime, 1>;
  auto task = [&](int c) {
    if constexpr (TaskRows == Eigen::Dynamic) {
      return W->col(c).head(task_rows);
    } else {
      return W->col(c).template head<TaskRows>();
    }
  };
  Eigen::Matrix<double, Eigen::Dynamic, 1, Eigen::ColMajor, kMaxDof, 1> norm2(n);
  for (int sweep = 0; sweep < DampedInverse::kMaxSweeps; ++sweep) {
    bool rotated = false;
    for (int i = 0; i < n; ++i) norm2[i] = task(i).squaredNorm();
    for (int p = 0; p + 1 < n; ++p) {
      for (int q = p + 1; q < n; ++q) {
        const double app = norm2[p], aqq = norm2[q];
        const double apq = task(p).dot(task(q));
        if (std::abs(apq) <= std::max(floor, kTolerance * std::sqrt(app * aqq))) continue;
        // the rotation that diagonalises the pair's Gram matrix [app apq; apq aqq], applied on
        // the right: column p becomes c p - s q, column q becomes s p + c q
        Eigen::JacobiRotation<double> rotation;
        rotation.makeJacobi(app, apq, aqq);
        const double c = rotation.c(), s = rotation.s();
        const Column x = W->col(p);
        W->col(p) = c * x - s * W->col(q);
        W->col(q) = c * W->col(q) + s * x;
        norm2[p] = c * c * app - 2.0 * c * s * apq + s * s * aqq;
        norm2[q] = s * s * app + 2.0 * c * s * apq + c * c * aqq;
        rotated = true;
      }
    }
    if (!rotated) return;
  }
}

}  // namespace

void DampedInverse::compute(const MatrixTQ& J) {
  const int rows = static_cast<int>(J.rows()), n = static_cast<int>(J.cols());
  const int r = std::min(rows, n);
  const bool warm = computes_since_cold_start_ < kColdStartEvery && V_.rows() == n;
  if (warm) {
    ++computes_since_cold_start_;
  } else {
    V_.setIdentity(n, n);
    computes_since_cold_start_ = 0;
  }
  // A = J V: its columns are J's singular directions scaled, once orthogonal
  const double floor = std::pow(std::numeric_limits<double>::epsilon() * J.norm(), 2);
  if (rows == 6 && n == 6) {  // the common case, with fixed sizes
    Eigen::Matrix<double, 12, 6> W;
    W.topRows<6>().noalias() = J * V_;
    W.bottomRows<6>() = V_;
    orthogonaliseColumns<6>(&W, rows, floor);
    A_ = W.topRows<6>();
    V_ = W.bottomRows<6>();
  } else {
    Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::ColMajor, kMaxTaskDim + kMaxDof,
                  kMaxDof>
        W(rows + n, n);
    W.topRows(rows).noalias() = J * V_;
    W.bottomRows(n) = V_;
    orthogonaliseColumns<Eigen::Dynamic>(&W, rows, floor);
    A_ = W.topRows(rows);
    V_ = W.bottomRows(n);
  }

  // singular values, largest first: the r longest columns (the others are J's null space)
  std::array<int, kMaxDof> order{};
  std::array<double, kMaxDof> sigma{};
  for (int i = 0; i < n; ++i) {
    sigma[i] = A_.col(i).norm();
    order[i] = i;
  }
  for (int i = 1; i < n; ++i) {  // insertion sort: n <= kMaxDof
    for (int k = i; k > 0 && sigma[order[k]] > sigma[order[k - 1]]; --k) std::swap(order[k], order[k - 1]);
  }
  const int k_min = r > 0 ? order[r - 1] : 0;
  sigma_min_ = r > 0 ? sigma[k_min] : 0.0;
  condition_number_ = sigma_min_ > 0.0 ? sigma[order[0]] / sigma_min_
                                       : std::numeric_limits<double>::infinity();
  if (r > 0) {
    v_min_ = V_.col(k_min);
    minLeftVector(order, sigma, r);
  }

  // adaptive damping: zero away from singularities, lambda_max at a singular configuration
  lambda_ = 0.0;
  if (sigma_min_ < params_.sigma_threshold) {
    const double ratio = sigma_min_ / params_.sigma_threshold;
    lambda_ = params_.lambda_max * std::sqrt(1.0 - ratio * ratio);
  }
  // J^+ = V diag(s / (s^2 + lambda^2)) U^T = sum over the r columns of v_i a_i^T / (s_i^2 + lambda^2)
  // (u_i = a_i / s_i), 0 for a zero singular value without damping
  const double lambda2 = lambda_ * lambda_;
  VectorQ w = VectorQ::Zero(n);
  for (int c = 0; c < r; ++c) {
    const int i = order[c];
    const double denom = sigma[i] * sigma[i] + lambda2;
    w[i] = denom > 0.0 ? 1.0 / denom : 0.0;
  }
  J_pinv_.noalias() = V_ * w.asDiagonal() * A_.transpose();
}

void DampedInverse::minLeftVector(const std::array<int, kMaxDof>& order,
                                  const std::array<double, kMaxDof>& sigma, int r) {
  const int rows = static_cast<int>(A_.rows());
  const int k_min = order[r - 1];
  const double sigma_max = sigma[order[0]];
  // a singular value above rounding: its column, normalised
  if (sigma_min_ > 64.0 * std::numeric_limits<double>::epsilon() * sigma_max) {
    u_min_ = A_.col(k_min) / sigma_min_;
    return;
  }
  // numerically zero: its column is rounding noise, so u_min is taken orthogonal to the other
  // left singular vectors (unique up to sign when J has as many columns as rows), starting from
  // that column, else from the unit vector that keeps most of its length
  VectorT best = VectorT::Unit(rows, 0);
  double best_norm = 0.0;
  for (int start = -1; start < rows && best_norm <= 0.5; ++start) {
    VectorT u = start < 0 ? VectorT(A_.col(k_min)) : VectorT(VectorT::Unit(rows, start));
    if (!(u.norm() > 0.0)) continue;
    u.normalize();
    for (int pass = 0; pass < 2; ++pass) {
      for (int c = 0; c + 1 < r; ++c) {
        const int i = order[c];
        if (!(sigma[i] > 0.0)) continue;
        u -= (A_.col(i).dot(u) / (sigma[i] * sigma[i])) * A_.col(i);
      }
    }
    const double norm = u.norm();
    if (norm > best_norm) {
      best = u / norm;
      best_norm = norm;
    }
  }
  u_min_ = best;  // J = 0: any direction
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
