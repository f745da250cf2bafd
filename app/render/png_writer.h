// Writing frames as PNG files.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

namespace glissade {

// Writes RGBA8 pixels, top row first, to `path` as a PNG. Throws InputError if the file cannot
// be written.
void writePng(const std::string& path, int width, int height, const std::vector<std::uint8_t>& rgba);

}  // namespace glissade
