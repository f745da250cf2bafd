// libFuzzer target: the URDF robot reader (urdfdom, then glissade's checks).
#include "fuzz_input.h"
#include "glissade/scene/urdf_robot.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string path = glissade::fuzz::writeInput(data, size, "robot.urdf");
  glissade::fuzz::refuseOrRead([&] { glissade::loadUrdfRobot(path); });
  return 0;
}
