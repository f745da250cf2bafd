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
  std::vector<int> chain;                 // the links from the base outwards (chainLinks)
  std::vector<int> chain_position;        // chain_position[link]: its place in `chain`
  Eigen::Isometry3d X_W_E = Eigen::Isometry3d::Identity();  // end-effector pose
};

// The links from the base outwards: 0 .. dof-1 with every coupled joint's link in its place.
std::vector<int> chainLinks(const RobotModel& model);

// The joint that moves link `link`: joints[link], or the coupled joint's.
inline const JointModel& linkJoint(const RobotModel& model, int link) {
  return link < model.dof() ? model.joints[link] : model.coupled[link - model.dof()].joint;
}

// The independent joint whose coordinate moves link `link`: the link's own, or the leader of
// its coupled joint. d theta / d q of that coordinate is linkJoint(model, link).sign.
inline int linkCoordinate(const RobotModel& model, int link) {
  return link < model.dof() ? link : model.coupled[link - model.dof()].leader;
}

// Computes the pose of every link frame and of the end effector at q.
void forwardKinematics(const RobotModel& model, const VectorQ& q, KinematicsData* data);

// The column that link `link`'s joint adds to the Jacobian of a point p_W it carries, world-
// aligned, [linear; angular], per unit of the coordinate it follows (linkCoordinate; d theta /
// d q included): [sign z x (p - o); sign z] for a revolute joint, [sign z; 0] for a prismatic
// one, with z and o the link frame's axis and origin. Requires forwardKinematics.
Eigen::Matrix<double, 6, 1> linkJointColumn(const RobotModel& model, const KinematicsData& data, int link,
                                            const Eigen::Vector3d& p_W);

// Jacobian of a point P rigidly attached to link `link`, given in the world, world-aligned
// (6 x dof, rows [linear; angular]). Columns of joints past `link` in the chain are zero; a
// leader's column adds what its coupled joints before P contribute.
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
