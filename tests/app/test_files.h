// Files for the app's command-line tests: a fresh directory per test (test_directory.h), and PNG
// headers.
#pragma once

#include <gtest/gtest.h>

#include <fstream>
#include <string>
#include <utility>

#include "test_directory.h"

namespace glissade::testing {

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
