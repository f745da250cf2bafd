// A window's frame as a PNG file: what both study windows save for --screenshot and --screens.
#pragma once

#include <string>

namespace glissade {

// Writes the back buffer of the window whose context is current (`width` x `height` [px], the
// frame drawn but not yet shown) to `path` as a PNG. Throws InputError if it cannot be written.
void writeBackBufferPng(const std::string& path, int width, int height);

}  // namespace glissade
