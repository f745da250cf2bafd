// A directory of the running test's own, for the files it writes: ctest runs the tests as
// processes side by side, in one temporary directory.
#pragma once

#include <gtest/gtest.h>

#include <filesystem>
#include <string>

namespace glissade::testing {

// TempDir()/SUITE.TEST, the running test's directory (not created)
inline std::string testDirectoryPath() {
  const ::testing::TestInfo* test = ::testing::UnitTest::GetInstance()->current_test_info();
  return ::testing::TempDir() + "/" + test->test_suite_name() + "." + test->name();
}

// TempDir()/SUITE.TEST, created if needed and kept across calls within the test.
inline std::string testDirectory() {
  const std::string dir = testDirectoryPath();
  std::filesystem::create_directories(dir);
  return dir;
}

// The same directory, emptied first (what an earlier run of the test left is gone).
inline std::string freshTestDirectory() {
  std::filesystem::remove_all(testDirectoryPath());
  return testDirectory();
}

// A fresh, empty directory for the running test, named `prefix` + the test's name (ctest runs
// tests in parallel).
inline std::string testDirectory(const std::string& prefix) {
  const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
  const std::string dir = ::testing::TempDir() + "/" + prefix + info->name();
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  return dir;
}

}  // namespace glissade::testing
