// What the tests of the file checks (PLY header, OFF counts) share: bytes written to a file of
// the test's temporary directory, and the message a check refuses them with.
#pragma once

#include <gtest/gtest.h>

#include <fstream>
#include <string>

#include "glissade/io/input_error.h"

namespace glissade::testing {

// Writes `bytes` to TempDir()/TEST.name, TEST being the running test's full name (ctest runs
// the tests as processes side by side, in one temporary directory), and returns the path.
inline std::string writeTempFile(const std::string& name, const std::string& bytes) {
  const ::testing::TestInfo* test = ::testing::UnitTest::GetInstance()->current_test_info();
  const std::string prefix = test == nullptr ? "" : std::string(test->test_suite_name()) + "." + test->name() + ".";
  const std::string path = ::testing::TempDir() + "/" + prefix + name;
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
