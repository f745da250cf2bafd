// libFuzzer target: the study protocol reader (assets/studies/*.yaml).
#include "fuzz_input.h"
#include "study/protocol.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string path = glissade::fuzz::writeInput(data, size, "protocol.yaml");
  glissade::fuzz::refuseOrRead([&] { glissade::study::loadProtocol(path); });
  return 0;
}
