// The immutable description of a serial arm: its chain, limits, geometry and singularities.
#pragma once

#include <limits>
#include <string>
#include <vector>

#include "glissade/kinematics/notation.h"

namespace glissade {

// Which end-effector velocity the operator commands and the filters act on.
enum class TaskSpace {
  kTranslation,  // 3-D linear velocity of the end-effector point [m/s]
  kTwist,        // 6-D twist [vx vy vz wx wy wz] [m/s, rad/s]
};

// How a joint moves the link after it.
enum class JointType {
  kRevolute,   // turns about the z axis of its frame [rad]
  kPrismatic,  // slides along the z axis of its frame [m]
};

// One joint. The link it moves has the frame
//   revolute:  X_W_Li = X_W_L(i-1) * X_parent_joint * Rz(theta),
//   prismatic: X_W_Li = X_W_L(i-1) * X_parent_joint * Tz(theta),  theta = sign * q + offset,
// so joint i turns about, or slides along, the z axis of its own frame. Positions, limits and
// speeds are in radians for a revolute joint and in metres for a prismatic one.
struct JointModel {
  std::string name;
  JointType type = JointType::kRevolute;
  Eigen::Isometry3d X_parent_joint = Eigen::Isometry3d::Identity();  // at theta = 0
  double sign = 1.0;        // d theta / d q [-]
  double offset = 0.0;      // theta at q = 0 [rad or m]
  bool continuous = false;  // true: no position limits (a revolute joint only)
  double q_min = 0.0;       // lower position limit [rad or m]
  double q_max = 0.0;       // upper position limit [rad or m]
  double qd_max = 0.0;      // speed limit [rad/s or m/s]
  double torque_max = 0.0;  // actuator torque limit [N m], force limit of a prismatic one [N]
  // acceleration limit of the drive [rad/s^2 or m/s^2]: its velocity interface ramps every change of
  // the command at this rate (the leading joint's, as UR's speedj does); infinite: a change
  // is followed at once
  double qdd_max = std::numeric_limits<double>::infinity();
};

// A joint of the chain without a coordinate of its own (URDF's <mimic>, MJCF's joint equality):
// it moves with the independent joint `leader`, theta = joint.sign * q[leader] + joint.offset
// (the coupling's multiplier and offset folded into sign and offset). Its link is
// links[dof + k] for coupled[k]. It sits in the chain right after link `after` (-1: the base)
// and after the coupled joints before it with the same `after`; the next joint's
// X_parent_joint is then in its frame. joint.q_min and q_max bound its theta and joint.qd_max
// its speed: the readers fold them into the leader's limits. joint.torque_max drives its servo
// in the simulation.
struct CoupledJointModel {
  JointModel joint;
  int leader = 0;  // index of the independent joint it follows, in [0, dof)
  int after = -1;  // the independent joint whose link it follows in the chain, in [-1, dof)
                   // (-1: before the first); several with the same `after` follow each other
};

// A segment swept by a sphere, fixed in a link frame: a piece of the link's collision geometry.
struct CapsuleModel {
  Eigen::Vector3d p_L_a = Eigen::Vector3d::Zero();  // first end, in the link frame [m]
  Eigen::Vector3d p_L_b = Eigen::Vector3d::Zero();  // second end, in the link frame [m]
  double radius = 0.0;                              // [m]
};

// A point of the thesis's collision-point model (Fig. 3.3): a sphere fixed on a link.
struct CollisionPointModel {
  int link = 0;                                     // index of the link that carries it
  Eigen::Vector3d p_L = Eigen::Vector3d::Zero();   // position in the link frame [m]
  double radius = 0.0;                              // the link's radius [m]
};

// The moving body attached after joint i: inertia and collision geometry.
struct LinkModel {
  std::string name;
  double mass = 0.0;                                       // [kg]
  Eigen::Vector3d p_L_com = Eigen::Vector3d::Zero();       // centre of mass in the link frame [m]
  Eigen::Matrix3d I_com = Eigen::Matrix3d::Zero();         // inertia about the CoM, link axes [kg m^2]
  std::vector<CapsuleModel> capsules;                      // collision geometry
};

// A configuration family where the end-effector Jacobian loses rank.
struct SingularityModel {
  enum class Kind {
    kJointValue,  // joint `joint` at one of `values` (e.g. UR5 wrist: theta5 = 0 or pi)
    kPointPlane,  // point (link, p_L) in the plane holding the axes of joints `joint` and
                  // `joint + 1` (e.g. the wrist centre on the base axis: shoulder singularity)
  };
  std::string name;
  Kind kind = Kind::kJointValue;
  int joint = 0;                                   // joint index (0-based)
  std::vector<double> values;                      // singular joint values, kJointValue [rad]
  int link = 0;                                    // link carrying the point, kPointPlane
  Eigen::Vector3d p_L = Eigen::Vector3d::Zero();   // the point in that link's frame [m]
  double tolerance = 0.0;                          // band kept clear [rad or m]
};

// A serial arm. Built once from a robot file and never modified by the algorithms.
struct RobotModel {
  std::string name;
  std::string source;  // the file it was read from
  TaskSpace task_space = TaskSpace::kTwist;
  std::vector<JointModel> joints;             // the independent joints, from the base outwards
  std::vector<CoupledJointModel> coupled;     // joints that follow one of them (usually none)
  std::vector<LinkModel> links;               // links[i] is moved by joints[i] (i < dof), then
                                              // links[dof + k] by coupled[k]
  Eigen::Isometry3d X_Ln_E = Eigen::Isometry3d::Identity();  // end effector in the last link of
                                                             // the chain
  std::vector<CollisionPointModel> points;    // the thesis's collision points
  std::vector<SingularityModel> singularities;

  // Number of independent joints: the size of q.
  int dof() const { return static_cast<int>(joints.size()); }
  // Number of moving links: dof() plus one per coupled joint.
  int link_count() const { return static_cast<int>(links.size()); }
  // Task-space dimension: 3 for kTranslation, 6 for kTwist.
  int task_dim() const { return task_space == TaskSpace::kTwist ? 6 : 3; }
};

}  // namespace glissade
