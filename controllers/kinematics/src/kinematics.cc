#include "glissade/kinematics/kinematics.h"

#include <cmath>

namespace glissade {

std::vector<int> chainLinks(const RobotModel& model) {
  const int n = model.dof();
  std::vector<int> chain;
  chain.reserve(model.joints.size() + model.coupled.size());
  auto coupledAfter = [&](int after) {
    for (std::size_t k = 0; k < model.coupled.size(); ++k) {
      if (model.coupled[k].after == after) chain.push_back(n + static_cast<int>(k));
    }
  };
  for (int i = 0; i < n; ++i) {
    coupledAfter(i - 1);
    chain.push_back(i);
  }
  coupledAfter(n - 1);
  return chain;
}

KinematicsData::KinematicsData(const RobotModel& model)
    : q(VectorQ::Zero(model.dof())),
      X_W_L(model.joints.size() + model.coupled.size(), Eigen::Isometry3d::Identity()),
      chain(chainLinks(model)),
      chain_position(model.joints.size() + model.coupled.size(), 0) {
  for (std::size_t c = 0; c < chain.size(); ++c) chain_position[chain[c]] = static_cast<int>(c);
}

void forwardKinematics(const RobotModel& model, const VectorQ& q, KinematicsData* data) {
  data->q = q;
  Eigen::Isometry3d X_W_parent = Eigen::Isometry3d::Identity();
  for (const int i : data->chain) {
    const JointModel& joint = linkJoint(model, i);
    const double theta = jointAngle(joint, q[linkCoordinate(model, i)]);
    // the joint frame at theta = 0, then the rotation about (or the slide along) its z axis:
    // X Rz(theta) turns the x and y columns of X's rotation, X Tz(theta) moves along its z column
    Eigen::Isometry3d& X_W_L = data->X_W_L[i];
    X_W_L = X_W_parent * joint.X_parent_joint;
    if (joint.type == JointType::kPrismatic) {
      X_W_L.translation() += theta * X_W_L.linear().col(2);
    } else {
      const double c = std::cos(theta), s = std::sin(theta);
      const Eigen::Vector3d x = X_W_L.linear().col(0), y = X_W_L.linear().col(1);
      X_W_L.linear().col(0) = c * x + s * y;
      X_W_L.linear().col(1) = c * y - s * x;
    }
    X_W_parent = X_W_L;
  }
  data->X_W_E = X_W_parent * model.X_Ln_E;
}

Eigen::Matrix<double, 6, 1> linkJointColumn(const RobotModel& model, const KinematicsData& data, int link,
                                            const Eigen::Vector3d& p_W) {
  // the joint of link j turns it about the z axis of link frame j, through its origin, or
  // slides it along that axis
  const JointModel& joint = linkJoint(model, link);
  const Eigen::Vector3d z_W = data.X_W_L[link].linear().col(2);
  Eigen::Matrix<double, 6, 1> column;
  if (joint.type == JointType::kPrismatic) {
    column.head<3>() = joint.sign * z_W;
    column.tail<3>().setZero();
  } else {
    column.head<3>() = joint.sign * z_W.cross(p_W - data.X_W_L[link].translation());
    column.tail<3>() = joint.sign * z_W;
  }
  return column;
}

void pointJacobian(const RobotModel& model, const KinematicsData& data, int link,
                   const Eigen::Vector3d& p_W, Matrix6Q* J_WP) {
  J_WP->setZero(6, model.dof());
  const int last = data.chain_position[link];
  for (int c = 0; c <= last; ++c) {
    const int j = data.chain[c];
    J_WP->col(linkCoordinate(model, j)) += linkJointColumn(model, data, j, p_W);
  }
}

void endEffectorJacobian(const RobotModel& model, const KinematicsData& data, MatrixTQ* J_WE) {
  Matrix6Q J6;
  pointJacobian(model, data, data.chain.back(), data.X_W_E.translation(), &J6);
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
