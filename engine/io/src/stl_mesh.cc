#include "glissade/io/stl_mesh.h"

#include <charconv>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <fstream>
#include <iterator>
#include <string_view>

#include "glissade/io/input_error.h"

namespace glissade {
namespace {

constexpr std::size_t kBinaryHeader = 84;    // 80 bytes of header, a 32-bit count
constexpr std::size_t kBinaryTriangle = 50;  // 12 floats, a 16-bit attribute

std::uint32_t littleEndian32(const unsigned char* b) {
  return static_cast<std::uint32_t>(b[0]) | static_cast<std::uint32_t>(b[1]) << 8 |
         static_cast<std::uint32_t>(b[2]) << 16 | static_cast<std::uint32_t>(b[3]) << 24;
}

float littleEndianFloat(const unsigned char* b) {
  const std::uint32_t bits = littleEndian32(b);
  float value;
  std::memcpy(&value, &bits, sizeof value);
  return value;
}

bool equalsIgnoringCase(std::string_view a, std::string_view b) {
  if (a.size() != b.size()) return false;
  for (std::size_t i = 0; i < a.size(); ++i) {
    const char x = a[i] >= 'A' && a[i] <= 'Z' ? static_cast<char>(a[i] - 'A' + 'a') : a[i];
    if (x != b[i]) return false;
  }
  return true;
}

bool isSpace(char c) { return c == ' ' || c == '\t' || c == '\n' || c == '\r' || c == '\v' || c == '\f'; }

// A word as an error shows it: at most 40 bytes, bytes that are not printable ASCII as '?'
std::string shownStlWord(std::string_view word) {
  if (word.empty()) return "(nothing)";
  std::string out(word.substr(0, 40));
  for (char& c : out) {
    if (static_cast<unsigned char>(c) < 0x20 || static_cast<unsigned char>(c) > 0x7e) c = '?';
  }
  return word.size() > 40 ? out + "..." : out;
}

std::string stlCoordinates(const Eigen::Vector3d& v) {
  return std::to_string(v.x()) + " " + std::to_string(v.y()) + " " + std::to_string(v.z());
}

// An ASCII STL begins with "solid" and holds text: no control bytes in its first kilobyte
bool looksAscii(std::string_view bytes) {
  std::size_t at = 0;
  while (at < bytes.size() && isSpace(bytes[at])) ++at;
  if (bytes.size() < at + 5 || !equalsIgnoringCase(bytes.substr(at, 5), "solid")) return false;
  if (bytes.size() > at + 5 && !isSpace(bytes[at + 5])) return false;
  const std::size_t end = std::min<std::size_t>(bytes.size(), 1024);
  for (std::size_t i = 0; i < end; ++i) {
    const unsigned char c = static_cast<unsigned char>(bytes[i]);
    if (c < 0x20 && !isSpace(static_cast<char>(c))) return false;
  }
  return true;
}

TriangleSoup readBinary(const std::string& path, std::string_view bytes) {
  if (bytes.size() < kBinaryHeader) {
    throw InputError(path, 0, "header", std::to_string(bytes.size()) + " bytes",
                     "a binary STL's 80-byte header and 4-byte triangle count, or an ASCII STL "
                     "beginning with 'solid'");
  }
  const auto* data = reinterpret_cast<const unsigned char*>(bytes.data());
  const std::uint32_t count = littleEndian32(data + 80);
  if (count == 0) throw InputError(path, 0, "triangle count", "0", "at least one triangle");
  // the count is checked against the file before anything is allocated (64-bit: no overflow)
  const std::uint64_t held = (bytes.size() - kBinaryHeader) / kBinaryTriangle;
  if (count > held) {
    throw InputError(path, 0, "triangle count", std::to_string(count),
                     "at most " + std::to_string(held) + " triangles, as many as the file's " +
                         std::to_string(bytes.size()) + " bytes hold (is it truncated?)");
  }
  TriangleSoup soup;
  soup.vertices.reserve(3 * static_cast<std::size_t>(count));
  soup.triangles.reserve(count);
  for (std::uint32_t t = 0; t < count; ++t) {
    // the normal (12 bytes) is left out: the corners' order gives the orientation
    const unsigned char* corner = data + kBinaryHeader + kBinaryTriangle * t + 12;
    for (int k = 0; k < 3; ++k, corner += 12) {
      const Eigen::Vector3d v(littleEndianFloat(corner), littleEndianFloat(corner + 4),
                              littleEndianFloat(corner + 8));
      if (!v.allFinite()) {
        throw InputError(path, 0, "triangle " + std::to_string(t + 1) + " vertex " + std::to_string(k + 1),
                         stlCoordinates(v), "finite coordinates");
      }
      soup.vertices.push_back(v);
    }
    const int first = static_cast<int>(3 * t);
    soup.triangles.push_back({first, first + 1, first + 2});
  }
  return soup;
}

// The words of an ASCII STL with their lines.
class StlWords {
 public:
  explicit StlWords(std::string_view text) : text_(text) {}

  // The next word, empty at the file's end.
  std::string_view next() {
    while (at_ < text_.size() && isSpace(text_[at_])) advance();
    const std::size_t start = at_;
    while (at_ < text_.size() && !isSpace(text_[at_])) ++at_;
    word_line_ = line_;
    return text_.substr(start, at_ - start);
  }

  // Skips the rest of the line (a solid's name).
  void skipLine() {
    while (at_ < text_.size() && text_[at_] != '\n' && text_[at_] != '\r') ++at_;
  }

  // The line of the last word (from 1).
  int line() const { return word_line_; }

 private:
  // one character on; \n, \r\n and \r each end a line
  void advance() {
    if (text_[at_] == '\n' || (text_[at_] == '\r' && (at_ + 1 >= text_.size() || text_[at_ + 1] != '\n'))) ++line_;
    ++at_;
  }

  std::string_view text_;
  std::size_t at_ = 0;
  int line_ = 1;
  int word_line_ = 1;
};

TriangleSoup readAscii(const std::string& path, std::string_view text) {
  StlWords words(text);
  TriangleSoup soup;
  auto expect = [&](std::string_view keyword, const char* expected) {
    const std::string_view word = words.next();
    if (!equalsIgnoringCase(word, keyword)) {
      throw InputError(path, words.line(), "keyword", word.empty() ? "(the file's end)" : shownStlWord(word), expected);
    }
  };
  auto number = [&](const char* field) {
    std::string_view word = words.next();
    const int line = words.line();
    if (!word.empty() && word[0] == '+') word.remove_prefix(1);
    double value = 0.0;
    const auto [stop, error] = std::from_chars(word.data(), word.data() + word.size(), value);
    if (word.empty() || error != std::errc() || stop != word.data() + word.size()) {
      throw InputError(path, line, field, word.empty() ? "(the file's end)" : shownStlWord(word), "a number");
    }
    if (!std::isfinite(value)) throw InputError(path, line, field, shownStlWord(word), "a finite number");
    return value;
  };

  int endsolid_line = 1;
  std::string_view word = words.next();
  while (!word.empty()) {
    // a solid: its name, then facets up to endsolid
    if (!equalsIgnoringCase(word, "solid")) {
      throw InputError(path, words.line(), "keyword", shownStlWord(word), "'solid' (an ASCII STL) or the file's end");
    }
    words.skipLine();
    for (;;) {
      word = words.next();
      if (word.empty()) {
        throw InputError(path, words.line(), "file", "ends inside a solid",
                         "'facet' or 'endsolid' (is the file truncated?)");
      }
      if (equalsIgnoringCase(word, "endsolid")) {
        endsolid_line = words.line();
        break;
      }
      if (!equalsIgnoringCase(word, "facet")) {
        throw InputError(path, words.line(), "keyword", shownStlWord(word), "'facet' or 'endsolid'");
      }
      expect("normal", "'normal' after 'facet'");
      for (const char* n : {"normal x", "normal y", "normal z"}) number(n);
      expect("outer", "'outer loop'");
      expect("loop", "'outer loop'");
      // three corners or more (a fan)
      const int first = static_cast<int>(soup.vertices.size());
      int corners = 0;
      for (word = words.next(); equalsIgnoringCase(word, "vertex"); word = words.next()) {
        const double x = number("vertex x"), y = number("vertex y"), z = number("vertex z");
        soup.vertices.emplace_back(x, y, z);
        if (++corners >= 3) soup.triangles.push_back({first, first + corners - 2, first + corners - 1});
      }
      if (!equalsIgnoringCase(word, "endloop")) {
        throw InputError(path, words.line(), "keyword", word.empty() ? "(the file's end)" : shownStlWord(word),
                         "'vertex' or 'endloop'");
      }
      if (corners < 3) {
        throw InputError(path, words.line(), "facet", std::to_string(corners) + " vertices",
                         "a facet of at least 3 vertices");
      }
      expect("endfacet", "'endfacet' after 'endloop'");
    }
    words.skipLine();
    word = words.next();
  }
  if (soup.triangles.empty()) {
    throw InputError(path, endsolid_line, "facets", "none", "an STL with at least one facet");
  }
  return soup;
}

}  // namespace

TriangleSoup readStlMesh(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw InputError(path, 0, "file", path, "an STL file that can be read");
  const std::string bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  if (bytes.size() >= kBinaryHeader) {
    // SolidWorks and others begin binary headers with "solid": the size decides first
    const auto* data = reinterpret_cast<const unsigned char*>(bytes.data());
    const std::uint64_t count = littleEndian32(data + 80);
    if (count > 0 && bytes.size() == kBinaryHeader + kBinaryTriangle * count) return readBinary(path, bytes);
  }
  if (looksAscii(bytes)) return readAscii(path, bytes);
  return readBinary(path, bytes);
}

}  // namespace glissade
