#include "glissade/engine/off_header.h"

#include <algorithm>
#include <cstdint>
#include <fstream>
#include <iterator>

#include "glissade/engine/input_error.h"

namespace glissade {
namespace {

constexpr std::uint32_t kMostCount = 1'000'000'000;

bool isBlank(char c) { return c == ' ' || c == '\t' || c == '\r' || c == '\n'; }

// assimp's NextToken: skips blanks, line ends and '#' comments (each to its line's end: \r, \n
// or \0). `car` always points inside a string that ends with \0.
void nextToken(const char** car, const char* end) {
  while (isBlank(**car)) ++*car;
  while (*car < end && (**car == '#' || **car == '\n' || **car == '\r')) {
    while (**car != '\r' && **car != '\n' && **car != '\0') ++*car;
    while (isBlank(**car)) ++*car;
  }
}

// assimp's strtoul10: the leading digits, wrapped at 32 bits as it wraps them
std::uint32_t leadingDigits(const char** car) {
  std::uint32_t value = 0;
  while (**car >= '0' && **car <= '9') {
    value = value * 10 + static_cast<std::uint32_t>(**car - '0');
    ++*car;
  }
  return value;
}

// The values from `car` on up to the first \0 (where assimp's line reader stops): words between
// blanks, form feeds and vertical tabs, '#' comments skipped to their line's end
std::int64_t countValues(const char* car) {
  std::int64_t values = 0;
  auto separates = [](char c) { return isBlank(c) || c == '\f' || c == '\v'; };
  while (*car != '\0') {
    if (separates(*car)) {
      ++car;
    } else if (*car == '#') {
      while (*car != '\0' && *car != '\r' && *car != '\n') ++car;
    } else {
      ++values;
      while (*car != '\0' && !separates(*car)) ++car;
    }
  }
  return values;
}

}  // namespace

OffCounts checkOffFile(const std::string& path) {
  std::ifstream file(path, std::ios::binary);
  if (!file) throw InputError(path, 0, "file", path, "a readable OFF file");
  std::string data((std::istreambuf_iterator<char>(file)), std::istreambuf_iterator<char>());
  if (data.empty()) throw InputError(path, 0, "file", "(empty file)", "an OFF file");
  // assimp converts a UTF-16 or UTF-32 text to UTF-8 first, and drops a UTF-8 byte order mark
  const auto starts = [&](const char* bytes, std::size_t n) { return data.compare(0, n, bytes, n) == 0; };
  if (starts("\xfe\xff", 2) || starts("\xff\xfe", 2) || starts("\0\0\xfe\xff", 4)) {
    throw InputError(path, 1, "file", "a UTF-16 or UTF-32 byte order mark", "an OFF file in ASCII or UTF-8");
  }
  if (starts("\xef\xbb\xbf", 3)) data.erase(0, 3);
  data.push_back('\0');

  // the header as assimp 5.2 reads it (code/AssetLib/OFF/OFFLoader.cpp): optional ST, C, N, 4
  // and n prefixes, then OFF; or, without the keyword, the counts first (and then a 4 read as
  // the homogeneous prefix is a digit of the first count: "4 3 5" is 3 vertices and 5 faces)
  const char* const begin = data.data();
  const char* const end = begin + data.size();
  const char* car = begin;
  auto lineAt = [&](const char* at) { return 1 + static_cast<int>(std::count(begin, at, '\n')); };
  auto word = [&](const char* at) {
    const char* stop = at;
    while (*stop != '\0' && !isBlank(*stop) && stop - at < 40) ++stop;
    return stop == at ? std::string("(end of file)") : std::string(at, stop);
  };
  nextToken(&car, end);
  const char* const keyword = car;
  bool has_dimension = false;
  std::uint32_t dimensions = 3;
  if (car < end - 2 && car[0] == 'S' && car[1] == 'T') car += 2;
  if (car < end - 1 && car[0] == 'C') ++car;
  if (car < end - 1 && car[0] == 'N') ++car;
  if (car < end - 1 && car[0] == '4') ++car;
  if (car < end - 1 && car[0] == 'n') {
    has_dimension = true;
    ++car;
  }
  if (car < end - 3 && car[0] == 'O' && car[1] == 'F' && car[2] == 'F') {
    car += 3;
    nextToken(&car, end);
  } else {
    nextToken(&car, end);
    if (car >= end - 1 || *car < '0' || *car > '9') {
      throw InputError(path, lineAt(keyword), "header", word(keyword),
                       "an OFF header: [ST][C][N][4][n]OFF and the counts, or the counts alone");
    }
  }
  if (has_dimension) {
    const char* at = car;
    dimensions = leadingDigits(&car);
    nextToken(&car, end);
    if (dimensions < 1 || dimensions > 3) {
      throw InputError(path, lineAt(at), "dimension", word(at), "a vertex dimension of 1 to 3 after nOFF");
    }
  }
  nextToken(&car, end);
  const char* const counts_at = car;
  const std::uint32_t vertices = leadingDigits(&car);
  nextToken(&car, end);
  const std::uint32_t faces = leadingDigits(&car);
  nextToken(&car, end);
  leadingDigits(&car);  // the edge count, unused
  nextToken(&car, end);

  const OffCounts declared{vertices, faces};
  const std::string text = std::to_string(vertices) + " vertices, " + std::to_string(faces) + " faces";
  if (vertices == 0 || faces == 0) {
    throw InputError(path, lineAt(counts_at), "counts", text, "at least one vertex and one face");
  }
  if (vertices > kMostCount || faces > kMostCount) {
    throw InputError(path, lineAt(counts_at), "counts", text, "at most 1e9 of each");
  }
  // each vertex needs its coordinates (3, or the dimension after nOFF) and each face one value
  // (its count): so what assimp allocates is bounded by the file's size
  const std::int64_t needed = dimensions * declared.vertices + declared.faces;
  const std::int64_t held = countValues(car);
  if (held < needed) {
    throw InputError(path, lineAt(counts_at), "counts", text,
                     "counts the file can hold (it has " + std::to_string(held) + " values after them, " +
                         std::to_string(needed) + " needed)");
  }
  return declared;
}

}  // namespace glissade
