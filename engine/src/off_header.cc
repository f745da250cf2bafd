#include "glissade/engine/off_header.h"

#include <cctype>
#include <charconv>
#include <cstdint>
#include <fstream>

#include "glissade/engine/input_error.h"

namespace glissade {
namespace {

// The next whitespace-separated value, skipping '#' comments to the end of their line; false at
// the end of the file.
bool nextValue(std::istream& in, std::string* value) {
  while (in >> *value) {
    if ((*value)[0] != '#') return true;
    std::string rest;
    std::getline(in, rest);
  }
  return false;
}

// The count a value starts with, as assimp reads it (leading digits; "12x" is 12), saturated
// at the largest int64; false if it does not start with a digit.
bool leadingCount(const std::string& s, std::int64_t* count) {
  if (s.empty() || !std::isdigit(static_cast<unsigned char>(s[0]))) return false;
  const auto [end, error] = std::from_chars(s.data(), s.data() + s.size(), *count);
  if (error == std::errc::result_out_of_range) *count = INT64_MAX;
  return true;
}

}  // namespace

OffCounts checkOffFile(const std::string& path) {
  std::ifstream file(path, std::ios::binary);
  if (!file) throw InputError(path, 0, "file", path, "a readable OFF file");
  std::string keyword, value;
  if (!nextValue(file, &keyword)) return {};
  // what follows "OFF" in the same word is read as the first count, as assimp does ("OFF4 5"
  // declares 4 vertices and 5 faces), and so is the first word of a file without the keyword,
  // which assimp reads as the counts too (found by fuzz_mesh: a 6 GB allocation); a binary
  // file ("OFF BINARY") is left to assimp
  const std::size_t off = keyword.find("OFF");
  std::string pending = off == std::string::npos ? keyword : keyword.substr(off + 3);
  std::int64_t counts[2] = {0, 0};
  for (std::int64_t& c : counts) {
    if (pending.empty() && !nextValue(file, &pending)) return {};
    if (!leadingCount(pending, &c)) return {};
    pending.clear();
  }
  const OffCounts declared{counts[0], counts[1]};
  if (declared.vertices > 1'000'000'000 || declared.faces > 1'000'000'000) {
    throw InputError(path, 0, "counts", std::to_string(declared.vertices) + " vertices, " +
                     std::to_string(declared.faces) + " faces", "at most 1e9 of each");
  }
  const std::int64_t needed = 3 * declared.vertices + declared.faces;
  std::int64_t held = 0;
  nextValue(file, &value);  // the edge count, unused
  while (held < needed && nextValue(file, &value)) ++held;
  if (held < needed) {
    throw InputError(path, 0, "counts",
                     std::to_string(declared.vertices) + " vertices, " + std::to_string(declared.faces) +
                         " faces",
                     "counts the file can hold (it has " + std::to_string(held) + " values after them, " +
                         std::to_string(needed) + " needed)");
  }
  return declared;
}

}  // namespace glissade
