#include "glissade/controllers/joint_velocity_solver.h"

#include <cmath>

namespace glissade {

JointVelocitySolver::JointVelocitySolver(const JointLimits& limits, double period)
    : limits_(limits), period_(period) {}

JointVelocityResult JointVelocitySolver::solve(const MatrixTQ& J, const DampedInverse& inverse,
                                               const VectorQ& q, const VectorT& v,
                                               VectorQ* qd) const {
  JointVelocityResult result;
  const int n = static_cast<int>(q.size());
  // damped least squares
  qd->noalias() = inverse.inverse() * v;
  if (!qd->allFinite()) {
    qd->setZero(n);
    result.non_finite = true;
    return result;
  }
  // uniform scaling keeps the direction
  double worst = 1.0;
  for (int i = 0; i < n; ++i) worst = std::max(worst, std::abs((*qd)[i]) / limits_.qd_max[i]);
  if (worst > 1.0) {
    *qd /= worst;
    result.speed_scale = 1.0 / worst;
  }
  // last safety net: no joint crosses a position limit within one period
  for (int i = 0; i < n; ++i) {
    const double up = std::max(0.0, (limits_.q_max[i] - q[i]) / period_);
    const double down = std::min(0.0, (limits_.q_min[i] - q[i]) / period_);
    const double clamped = std::clamp((*qd)[i], down, up);
    if (clamped != (*qd)[i]) {
      (*qd)[i] = clamped;
      ++result.clamped_joints;
    }
  }
  if (result.clamped_joints > 0) {
    // clamping may change the direction; never exceed the admissible command's speed
    const double executed = (J * *qd).norm();
    const double commanded = v.norm();
    if (executed > commanded && executed > 0.0) *qd *= commanded / executed;
  }
  return result;
}

}  // namespace glissade
