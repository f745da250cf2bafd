// Reading a serial arm from a MuJoCo MJCF file (MuJoCo's own compiler, Debian's libmujoco-dev)
// into a validated RobotModel, by the same chain and capsule rules as a URDF.
#pragma once

#include <string>

#include "glissade/kinematics/robot_model.h"
#include "glissade/scene/urdf_robot.h"

namespace glissade {

// Reads the chain from body options.base_link (empty: the world body) to body options.tip_link
// (empty: the only leaf below the base) of the MJCF file at `path`. MuJoCo compiles the file
// (its includes, defaults, degrees or radians, meshes and their scale, each body's frame), and
// glissade reads the compiled model:
// - every body of the chain with one hinge or slide joint is a glissade joint (turning about,
//   or sliding along, the joint's axis through its anchor: glissade's link frame i is the
//   body's frame moved to the anchor and turned so that z is the axis, with sign +1 and offset
//   -qpos0, the joint's `ref`, so that q is MuJoCo's qpos); a body of the chain without a joint
//   is welded to the one before it; a ball or free joint, or several joints in one chain body,
//   are refused with the body's line;
// - a hinge without limits is continuous, a slide without limits is refused; speed limits are
//   options.default_speed_limit (MJCF has none), torque limits the force range of an actuator
//   on the joint (times its gear), else options.default_torque_limit;
// - bodies off the chain (fingers below the tip, a camera mount) are carried as fixed geometry
//   of the chain body they hang from, their joints at options.joint_positions (else 0,
//   clamped into their range), their mass included;
// - collision geoms (those with a non-zero contype or conaffinity) become capsules that contain
//   them: sphere and capsule exactly, a cylinder its capsule, a box or an ellipsoid the capsule
//   of its box (chain_parts::boxCapsule), a mesh at most options.mesh_parts capsules around its
//   triangles as MuJoCo placed them (enclosingCapsules, fitted at each load); a plane or a
//   height field on a moving body is refused; geoms of the world body are not the robot's.
// The end effector is the tip body's frame. MJCF has no singularity models: none are made.
// Every mistake is an InputError naming the file (MuJoCo's own message, with its line, when it
// does not compile; the body's or joint's line for glissade's checks).
RobotModel loadMjcfRobot(const std::string& path, const UrdfOptions& options = {});

// True if the file at `path` is MJCF (its first element is <mujoco>); false for anything else,
// a URDF's <robot> among them, and for a file that cannot be read.
bool isMjcfFile(const std::string& path);

}  // namespace glissade
