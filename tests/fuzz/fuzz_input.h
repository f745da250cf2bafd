// What every fuzz target shares: the input bytes as a file of a given name (the readers take
// paths, as the app does), in a directory of this process's own, and the rule that a reader
// may refuse any input with an exception but never crash, leak or misbehave (ASan, UBSan).
#pragma once

#include <unistd.h>

#include <cstddef>
#include <cstdint>
#include <exception>
#include <filesystem>
#include <fstream>
#include <string>

namespace glissade::fuzz {

// A directory for this process's inputs (libFuzzer may run several workers at once).
inline const std::string& workDirectory() {
  static const std::string dir = [] {
    const std::string d = std::filesystem::temp_directory_path().string() + "/glissade-fuzz-" +
                          std::to_string(getpid());
    std::filesystem::create_directories(d);
    return d;
  }();
  return dir;
}

// Writes the input as workDirectory()/name and returns the path.
inline std::string writeInput(const std::uint8_t* data, std::size_t size, const std::string& name) {
  const std::string path = workDirectory() + "/" + name;
  std::ofstream(path, std::ios::binary).write(reinterpret_cast<const char*>(data),
                                              static_cast<std::streamsize>(size));
  return path;
}

// Runs `read`; an exception is a refusal (the app reports it and exits with code 2).
template <typename Read>
void refuseOrRead(Read read) {
  try {
    read();
  } catch (const std::exception&) {
  }
}

}  // namespace glissade::fuzz
