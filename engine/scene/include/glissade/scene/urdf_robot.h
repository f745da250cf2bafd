// Reading a serial arm from a URDF file (urdfdom) into a validated RobotModel.
#pragma once

#include <cmath>
#include <string>

#include "glissade/kinematics/robot_model.h"

namespace glissade {

// What a URDF file does not say about a glissade robot, and how to pick the chain from it.
struct UrdfOptions {
  std::string base_link;                       // the chain's base (empty: the URDF root)
  std::string tip_link;                        // the chain's tip (empty: the only leaf)
  TaskSpace task_space = TaskSpace::kTwist;    // kTwist needs >= 6 joints, kTranslation >= 3
  double point_spacing = 0.05;                 // collision points along each capsule [m]
  double default_speed_limit = M_PI;           // where <limit velocity> is 0 or missing [rad/s]
  double default_torque_limit = 100;           // where <limit effort> is 0 or missing [N m]
  int mesh_parts = 4;                          // most capsules one collision mesh becomes
};

// Reads the chain from options.base_link to options.tip_link of the URDF file at `path`.
//
// Revolute and continuous joints become glissade joints; fixed joints are folded into the
// next joint's transform (and the links they carry into the link before them); prismatic,
// floating and planar joints are rejected. URDF joints turn about any unit axis, glissade
// joints about z: glissade's link frame i is URDF's child frame turned by a rotation R_align
// taking z onto the axis, with sign +1 and offset 0, so that the two describe the same poses
// exactly; every link quantity (mass, CoM, inertia, capsules) is expressed in that frame.
// The end effector is the tip link's frame. Collision elements become capsules that contain
// them (cylinder: its axis and radius; sphere: a point and its radius; box: its longest axis
// and half its cross-section's diagonal; mesh: read with assimp, scaled, split by the scans'
// convex decomposition into at most mesh_parts parts, each enclosed by a capsule, so that every
// mesh vertex is inside a capsule). Mesh files are found as package://PKG/... (PKG on
// $ROS_PACKAGE_PATH or a directory above the URDF), file://PATH, or relative to the URDF.
// Collision points are placed
// along every capsule, at most min(point_spacing, capsule radius) apart, ends included, so
// that they cover the links. URDF has no singularity models: none are made, and the
// Jacobian-conditioning margin of the controller is what keeps the arm from singularities.
//
// Every mistake is an InputError "FILE[:LINE]: FIELD: VALUE: expected ..." naming the joint or
// link (the line is that of its element where it can be found in the text).
RobotModel loadUrdfRobot(const std::string& path, const UrdfOptions& options = {});

}  // namespace glissade
