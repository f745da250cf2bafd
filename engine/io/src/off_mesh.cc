#include "glissade/io/off_mesh.h"

#include <charconv>
#include <cmath>
#include <cstdint>
#include <fstream>
#include <iterator>
#include <string_view>
#include <vector>

#include "glissade/io/input_error.h"

namespace glissade {
namespace {

constexpr std::int64_t kMostCount = 1'000'000'000;

bool separates(char c) { return c == ' ' || c == '\t' || c == '\v' || c == '\f'; }

// A word as an error shows it: at most 40 bytes, bytes that are not printable ASCII as '?'
std::string shown(std::string_view word) {
  if (word.empty()) return "(nothing)";
  std::string out(word.substr(0, 40));
  for (char& c : out) {
    if (static_cast<unsigned char>(c) < 0x20 || static_cast<unsigned char>(c) > 0x7e) c = '?';
  }
  return word.size() > 40 ? out + "..." : out;
}

// The whole word as a number of type T (a leading '+' allowed); false for anything else
template <typename T>
bool parseWhole(std::string_view word, T* value) {
  if (!word.empty() && word[0] == '+') word.remove_prefix(1);
  const char* end = word.data() + word.size();
  const auto [stop, error] = std::from_chars(word.data(), end, *value);
  return error == std::errc() && stop == end && !word.empty();
}

bool parseNumber(std::string_view word, double* value) { return parseWhole(word, value); }
bool parseInteger(std::string_view word, std::int64_t* value) { return parseWhole(word, value); }

bool allDigits(std::string_view word) {
  if (word.empty()) return false;
  for (char c : word) {
    if (c < '0' || c > '9') return false;
  }
  return true;
}

// The file's lines that hold words: '#' comments and blank lines skipped, lines ended by \n,
// \r\n or \r.
class OffLines {
 public:
  explicit OffLines(std::string_view text) : text_(text) {}

  // The next line's words; false at the file's end.
  bool next(std::vector<std::string_view>* words) {
    words->clear();
    while (words->empty() && at_ < text_.size()) {
      ++line_;
      std::size_t end = at_;
      while (end < text_.size() && text_[end] != '\n' && text_[end] != '\r') ++end;
      std::string_view content = text_.substr(at_, end - at_);
      at_ = end;
      if (at_ < text_.size() && text_[at_] == '\r') ++at_;
      if (at_ < text_.size() && text_[at_] == '\n') ++at_;
      const std::size_t comment = content.find('#');
      if (comment != std::string_view::npos) content = content.substr(0, comment);
      std::size_t i = 0;
      while (i < content.size()) {
        if (separates(content[i])) {
          ++i;
          continue;
        }
        const std::size_t start = i;
        while (i < content.size() && !separates(content[i])) ++i;
        words->push_back(content.substr(start, i - start));
      }
    }
    return !words->empty();
  }

  int line() const { return line_; }

 private:
  std::string_view text_;
  std::size_t at_ = 0;
  int line_ = 0;
};

std::string readBytes(const std::string& path) {
  std::ifstream file(path, std::ios::binary);
  if (!file) throw InputError(path, 0, "file", path, "a readable OFF file");
  std::string data((std::istreambuf_iterator<char>(file)), std::istreambuf_iterator<char>());
  if (data.empty()) throw InputError(path, 0, "file", "(empty file)", "an OFF file");
  const auto starts = [&](const char* bytes, std::size_t n) { return data.compare(0, n, bytes, n) == 0; };
  if (starts("\xfe\xff", 2) || starts("\xff\xfe", 2) || starts("\0\0\xfe\xff", 4)) {
    throw InputError(path, 1, "file", "a UTF-16 or UTF-32 byte order mark", "an OFF file in ASCII or UTF-8");
  }
  if (starts("\xef\xbb\xbf", 3)) data.erase(0, 3);
  return data;
}

}  // namespace

TriangleSoup readOffMesh(const std::string& path, bool allow_points_only) {
  const std::string data = readBytes(path);
  OffLines lines(data);
  std::vector<std::string_view> words;
  if (!lines.next(&words)) throw InputError(path, lines.line(), "file", "only comments", "an OFF file");

  // the keyword [ST][C][N][4][n]OFF, or the counts alone
  const std::string_view keyword = words[0];
  std::size_t at = 0;
  if (keyword.substr(at, 2) == "ST") at += 2;
  if (keyword.substr(at, 1) == "C") at += 1;
  if (keyword.substr(at, 1) == "N") at += 1;
  bool homogeneous = keyword.substr(at, 1) == "4";
  if (homogeneous) at += 1;
  bool has_dimension = keyword.substr(at, 1) == "n";
  if (has_dimension) at += 1;
  const bool is_keyword =
      keyword.substr(at, 3) == "OFF" && (keyword.size() == at + 3 || allDigits(keyword.substr(at + 3)));
  std::vector<std::string_view> pending;  // the words after the keyword, still to be read
  std::int64_t first_count = 0;
  if (is_keyword) {
    if (keyword.size() > at + 3) pending.push_back(keyword.substr(at + 3));  // ModelNet's "OFF490 518 0"
    pending.insert(pending.end(), words.begin() + 1, words.end());
    if (!pending.empty() && pending[0] == "BINARY") {
      throw InputError(path, lines.line(), "header", shown(keyword) + " BINARY",
                       "an ASCII OFF file (binary OFF is not read: write it as ASCII, or as PLY or STL)");
    }
  } else if (parseInteger(keyword, &first_count)) {
    homogeneous = has_dimension = false;  // no keyword: the counts first ("4 3 5": 4 vertices)
    pending = words;
  } else {
    throw InputError(path, lines.line(), "header", shown(keyword),
                     "an OFF header: [ST][C][N][4][n]OFF and the counts, or the counts alone");
  }
  auto take = [&](const char* what) {
    if (pending.empty()) {
      if (!lines.next(&pending)) {
        throw InputError(path, lines.line(), what, "(end of file)", std::string("the ") + what + " after the header");
      }
    }
  };

  int dimension = 3;
  if (has_dimension) {
    take("dimension");
    std::int64_t value = 0;
    if (!parseInteger(pending[0], &value) || value < 2 || value > 3) {
      throw InputError(path, lines.line(), "dimension", shown(pending[0]),
                       "a vertex dimension of 2 or 3 after nOFF");
    }
    dimension = static_cast<int>(value);
    pending.erase(pending.begin());
  }
  take("counts");
  const int counts_line = lines.line();
  if (pending.size() < 2 || pending.size() > 3) {
    std::string text;
    for (std::string_view w : pending) text += (text.empty() ? "" : " ") + shown(w);
    throw InputError(path, counts_line, "counts", text,
                     "the counts alone on their line: vertices, faces and, optionally, edges");
  }
  std::int64_t counts[3] = {0, 0, 0};
  for (std::size_t i = 0; i < pending.size(); ++i) {
    if (!parseInteger(pending[i], &counts[i]) || counts[i] < 0 || counts[i] > kMostCount) {
      static const char* const kNames[] = {"vertex count", "face count", "edge count"};
      throw InputError(path, counts_line, kNames[i], shown(pending[i]), "an integer in [0, 1e9]");
    }
  }
  const std::int64_t vertex_count = counts[0];
  const std::int64_t face_count = counts[1];
  if (vertex_count == 0) {
    throw InputError(path, counts_line, "vertex count", "0", "at least one vertex");
  }

  // grown as the lines are read, never reserved from the counts: the file bounds what is held
  TriangleSoup soup;
  const std::size_t values = static_cast<std::size_t>(dimension + (homogeneous ? 1 : 0));
  const auto ended = [&](const char* what, std::int64_t read, std::int64_t declared) {
    return InputError(path, lines.line(), what,
                      "the file ends after " + std::to_string(read) + " of " + std::to_string(declared),
                      "as many as the counts on line " + std::to_string(counts_line) + " declare");
  };
  for (std::int64_t v = 0; v < vertex_count; ++v) {
    if (!lines.next(&words)) throw ended("vertices", v, vertex_count);
    const std::string field = "vertex " + std::to_string(v + 1);
    if (words.size() < values) {
      throw InputError(path, lines.line(), field, std::to_string(words.size()) + " values",
                       std::to_string(values) + " coordinates" + (homogeneous ? " (x y z w)" : ""));
    }
    double p[4] = {0.0, 0.0, 0.0, 1.0};
    for (std::size_t i = 0; i < values; ++i) {
      const std::size_t slot = homogeneous && i == values - 1 ? 3 : i;
      if (!parseNumber(words[i], &p[slot]) || !std::isfinite(p[slot])) {
        throw InputError(path, lines.line(), field, shown(words[i]), "a finite number");
      }
    }
    if (p[3] == 0.0) throw InputError(path, lines.line(), field, "w = 0", "a homogeneous coordinate w other than 0");
    Eigen::Vector3d point(p[0] / p[3], p[1] / p[3], p[2] / p[3]);
    if (!point.allFinite()) {
      throw InputError(path, lines.line(), field, shown(words[values - 1]), "a w that keeps x/w, y/w, z/w finite");
    }
    soup.vertices.push_back(point);
  }
  std::vector<int> polygon;
  for (std::int64_t f = 0; f < face_count; ++f) {
    if (!lines.next(&words)) throw ended("faces", f, face_count);
    const std::string field = "face " + std::to_string(f + 1);
    std::int64_t n = 0;
    if (!parseInteger(words[0], &n) || n < 0) {
      throw InputError(path, lines.line(), field, shown(words[0]), "a vertex count (an integer >= 0) first");
    }
    if (n > static_cast<std::int64_t>(words.size()) - 1) {
      throw InputError(path, lines.line(), field,
                       std::to_string(n) + " vertices, " + std::to_string(words.size() - 1) + " values after the count",
                       "as many vertex indices on the face's line as its count");
    }
    polygon.clear();
    for (std::int64_t i = 1; i <= n; ++i) {
      std::int64_t index = 0;
      if (!parseInteger(words[static_cast<std::size_t>(i)], &index) || index < 0 || index >= vertex_count) {
        throw InputError(path, lines.line(), field + " vertex " + std::to_string(i),
                         shown(words[static_cast<std::size_t>(i)]),
                         "a vertex index in 0.." + std::to_string(vertex_count - 1));
      }
      polygon.push_back(static_cast<int>(index));
    }
    for (std::size_t i = 2; i < polygon.size(); ++i) {
      soup.triangles.push_back({polygon[0], polygon[i - 1], polygon[i]});
    }
  }
  if (soup.triangles.empty() && !allow_points_only) {
    throw InputError(path, 0, "file", std::to_string(soup.vertices.size()) + " points, no faces",
                     "a triangle mesh");
  }
  return soup;
}

}  // namespace glissade
