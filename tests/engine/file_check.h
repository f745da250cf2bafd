// What the tests of the file checks (PLY header, OFF counts) share: bytes written to a file of
// the test's temporary directory, and the message a check refuses them with.
#pragma once

#include <gtest/gtest.h>

#include <fstream>
#include <string>

#include "glissade/engine/input_error.h"

namespace glissade::testing {

// Writes `bytes` to TempDir()/name and returns the path.
inline std::string writeTempFile(const std::string& name, const std::string& bytes) {
  const std::string path = ::testing::TempDir() + "/" + name;
  std::ofstream(path, std::ios::binary) << bytes;
  return path;
}

// The message of the InputError that check(path) throws on `bytes` written as `name`, or ""
// when it throws none.
template <typename Check>
std::string refusalOf(Check check, const std::string& name, const std::string& bytes) {
  const std::string path = writeTempFile(name, bytes);
  try {
    check(path);
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

}  // namespace glissade::testing
