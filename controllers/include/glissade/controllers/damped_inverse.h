// A damped pseudo-inverse of the end-effector Jacobian, computed once per tick.
#pragma once

#include <array>

#include "glissade/kinematics/notation.h"

namespace glissade {

// Parameters of the adaptive damping (Nakamura / Chiaverini): no damping while the smallest
// singular value is above `sigma_threshold`, growing smoothly to `lambda_max` at zero.
struct DampingParameters {
  double sigma_threshold = 0.03;  // smallest singular value where damping starts [m or -]
  double lambda_max = 0.03;       // damping at a singular configuration [m or -]
};

// J^+ = V diag(s / (s^2 + lambda^2)) U^T, with lambda from DampingParameters.
// compute() never allocates (fixed-capacity Eigen storage).
//
// The SVD is a one-sided Jacobi SVD (Hestenes), warm-started: the columns of A = J V_prev, with
// the previous call's right singular vectors, are nearly orthogonal when J moved little since
// (one control tick), and cyclic plane rotations of column pairs (Eigen's Jacobi rotations,
// applied to V alike) make them orthogonal to rounding in three or four sweeps (the last finds
// nothing left to turn) instead of the six or seven a start from V = I takes. Then
// A = U diag(s) with s the column lengths, and J^+ = V diag(1 / (s^2 + lambda^2)) A^T needs no
// U. The result is the SVD of J either way, to rounding: a far J only costs the cold number of
// sweeps. Every kColdStartEvery calls (and after reset() or a change of dimensions) V starts
// from the identity, so rounding in the accumulated basis cannot build up.
class DampedInverse {
 public:
  explicit DampedInverse(DampingParameters params = {}) : params_(params) {}

  static constexpr int kColdStartEvery = 1000;
  static constexpr int kMaxSweeps = 30;

  // Factorises J (task dim x dof) and forms its damped pseudo-inverse.
  void compute(const MatrixTQ& J);
  // Forgets the previous factorisation: the next compute() starts from V = I.
  void reset() { computes_since_cold_start_ = kColdStartEvery; }

  // The damped pseudo-inverse (dof x task dim).
  const MatrixQT& inverse() const { return J_pinv_; }
  // Largest over smallest singular value (infinity when singular).
  double conditionNumber() const { return condition_number_; }
  // Smallest singular value, and its unit left (task space) and right (joint space) singular
  // vectors: J v_min = sigma_min u_min.
  double sigmaMin() const { return sigma_min_; }
  const VectorT& uMin() const { return u_min_; }
  const VectorQ& vMin() const { return v_min_; }
  // The damping used in the last compute() (0 away from singularities).
  double lambda() const { return lambda_; }

  // Moves a joint-space constraint row g (g qd >= 0 admissible) to the end effector:
  // normal = (g J^+)^T / |g J^+| (thesis eq. 1.8 / 3.11 with g = n^T J_p). Returns false if the
  // result vanishes (the constraint cannot be influenced from the end effector). `norm`, if
  // given, receives |g J^+| (a joint-space rate b becomes the end-effector rate b / norm).
  bool transfer(const RowQ& g, VectorT* normal, double* norm = nullptr) const;

 private:
  // u_min from the columns of A (`order`: columns by decreasing length `sigma`, r singular values)
  void minLeftVector(const std::array<int, kMaxDof>& order, const std::array<double, kMaxDof>& sigma, int r);

  DampingParameters params_;
  MatrixQT J_pinv_;
  // the last factorisation: J V_ = A_, with orthogonal columns of lengths the singular values
  MatrixTQ A_;
  Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::ColMajor, kMaxDof, kMaxDof> V_;
  int computes_since_cold_start_ = kColdStartEvery;
  double condition_number_ = 1.0;
  double sigma_min_ = 0.0;
  VectorT u_min_;
  VectorQ v_min_;
  double lambda_ = 0.0;
};

}  // namespace glissade
