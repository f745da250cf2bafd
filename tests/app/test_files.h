// Files for the app's command-line tests: a fresh directory per test, and PNG headers.
#pragma once

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <string>
#include <utility>

namespace glissade::testing {

// A fresh, empty directory for the running test, named `prefix` + the test's name (ctest runs
// tests in parallel).
inline std::string testDirectory(const std::string& prefix) {
  const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
  const std::string dir = ::testing::TempDir() + "/" + prefix + info->name();
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  return dir;
}

// The width and height stored in a PNG file's header, or (0, 0) if it is not a PNG [px].
inline std::pair<int, int> pngSize(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  unsigned char b[24] = {0};
  in.read(reinterpret_cast<char*>(b), 24);
  if (!in || b[1] != 'P' || b[2] != 'N' || b[3] != 'G') return {0, 0};
  return {b[16] << 24 | b[17] << 16 | b[18] << 8 | b[19],
          b[20] << 24 | b[21] << 16 | b[22] << 8 | b[23]};
}

}  // namespace glissade::testing
