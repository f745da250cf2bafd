#include "render/png_writer.h"

#include <png.h>

#include <csetjmp>
#include <cstdio>
#include <memory>

#include "glissade/io/input_error.h"

namespace glissade {

void writePng(const std::string& path, int width, int height,
              const std::vector<std::uint8_t>& rgba) {
  if (width <= 0 || height <= 0 || rgba.size() != static_cast<std::size_t>(width) * height * 4) {
    throw InputError(path, 0, "pixels", std::to_string(rgba.size()) + " bytes",
                     std::to_string(width) + "x" + std::to_string(height) + " RGBA pixels");
  }
  std::unique_ptr<std::FILE, int (*)(std::FILE*)> file(std::fopen(path.c_str(), "wb"), std::fclose);
  if (!file) throw InputError(path, 0, "--out", path, "a writable PNG file path");
  png_structp png = png_create_write_struct(PNG_LIBPNG_VER_STRING, nullptr, nullptr, nullptr);
  png_infop info = png != nullptr ? png_create_info_struct(png) : nullptr;
  if (info == nullptr) {
    png_destroy_write_struct(&png, nullptr);
    throw InputError(path, 0, "--out", path, "memory for a PNG encoder");
  }
  if (setjmp(png_jmpbuf(png))) {
    // libpng reports a failure (a full disk, say) by jumping back here
    png_destroy_write_struct(&png, &info);
    throw InputError(path, 0, "--out", path, "a PNG file that can be written completely");
  }
  png_init_io(png, file.get());
  // frames are written often: fast compression, one cheap filter
  png_set_compression_level(png, 1);
  png_set_filter(png, PNG_FILTER_TYPE_BASE, PNG_FILTER_SUB);
  png_set_IHDR(png, info, width, height, 8, PNG_COLOR_TYPE_RGBA, PNG_INTERLACE_NONE,
               PNG_COMPRESSION_TYPE_BASE, PNG_FILTER_TYPE_BASE);
  png_write_info(png, info);
  for (int y = 0; y < height; ++y) {
    png_write_row(png, rgba.data() + static_cast<std::size_t>(y) * width * 4);
  }
  png_write_end(png, info);
  png_destroy_write_struct(&png, &info);
}

}  // namespace glissade
