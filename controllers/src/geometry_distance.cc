#include "glissade/controllers/geometry_distance.h"

namespace glissade {

std::vector<ArmCapsule> armCapsules(const RobotModel& robot) {
  std::vector<ArmCapsule> out;
  for (int i = 0; i < robot.link_count(); ++i) {
    for (const CapsuleModel& c : robot.links[i].capsules) out.push_back({i, c});
  }
  return out;
}

}  // namespace glissade
