// libFuzzer target: the robot file reader (assets/robots/*.yaml).
#include "fuzz_input.h"
#include "glissade/scene/robot_file.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  glissade::fuzz::refuseOrRead([&] { glissade::parseRobot(text, "fuzz.yaml"); });
  return 0;
}
