// libFuzzer target: the CSV files the app reads: commands (run --input, t,vx,vy,vz[,wx,wy,wz])
// for a 3-D and a 6-D robot, and the virtual gamepad's script (gui --virtual-gamepad).
#include "fuzz_input.h"
#include "glissade/io/command_script.h"
#include "input/virtual_gamepad_script.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string path = glissade::fuzz::writeInput(data, size, "commands.csv");
  glissade::fuzz::refuseOrRead([&] { glissade::CommandScript::load(path, 3); });
  glissade::fuzz::refuseOrRead([&] { glissade::CommandScript::load(path, 6); });
  glissade::fuzz::refuseOrRead([&] { glissade::VirtualGamepadScript::load(path); });
  return 0;
}
