// A file name's extension, for the readers that pick a format by it (engine-internal).
#pragma once

#include <algorithm>
#include <cctype>
#include <filesystem>
#include <string>

namespace glissade {

// The extension of `path` with its dot, in lower case ("scan.PLY" gives ".ply"; none gives "").
inline std::string lowerExtension(const std::string& path) {
  std::string ext = std::filesystem::path(path).extension().string();
  std::transform(ext.begin(), ext.end(), ext.begin(), [](unsigned char c) { return std::tolower(c); });
  return ext;
}

}  // namespace glissade
