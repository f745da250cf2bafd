// Reading a serial arm from a URDF file (urdfdom) into a validated RobotModel.
#pragma once

#include <cmath>
#include <map>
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
  double default_linear_speed_limit = 0.5;     // the same for a prismatic joint [m/s]
  double default_torque_limit = 100;           // where <limit effort> is 0 or missing [N m, N]
  int mesh_parts = 6;                          // most capsules one collision mesh becomes
  // positions of joints off the chain (fingers below the tip), carried as fixed geometry
  // [rad or m]; a joint not named here is carried at 0 (clamped into its limits), a mimic
  // joint at multiplier * its leader's position + offset
  std::map<std::string, double> joint_positions;
  std::string cache_directory;                 // for mesh capsules (empty: the scans' cache)
};

// Reads the chain from options.base_link to options.tip_link of the URDF file at `path`.
//
// Revolute, continuous and prismatic joints become glissade joints; fixed joints are folded
// into the next joint's transform (and the links they carry into the link before them);
// floating and planar joints, and mimic joints in the chain, are rejected. Every link off the
// chain (fingers and tool frames below the tip, sensors on a side branch) is carried as fixed
// geometry of the chain link it hangs from, at its joints' positions of
// options.joint_positions (0 by default; a mimic joint follows its leader: multiplier *
// leader + offset), its mass and collision geometry included. URDF joints turn about (or
// slide along) any unit axis, glissade joints about z: glissade's link frame i is URDF's child
// frame turned by a rotation R_align taking z onto the axis, with sign +1 and offset 0, so that
// the two describe the same poses exactly; every link quantity (mass, CoM, inertia, capsules)
// is expressed in that frame. The end effector is the tip link's frame. Collision elements
// become capsules that contain them (cylinder: its axis and radius; sphere: a point and its
// radius; box: its longest axis and half its cross-section's diagonal; mesh: read, scaled and
// enclosed by at most mesh_parts capsules around its triangles, enclosingCapsules, cached by
// cachedMeshCapsules). Mesh files are found as package://PKG/... (PKG in a directory of
// $ROS_PACKAGE_PATH, as <prefix>/share/PKG of $AMENT_PREFIX_PATH, or beside or above the
// URDF), file://PATH, or relative to the URDF. Collision points are placed along every
// capsule, at most min(point_spacing, capsule radius) apart, ends included, so that they cover
// the links. URDF has no singularity models: none are made, and the Jacobian-conditioning
// margin of the controller is what keeps the arm from singularities. A .xacro file is refused
// with the command that expands it. urdfdom's own console output is not shown.
//
// Every mistake is an InputError "FILE[:LINE]: FIELD: VALUE: expected ..." naming the joint or
// link (the line is that of its element where it can be found in the text).
RobotModel loadUrdfRobot(const std::string& path, const UrdfOptions& options = {});

}  // namespace glissade
