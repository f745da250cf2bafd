// PNG frames: what is written reads back bit for bit with libpng; bad input names the path.
#include "render/png_writer.h"

#include <gtest/gtest.h>
#include <png.h>

#include <cstring>
#include <filesystem>
#include <random>
#include <string>

#include "glissade/io/input_error.h"
#include "test_directory.h"

namespace glissade {
namespace {

// A fresh directory for the running test (ctest runs tests in parallel).
using glissade::testing::freshTestDirectory;

std::vector<std::uint8_t> randomRgba(int width, int height, unsigned seed) {
  std::mt19937 rng(seed);
  std::uniform_int_distribution<int> byte(0, 255);
  std::vector<std::uint8_t> rgba(static_cast<std::size_t>(width) * height * 4);
  for (auto& b : rgba) b = static_cast<std::uint8_t>(byte(rng));
  return rgba;
}

// A PNG file as libpng reads it: its header and its pixels as 8-bit RGBA, top row first.
struct ReadPng {
  png_uint_32 width = 0, height = 0;
  png_uint_32 format = 0;  // the file's own format, before conversion
  std::vector<std::uint8_t> rgba;
};

ReadPng readPng(const std::string& path) {
  ReadPng out;
  png_image image;
  std::memset(&image, 0, sizeof(image));
  image.version = PNG_IMAGE_VERSION;
  if (png_image_begin_read_from_file(&image, path.c_str()) == 0) {
    ADD_FAILURE() << path << ": " << image.message;
    return out;
  }
  out.width = image.width;
  out.height = image.height;
  out.format = image.format;
  image.format = PNG_FORMAT_RGBA;
  out.rgba.resize(PNG_IMAGE_SIZE(image));
  if (png_image_finish_read(&image, nullptr, out.rgba.data(), 0, nullptr) == 0) {
    ADD_FAILURE() << path << ": " << image.message;
    out.rgba.clear();
  }
  png_image_free(&image);
  return out;
}

TEST(WritePng, RandomPixelsReadBackIdentical) {
  const std::string dir = freshTestDirectory();
  // odd sizes, so that no row length is a multiple of anything convenient
  for (const auto& [width, height] : {std::pair{37, 23}, std::pair{1, 1}, std::pair{64, 3}}) {
    const std::vector<std::uint8_t> rgba = randomRgba(width, height, 42);
    const std::string path =
        dir + "/frame_" + std::to_string(width) + "x" + std::to_string(height) + ".png";
    writePng(path, width, height, rgba);
    const ReadPng png = readPng(path);
    EXPECT_EQ(png.width, static_cast<png_uint_32>(width));
    EXPECT_EQ(png.height, static_cast<png_uint_32>(height));
    EXPECT_EQ(png.format, static_cast<png_uint_32>(PNG_FORMAT_RGBA));
    ASSERT_EQ(png.rgba.size(), rgba.size());
    // compare pixel by pixel, so a failure says where
    int mismatches = 0;
    for (std::size_t i = 0; i < rgba.size() && mismatches < 10; ++i) {
      if (png.rgba[i] != rgba[i]) {
        ++mismatches;
        ADD_FAILURE() << path << ": pixel " << i / 4 << " channel " << i % 4 << ": read "
                      << int(png.rgba[i]) << ", wrote " << int(rgba[i]);
      }
    }
    EXPECT_EQ(mismatches, 0);
  }
}

TEST(WritePng, OverwritesAnExistingFile) {
  const std::string dir = freshTestDirectory();
  const std::string path = dir + "/frame.png";
  writePng(path, 37, 23, randomRgba(37, 23, 1));
  const std::vector<std::uint8_t> second = randomRgba(5, 7, 2);
  writePng(path, 5, 7, second);
  const ReadPng png = readPng(path);
  EXPECT_EQ(png.width, 5u);
  EXPECT_EQ(png.height, 7u);
  EXPECT_EQ(png.rgba, second);
}

// Runs `f`, expecting an InputError whose message names `path`.
template <typename F>
void expectInputErrorNaming(const std::string& path, F f) {
  try {
    f();
    ADD_FAILURE() << "no InputError for " << path;
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find(path), std::string::npos) << e.what();
  }
}

TEST(WritePng, WrongSizedBufferIsRejectedNamingThePath) {
  const std::string dir = freshTestDirectory();
  const std::string path = dir + "/frame.png";
  const std::vector<std::uint8_t> rgba = randomRgba(37, 23, 42);
  expectInputErrorNaming(path, [&] { writePng(path, 37, 24, rgba); });
  expectInputErrorNaming(path, [&] { writePng(path, 36, 23, rgba); });
  expectInputErrorNaming(path, [&] {
    writePng(path, 37, 23, std::vector<std::uint8_t>(rgba.begin(), rgba.end() - 1));
  });
  expectInputErrorNaming(path, [&] { writePng(path, 0, 0, {}); });
  expectInputErrorNaming(path, [&] { writePng(path, -37, -23, rgba); });
  // nothing is left behind
  EXPECT_FALSE(std::filesystem::exists(path));
}

TEST(WritePng, UnwritablePathIsRejectedNamingIt) {
  const std::string dir = freshTestDirectory();
  const std::vector<std::uint8_t> rgba = randomRgba(37, 23, 42);
  const std::string missing_dir = dir + "/no/such/dir/frame.png";
  expectInputErrorNaming(missing_dir, [&] { writePng(missing_dir, 37, 23, rgba); });
  // a directory where the file should be
  expectInputErrorNaming(dir, [&] { writePng(dir, 37, 23, rgba); });
}

}  // namespace
}  // namespace glissade
