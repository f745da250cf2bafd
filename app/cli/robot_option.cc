#include "cli/robot_option.h"

#include "glissade/io/input_error.h"
#include "glissade/scene/robot_file.h"

namespace glissade {

RobotModel loadRobotOption(const std::string& robot, const std::string& base, const std::string& tip,
                           const std::string& task_space) {
  UrdfOptions chain;
  chain.base_link = base;
  chain.tip_link = tip;
  if (!task_space.empty()) {
    if (task_space != "twist" && task_space != "translation") {
      throw InputError("--task-space: " + task_space + ": expected twist or translation");
    }
    chain.task_space = task_space == "twist" ? TaskSpace::kTwist : TaskSpace::kTranslation;
  }
  return loadRobotFile(resolveRobotPath(robot), chain);
}

std::string givenChainOption(const std::string& base, const std::string& tip, const std::string& task_space) {
  if (!base.empty()) return "--base: " + base;
  if (!tip.empty()) return "--tip: " + tip;
  if (!task_space.empty()) return "--task-space: " + task_space;
  return "";
}

}  // namespace glissade
