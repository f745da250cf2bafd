#include "glissade/kinematics/kinematics.h"

namespace glissade {

KinematicsData::KinematicsData(const RobotModel& model)
    : q(VectorQ::Zero(model.dof())),
      X_W_L(model.dof(), Eigen::Isometry3d::Identity()) {}

void forwardKinematics(const RobotModel& model, const VectorQ& q, KinematicsData* data) {
  data->q = q;
  Eigen::Isometry3d X_W_parent = Eigen::Isometry3d::Identity();
  for (int i = 0; i < model.dof(); ++i) {
    const JointModel& joint = model.joints[i];
    // the joint frame at theta = 0, then the rotation about (or the slide along) its z axis
    if (joint.type == JointType::kPrismatic) {
      const Eigen::Translation3d p_J_L(0.0, 0.0, jointAngle(joint, q[i]));
      data->X_W_L[i] = X_W_parent * joint.X_parent_joint * p_J_L;
    } else {
      const Eigen::AngleAxisd R_J_L(jointAngle(joint, q[i]), Eigen::Vector3d::UnitZ());
      data->X_W_L[i] = X_W_parent * joint.X_parent_joint * R_J_L;
    }
    X_W_parent = data->X_W_L[i];
  }
  data->X_W_E = X_W_parent * model.X_Ln_E;
}

void pointJacobian(const RobotModel& model, const KinematicsData& data, int link,
                   const Eigen::Vector3d& p_W, Matrix6Q* J_WP) {
  const int n = model.dof();
  J_WP->setZero(6, n);
  for (int j = 0; j <= link && j < n; ++j) {
    // joint j turns link j about the z axis of link frame j, through its origin, or slides it
    // along that axis: the column [z; 0]
    const Eigen::Vector3d z_W = data.X_W_L[j].linear().col(2);
    const double s = model.joints[j].sign;
    if (model.joints[j].type == JointType::kPrismatic) {
      J_WP->block<3, 1>(0, j) = s * z_W;
      continue;
    }
    const Eigen::Vector3d o_W = data.X_W_L[j].translation();
    J_WP->block<3, 1>(0, j) = s * z_W.cross(p_W - o_W);
    J_WP->block<3, 1>(3, j) = s * z_W;
  }
}

void endEffectorJacobian(const RobotModel& model, const KinematicsData& data, MatrixTQ* J_WE) {
  Matrix6Q J6;
  pointJacobian(model, data, model.dof() - 1, data.X_W_E.translation(), &J6);
  if (model.task_space == TaskSpace::kTwist) {
    *J_WE = J6;
  } else {
    *J_WE = J6.topRows<3>();
  }
}

VectorT endEffectorVelocity(const RobotModel& model, const KinematicsData& data,
                            const VectorQ& qd) {
  MatrixTQ J;
  endEffectorJacobian(model, data, &J);
  return J * qd;
}

}  // namespace glissade
