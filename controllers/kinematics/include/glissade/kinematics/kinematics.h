// Forward kinematics and Jacobians of a serial arm: free functions over (model, data).
#pragma once

#include <vector>

#include "glissade/kinematics/robot_model.h"

namespace glissade {

// The mutable results of forwardKinematics: one per robot, reused every tick.
struct KinematicsData {
  explicit KinematicsData(const RobotModel& model);

  VectorQ q;                              // the configuration these poses belong to [rad, m]
  std::vector<Eigen::Isometry3d> X_W_L;   // pose of every link frame in the world
  Eigen::Isometry3d X_W_E = Eigen::Isometry3d::Identity();  // end-effector pose
};

// Computes the pose of every link frame and of the end effector at q.
void forwardKinematics(const RobotModel& model, const VectorQ& q, KinematicsData* data);

// Jacobian of a point P rigidly attached to link `link`, given in the world, world-aligned
// (6 x dof, rows [linear; angular]). Columns of joints past `link` are zero.
// Requires forwardKinematics for the same q.
void pointJacobian(const RobotModel& model, const KinematicsData& data, int link,
                   const Eigen::Vector3d& p_W, Matrix6Q* J_WP);

// End-effector Jacobian in task space: 6 x dof for kTwist, 3 x dof (linear rows) for
// kTranslation. Requires forwardKinematics for the same q.
void endEffectorJacobian(const RobotModel& model, const KinematicsData& data, MatrixTQ* J_WE);

// Task-space velocity of the end effector for joint velocities qd, from the same Jacobian.
VectorT endEffectorVelocity(const RobotModel& model, const KinematicsData& data,
                            const VectorQ& qd);

// Joint position theta_i = sign_i * q_i + offset_i of joint i [rad, or m for a prismatic joint].
inline double jointAngle(const JointModel& joint, double q) { return joint.sign * q + joint.offset; }

}  // namespace glissade
