// `--robot NAME|FILE` with `--base LINK`, `--tip LINK` and `--task-space twist|translation`: the
// arm a command works on without a scene (`inspect`, `stress`).
#pragma once

#include <string>

#include "glissade/kinematics/robot_model.h"

namespace glissade {

// Loads the robot `robot` (a name in assets/robots/ or a file) with the chain from `base` to
// `tip` (empty: the description's root and only leaf) and the task space `task_space` (empty:
// twist). Throws InputError naming the option for a bad task space, and the file's own error for
// a bad description.
RobotModel loadRobotOption(const std::string& robot, const std::string& base, const std::string& tip,
                           const std::string& task_space);

// The first of `--base`, `--tip` and `--task-space` given, as "--OPTION: VALUE" for a message;
// "" when none is.
std::string givenChainOption(const std::string& base, const std::string& tip, const std::string& task_space);

}  // namespace glissade
