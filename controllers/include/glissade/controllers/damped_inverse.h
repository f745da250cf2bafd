// A damped pseudo-inverse of the end-effector Jacobian, computed once per tick.
#pragma once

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
// The SVD is warm-started: J is first rotated into the previous call's singular bases,
// B = U_prev^T J V_prev, which is nearly diagonal when J moved little since (one control tick),
// so Eigen's two-sided Jacobi SVD of B converges in a sweep or two instead of six to eight; then
// U = U_prev U_B, V = V_prev V_B. The result is the SVD of J either way, to rounding: a far J
// only costs the cold number of sweeps. Every kColdStartEvery calls (and after reset() or a
// change of dimensions) the SVD starts from J itself, so rounding in the accumulated bases
// cannot build up.
class DampedInverse {
 public:
  explicit DampedInverse(DampingParameters params = {}) : params_(params) {}

  static constexpr int kColdStartEvery = 1000;

  // Factorises J (task dim x dof) and forms its damped pseudo-inverse.
  void compute(const MatrixTQ& J);
  // Forgets the previous factorisation: the next compute() starts from J itself.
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
  DampingParameters params_;
  MatrixQT J_pinv_;
  // the last factorisation's singular bases, J = U_ diag(s) V_^T
  Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::ColMajor, kMaxTaskDim, kMaxTaskDim> U_;
  Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::ColMajor, kMaxDof, kMaxDof> V_;
  int computes_since_cold_start_ = kColdStartEvery;
  double condition_number_ = 1.0;
  double sigma_min_ = 0.0;
  VectorT u_min_;
  VectorQ v_min_;
  double lambda_ = 0.0;
};

}  // namespace glissade
