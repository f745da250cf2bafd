// Reading a robot description (assets/robots/*.yaml, or a URDF) into a validated RobotModel.
#pragma once

#include <string>

#include "glissade/kinematics/robot_model.h"
#include "glissade/scene/urdf_robot.h"

namespace glissade {

// Reads and validates a robot file: glissade's YAML (schema in assets/robots/README.md) or, for
// a .urdf, a URDF serial arm (loadUrdfRobot with its defaults). Every mistake is an InputError
// naming the file, the line, the field, the value and what was expected.
RobotModel loadRobotFile(const std::string& path);

// The same with the chain of a URDF chosen (urdf.base_link, urdf.tip_link, the positions of the
// joints below the tip: `--base`, `--tip`, a scene's `robot: {file, base, tip}`). A YAML robot
// is its own chain: a base, a tip or joint positions for one are an InputError, and so is a
// .xacro file (with the command that expands it).
RobotModel loadRobotFile(const std::string& path, const UrdfOptions& urdf);

// Parses a robot description from text, reported as coming from `name`.
RobotModel parseRobot(const std::string& text, const std::string& name);

// Resolves a robot argument: an existing path, or a name under assets/robots/ ("ur5" gives
// ur5.yaml, else ur5.urdf; "ur5.urdf" names that file).
std::string resolveRobotPath(const std::string& name_or_path);

// The assets/ directory: $GLISSADE_ASSETS if set, else the source tree's assets/.
std::string assetDirectory();

// True if `path` names a regular file (false, never an exception, for any odd path).
bool isFile(const std::string& path);

}  // namespace glissade
