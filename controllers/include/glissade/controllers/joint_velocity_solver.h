// From an admissible end-effector command to joint velocities the arm can execute.
#pragma once

#include "glissade/controllers/damped_inverse.h"

namespace glissade {

// Joint limits as plain vectors (from a RobotModel or a real robot's own configuration).
struct JointLimits {
  VectorQ q_min;        // lower position limits [rad] (-inf for a continuous joint)
  VectorQ q_max;        // upper position limits [rad] (+inf for a continuous joint)
  VectorQ qd_max;       // speed limits [rad/s], > 0
};

// What the solver did to the joint velocities.
struct JointVelocityResult {
  double speed_scale = 1.0;  // uniform factor applied for the speed limits (<= 1) [-]
  int clamped_joints = 0;    // joints stopped at a position limit within this period
  bool non_finite = false;   // J^+ v was not finite: the joints were held still
};

// qd = J^+ v (damped least squares), scaled uniformly so no joint exceeds its speed limit
// (the direction is kept), then, as a last safety net, any joint that would cross a position
// limit within one period is stopped at it and the result scaled so that |J qd| <= |v|.
class JointVelocitySolver {
 public:
  JointVelocitySolver(const JointLimits& limits, double period);

  JointVelocityResult solve(const MatrixTQ& J, const DampedInverse& inverse, const VectorQ& q,
                            const VectorT& v, VectorQ* qd) const;

 private:
  JointLimits limits_;
  double period_;  // control period [s]
};

}  // namespace glissade
