// libFuzzer target: the scene reader (assets/scenes/*.yaml), robots by name from assets/.
#include "fuzz_input.h"
#include "glissade/scene/scene.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string path = glissade::fuzz::writeInput(data, size, "scene.yaml");
  glissade::fuzz::refuseOrRead(
      [&] { glissade::loadScene(path, glissade::fuzz::workDirectory() + "/cache"); });
  return 0;
}
