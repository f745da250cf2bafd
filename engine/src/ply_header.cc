#include "glissade/engine/ply_header.h"

#include <cctype>
#include <charconv>
#include <fstream>
#include <iterator>
#include <sstream>

#include "glissade/engine/input_error.h"

namespace glissade {
namespace {

constexpr std::int64_t kMaxElementCount = 1'000'000'000;
constexpr std::size_t kMostIntegerDigits = 18;  // below 2^63, so that no reader overflows

// The bytes of one value of a PLY type, or 0 when `type` is not one
int typeBytes(const std::string& type) {
  if (type == "char" || type == "uchar" || type == "int8" || type == "uint8") return 1;
  if (type == "short" || type == "ushort" || type == "int16" || type == "uint16") return 2;
  if (type == "int" || type == "uint" || type == "int32" || type == "uint32") return 4;
  if (type == "float" || type == "float32") return 4;
  if (type == "double" || type == "float64") return 8;
  return 0;
}

bool isIntegerType(const std::string& type) {
  return typeBytes(type) != 0 && type.rfind("float", 0) != 0 && type != "double";
}

std::vector<std::string> words(const std::string& line) {
  std::istringstream in(line);
  return {std::istream_iterator<std::string>(in), std::istream_iterator<std::string>()};
}

// Reads a PLY body value by value: ASCII tokens (with their line numbers) or binary bytes.
class BodyReader {
 public:
  BodyReader(std::istream& in, bool ascii, bool big_endian, int header_lines)
      : in_(in), ascii_(ascii), big_endian_(big_endian), line_(header_lines) {
    if (!ascii_) {
      position_ = start_ = in_.tellg();
      in_.seekg(0, std::ios::end);
      size_ = in_.tellg();
    }
  }

  int line() const { return line_; }
  // The ASCII value, if any, that stopped the reader for having too many digits.
  const std::string& longNumber() const { return long_number_; }
  // The values (ASCII) or bytes (binary) of the body read so far; all of them once a skip failed.
  std::int64_t consumed() const { return ascii_ ? tokens_ : position_ - start_; }

  // Skips `n` values of `bytes` each; false where the file ends first.
  bool skipValues(std::int64_t n, int bytes) {
    if (!ascii_) {
      if (n > (size_ - position_) / bytes) {
        position_ = size_;
        return false;
      }
      position_ += n * bytes;
      return true;
    }
    std::string token;
    for (std::int64_t i = 0; i < n; ++i) {
      if (!nextToken(&token)) return false;
    }
    return true;
  }

  // Reads a list count as assimp does: an ASCII token's leading digits (saturating), or a binary
  // integer of `bytes` (unsigned). `text` is the count as written, for an error message.
  bool readCount(int bytes, std::int64_t* count, std::string* text) {
    if (ascii_) {
      if (!nextToken(text)) return false;
      const std::size_t digits = (*text)[0] == '-' || (*text)[0] == '+' ? 1 : 0;
      std::int64_t v = 0;
      for (std::size_t i = digits; i < text->size() && std::isdigit(static_cast<unsigned char>((*text)[i])); ++i) {
        v = v > (std::int64_t{1} << 50) ? v : v * 10 + ((*text)[i] - '0');
      }
      *count = (*text)[0] == '-' && v != 0 ? -v : v;
      return true;
    }
    unsigned char b[4] = {0, 0, 0, 0};
    if (size_ - position_ < bytes) return false;
    in_.seekg(position_);
    if (!in_.read(reinterpret_cast<char*>(b), bytes)) return false;
    position_ += bytes;
    std::uint64_t v = 0;
    for (int i = 0; i < bytes; ++i) v |= std::uint64_t{b[big_endian_ ? bytes - 1 - i : i]} << (8 * i);
    *count = static_cast<std::int64_t>(v);
    *text = std::to_string(v);
    return true;
  }

 private:
  bool nextToken(std::string* token) {
    while (!(words_ >> *token)) {
      std::string text;
      if (!std::getline(in_, text)) return false;
      ++line_;
      words_.clear();
      words_.str(text);
    }
    // assimp's number reader stops inside an integer part that overflows 64 bits and reads the
    // rest as the next value (a fuzzed "099999999999999999999" became a list count of billions)
    const std::size_t sign = (*token)[0] == '-' || (*token)[0] == '+' ? 1 : 0;
    std::size_t digits = 0;
    while (sign + digits < token->size() && std::isdigit(static_cast<unsigned char>((*token)[sign + digits]))) ++digits;
    if (digits > kMostIntegerDigits) {
      long_number_ = *token;
      return false;
    }
    ++tokens_;
    return true;
  }

  std::istream& in_;
  bool ascii_;
  bool big_endian_;
  int line_;
  std::istringstream words_;         // the rest of the current ASCII line
  std::int64_t tokens_ = 0;          // ASCII: the values read
  std::string long_number_;
  std::int64_t start_ = 0;           // binary: the body's first byte's offset
  std::int64_t position_ = 0;        // binary: the next byte's offset
  std::int64_t size_ = 0;            // binary: the file's size
};

}  // namespace

PlyHeader checkPlyFile(const std::string& path) {
  std::ifstream file(path, std::ios::binary);
  if (!file) throw InputError(path, 0, "file", path, "a readable PLY file");
  PlyHeader header;
  std::string line;
  int line_number = 0;
  bool ended = false;
  bool has_format = false;
  auto fail = [&](const std::string& field, const std::string& expected) {
    throw InputError(path, line_number, field, line, expected);
  };
  while (!ended && std::getline(file, line)) {
    ++line_number;
    if (!line.empty() && line.back() == '\r') line.pop_back();
    const std::vector<std::string> w = words(line);
    if (line_number == 1) {
      if (w.size() != 1 || w[0] != "ply") fail("magic", "\"ply\" on the first line");
      continue;
    }
    if (w.empty()) fail("header line", "a PLY header line (format, element, property, comment, end_header)");
    const std::string& keyword = w[0];
    if (keyword == "comment" || keyword == "obj_info") continue;
    if (keyword == "format") {
      if (has_format || line_number != 2) fail("format", "one format line, right after \"ply\"");
      if (w.size() != 3 || w[2] != "1.0") fail("format", "format ascii|binary_little_endian|binary_big_endian 1.0");
      if (w[1] == "ascii") {
        header.format = PlyHeader::Format::kAscii;
      } else if (w[1] == "binary_little_endian") {
        header.format = PlyHeader::Format::kBinaryLittleEndian;
      } else if (w[1] == "binary_big_endian") {
        header.format = PlyHeader::Format::kBinaryBigEndian;
      } else {
        fail("format", "format ascii|binary_little_endian|binary_big_endian 1.0");
      }
      has_format = true;
    } else if (keyword == "element") {
      if (!has_format) fail("element", "the format line before any element");
      std::int64_t count = -1;
      if (w.size() == 3) {
        const auto [end, error] = std::from_chars(w[2].data(), w[2].data() + w[2].size(), count);
        if (error != std::errc() || end != w[2].data() + w[2].size()) count = -1;
      }
      if (count < 0 || count > kMaxElementCount) {
        fail("element", "element NAME COUNT, with COUNT an integer in [0, 1e9]");
      }
      for (const PlyElement& e : header.elements) {
        if (e.name == w[1]) fail("element", "element names that differ (\"" + w[1] + "\" is declared twice)");
      }
      header.elements.push_back({w[1], count, {}});
    } else if (keyword == "property") {
      if (header.elements.empty()) fail("property", "an element line before its properties");
      PlyProperty property;
      if (w.size() == 5 && w[1] == "list") {
        if (!isIntegerType(w[2]) || typeBytes(w[3]) == 0) {
          fail("property", "property list COUNT_TYPE VALUE_TYPE NAME, with an integer COUNT_TYPE");
        }
        property = {w[4], typeBytes(w[3]), typeBytes(w[2])};
      } else if (w.size() == 3 && w[1] != "list" && typeBytes(w[1]) != 0) {
        property = {w[2], typeBytes(w[1]), 0};
      } else {
        fail("property", "property TYPE NAME or property list COUNT_TYPE VALUE_TYPE NAME, with TYPE one "
                         "of char, uchar, short, ushort, int, uint, float, double (or int8 ... float64)");
      }
      for (const PlyProperty& p : header.elements.back().properties) {
        if (p.name == property.name) {
          fail("property", "property names that differ within an element (\"" + property.name +
                               "\" is declared twice)");
        }
      }
      header.elements.back().properties.push_back(property);
    } else if (keyword == "end_header") {
      if (w.size() != 1) fail("end_header", "end_header alone on its line");
      if (!has_format) fail("end_header", "a format line before end_header");
      ended = true;
    } else {
      fail("header line", "a PLY header line (format, element, property, comment, obj_info, end_header)");
    }
  }
  if (!ended) {
    line = line_number == 0 ? "(empty file)" : "(end of file)";
    throw InputError(path, line_number, "end_header", line, "a PLY header ended by end_header");
  }
  header.body_offset = static_cast<std::int64_t>(file.tellg());

  // the body, walked element by element: every value the header declares must be there, and
  // every list's count must be covered by the values after it. assimp allocates a list's count
  // before it reads the values (found by fuzz_mesh: a count of billions, an 11 GB allocation:
  // tests/fuzz/regressions/mesh/ply-list-count-past-the-file), so the count is checked here;
  // and so is every ASCII number's length (ply-vertex-with-a-21-digit-number).
  const bool ascii = header.format == PlyHeader::Format::kAscii;
  const std::string unit = ascii ? " values" : " bytes";
  BodyReader body(file, ascii, header.format == PlyHeader::Format::kBinaryBigEndian, line_number);
  // the file ends before `needed` values or bytes of the body
  auto longNumber = [&] {
    if (body.longNumber().empty()) return;
    line = body.longNumber();
    line_number = body.line();
    fail("value", "a number of at most " + std::to_string(kMostIntegerDigits) +
                      " digits before its decimal point (assimp misreads longer ones)");
  };
  auto bodyEnded = [&](std::int64_t needed, const std::string& what) {
    longNumber();
    line = std::to_string(body.consumed()) + unit;
    line_number = body.line();
    fail("body", "at least " + std::to_string(needed) + unit + " after end_header for " + what);
  };
  for (const PlyElement& e : header.elements) {
    // an element without lists is skipped whole
    bool has_list = false;
    int bytes = 0;
    for (const PlyProperty& p : e.properties) {
      has_list = has_list || p.count_bytes != 0;
      bytes += p.value_bytes;
    }
    const std::string declared = "the elements the header declares (" + std::to_string(e.count) + " " + e.name + ")";
    if (!has_list) {
      if (e.properties.empty()) continue;
      const std::int64_t n = ascii ? e.count * static_cast<std::int64_t>(e.properties.size()) : e.count;
      const std::int64_t needed = body.consumed() + (ascii ? n : n * bytes);
      if (!body.skipValues(n, ascii ? 1 : bytes)) bodyEnded(needed, declared);
      continue;
    }
    for (std::int64_t k = 0; k < e.count; ++k) {
      for (const PlyProperty& p : e.properties) {
        const std::int64_t before = body.consumed();
        if (p.count_bytes == 0) {
          if (!body.skipValues(1, p.value_bytes)) bodyEnded(before + (ascii ? 1 : p.value_bytes), declared);
          continue;
        }
        std::int64_t count = 0;
        std::string text;
        if (!body.readCount(p.count_bytes, &count, &text)) bodyEnded(before + (ascii ? 1 : p.count_bytes), declared);
        const std::string where = e.name + " " + std::to_string(k + 1) + " " + p.name + " count";
        if (count < 0) {
          line = text;
          line_number = body.line();
          fail(where, "a list count >= 0");
        }
        if (!body.skipValues(count, p.value_bytes)) {
          longNumber();
          line = text;
          line_number = body.line();
          fail(where, "a list count that the values after it cover (the file has " +
                          std::to_string(body.consumed() - before) + unit + " from the count on)");
        }
      }
    }
  }
  return header;
}

}  // namespace glissade
