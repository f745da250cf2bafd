#include "glissade/io/ply_header.h"

#include <array>
#include <charconv>
#include <cstring>
#include <fstream>
#include <iterator>
#include <sstream>
#include <string_view>

#include "glissade/io/input_error.h"

namespace glissade {
namespace {

constexpr std::int64_t kMaxElementCount = 1'000'000'000;
constexpr std::size_t kMostDigits = 18;  // below 2^63, so that no reader overflows

bool parseType(const std::string& word, PlyType* type) {
  static const struct {
    const char* a;
    const char* b;
    PlyType type;
  } kTypes[] = {{"char", "int8", PlyType::kInt8},       {"uchar", "uint8", PlyType::kUInt8},
                {"short", "int16", PlyType::kInt16},    {"ushort", "uint16", PlyType::kUInt16},
                {"int", "int32", PlyType::kInt32},      {"uint", "uint32", PlyType::kUInt32},
                {"float", "float32", PlyType::kFloat32}, {"double", "float64", PlyType::kFloat64}};
  for (const auto& t : kTypes) {
    if (word == t.a || word == t.b) {
      *type = t.type;
      return true;
    }
  }
  return false;
}

bool isFloatType(PlyType type) { return type == PlyType::kFloat32 || type == PlyType::kFloat64; }
bool isUnsignedType(PlyType type) {
  return type == PlyType::kUInt8 || type == PlyType::kUInt16 || type == PlyType::kUInt32;
}

std::int64_t typeMin(PlyType type) {
  if (isUnsignedType(type)) return 0;
  return -(std::int64_t{1} << (8 * plyTypeBytes(type) - 1));
}
std::int64_t typeMax(PlyType type) {
  const int bits = 8 * plyTypeBytes(type) - (isUnsignedType(type) ? 0 : 1);
  return (std::int64_t{1} << bits) - 1;
}

std::vector<std::string> words(const std::string& line) {
  std::istringstream in(line);
  return {std::istream_iterator<std::string>(in), std::istream_iterator<std::string>()};
}

bool isDigit(char c) { return c >= '0' && c <= '9'; }

// The number of digits in `s` from `i` on
std::size_t digitsFrom(std::string_view s, std::size_t i) {
  std::size_t n = 0;
  while (i + n < s.size() && isDigit(s[i + n])) ++n;
  return n;
}

std::size_t signLength(std::string_view s) { return !s.empty() && (s[0] == '-' || s[0] == '+') ? 1 : 0; }

// An integer as written: [+-]digits (no sign where `sign` is false), at most 18 digits
bool parseInteger(std::string_view s, bool sign, std::int64_t* value) {
  const std::size_t skip = signLength(s);
  if (skip != 0 && !sign) return false;
  const std::size_t digits = digitsFrom(s, skip);
  if (digits == 0 || digits > kMostDigits || skip + digits != s.size()) return false;
  std::from_chars(s.data() + skip, s.data() + s.size(), *value);
  if (s[0] == '-') *value = -*value;
  return true;
}

// A decimal number as written: [+-](digits[.digits] | .digits)[(e|E)[+-]digits], with at most
// 18 digits before the point and in the exponent (so that an integer part or an exponent never
// overflows a 64-bit reader); "1." and "1.e3" are read too, as most writers' readers read them
bool isDecimal(std::string_view s) {
  std::size_t i = signLength(s);
  const std::size_t integer = digitsFrom(s, i);
  if (integer > kMostDigits) return false;
  i += integer;
  if (i < s.size() && s[i] == '.') {
    const std::size_t fraction = digitsFrom(s, i + 1);
    if (integer == 0 && fraction == 0) return false;
    i += 1 + fraction;
  } else if (integer == 0) {
    return false;
  }
  if (i < s.size() && (s[i] == 'e' || s[i] == 'E')) {
    ++i;
    i += signLength(s.substr(i));
    const std::size_t exponent = digitsFrom(s, i);
    if (exponent == 0 || exponent > kMostDigits) return false;
    i += exponent;
  }
  return i == s.size();
}

// What a value of `type` must look like, for an error message
std::string expectedValue(PlyType type) {
  if (isFloatType(type)) {
    return "a decimal number (digits, a point, an exponent; at most " + std::to_string(kMostDigits) +
           " digits before the point and in the exponent), as the header's float or double declares";
  }
  return std::string(isUnsignedType(type) ? "an unsigned integer (digits only)" : "an integer") + " in [" +
         std::to_string(typeMin(type)) + ", " + std::to_string(typeMax(type)) + "], as the header's type declares";
}

bool isValue(std::string_view s, PlyType type) {
  if (isFloatType(type)) return isDecimal(s);
  std::int64_t v = 0;
  return parseInteger(s, !isUnsignedType(type), &v) && v >= typeMin(type) && v <= typeMax(type);
}

// Splits an ASCII body line at spaces and tabs, the format's separators; any other control
// character stays inside a value, which is then not a number
void splitValues(const std::string& line, std::vector<std::string_view>* values) {
  values->clear();
  std::size_t i = 0;
  while (i < line.size()) {
    while (i < line.size() && (line[i] == ' ' || line[i] == '\t')) ++i;
    const std::size_t start = i;
    while (i < line.size() && line[i] != ' ' && line[i] != '\t') ++i;
    if (i > start) values->emplace_back(line.data() + start, i - start);
  }
}

// A checked value as a number (a float, or an integer in range for its type).
double numberOf(std::string_view v, PlyType type) {
  if (isFloatType(type)) {
    double x = 0.0;
    const auto [end, error] = std::from_chars(v.data() + (!v.empty() && v[0] == '+' ? 1 : 0), v.data() + v.size(), x);
    // out of a double's range: strtod's infinity or zero (a mesh reader refuses the infinity)
    if (error != std::errc()) x = std::strtod(std::string(v).c_str(), nullptr);
    return x;
  }
  std::int64_t n = 0;
  parseInteger(v, true, &n);
  return static_cast<double>(n);
}

void walkAsciiBody(std::istream& file, const PlyHeader& header, const std::string& path, int line_number,
                   PlyValueSink* sink) {
  std::string line;
  std::vector<std::string_view> values;
  for (std::size_t element = 0; element < header.elements.size(); ++element) {
    const PlyElement& e = header.elements[element];
    for (std::int64_t k = 0; k < e.count; ++k) {
      // the field an error names, built only then: "face 3 vertex_indices count", "... 2"
      auto where = [&](const PlyProperty* p, std::int64_t item) {
        std::string field = e.name + " " + std::to_string(k + 1);
        if (p != nullptr) field += " " + p->name;
        if (item == 0) field += " count";
        if (item > 0) field += " " + std::to_string(item);
        return field;
      };
      if (!std::getline(file, line)) {
        throw InputError(path, line_number, "body", "(end of file)",
                         "a line for each of the elements the header declares (" + std::to_string(e.count) + " " +
                             e.name + "); " + where(nullptr, -1) + " is missing");
      }
      ++line_number;
      if (!line.empty() && line.back() == '\r') line.pop_back();
      splitValues(line, &values);
      std::size_t next = 0;
      // the next value, of property `p`'s count (item 0), scalar (-1) or list value (1, 2, ...)
      auto value = [&](const PlyProperty& p, std::int64_t item) {
        if (next == values.size()) {
          throw InputError(path, line_number, where(&p, item), line.empty() ? "(empty line)" : line,
                           "a value for each of the element's properties, the element alone on its line");
        }
        const std::string_view v = values[next++];
        const PlyType type = item == 0 ? p.count_type : p.type;
        if (!isValue(v, type)) throw InputError(path, line_number, where(&p, item), std::string(v), expectedValue(type));
        if (sink != nullptr) {
          sink->value(static_cast<int>(element), k, static_cast<int>(&p - e.properties.data()), item,
                      numberOf(v, type));
        }
        return v;
      };
      for (const PlyProperty& p : e.properties) {
        if (!p.is_list) {
          value(p, -1);
          continue;
        }
        std::int64_t count = 0;
        parseInteger(value(p, 0), true, &count);
        const std::size_t after = values.size() - next;
        if (count < 0 || static_cast<std::size_t>(count) > after) {
          throw InputError(path, line_number, where(&p, 0), std::to_string(count),
                           "a list count >= 0 that the values after it on its line cover (" + std::to_string(after) +
                               " values follow it)");
        }
        for (std::int64_t i = 1; i <= count; ++i) value(p, i);
      }
      if (next != values.size()) {
        throw InputError(path, line_number, where(nullptr, -1), std::string(values[next]),
                         "the element alone on its line: nothing after its last property (ASCII PLY holds one "
                         "element per line)");
      }
    }
  }
}

// Walks a binary body: every byte declared must be there and every list count covered.
// A binary value of `type` from its bytes, in the file's byte order.
double binaryValue(const unsigned char* b, PlyType type, bool big_endian) {
  const int n = plyTypeBytes(type);
  unsigned char ordered[8] = {};
  for (int i = 0; i < n; ++i) ordered[i] = b[big_endian ? n - 1 - i : i];  // to little-endian
  std::uint64_t bits = 0;
  for (int i = 0; i < n; ++i) bits |= std::uint64_t{ordered[i]} << (8 * i);
  switch (type) {
    case PlyType::kInt8: return static_cast<std::int8_t>(bits);
    case PlyType::kUInt8: return static_cast<std::uint8_t>(bits);
    case PlyType::kInt16: return static_cast<std::int16_t>(bits);
    case PlyType::kUInt16: return static_cast<std::uint16_t>(bits);
    case PlyType::kInt32: return static_cast<std::int32_t>(bits);
    case PlyType::kUInt32: return static_cast<std::uint32_t>(bits);
    case PlyType::kFloat32: {
      const std::uint32_t word = static_cast<std::uint32_t>(bits);
      float f;
      std::memcpy(&f, &word, sizeof f);
      return f;
    }
    case PlyType::kFloat64: {
      double d;
      std::memcpy(&d, &bits, sizeof d);
      return d;
    }
  }
  return 0.0;
}

// The binary body's bytes, read through a buffer of its own: the walk asks for them in order,
// a few at a time, and a seek and read per value (two system calls each, as std::ifstream does
// after a seek) took 7 s for a phone's 275,000-face room scan.
class BodyBytes {
 public:
  BodyBytes(std::istream& file, std::int64_t body_offset) : file_(file), body_offset_(body_offset) {}
  // Copies `count` (<= 8) bytes from body position `at` to `out`; bytes past the file's end
  // (which the walk's checks rule out) read as zero.
  void read(std::int64_t at, int count, unsigned char* out) {
    if (at < start_ || at + count > start_ + length_) {
      file_.clear();
      file_.seekg(body_offset_ + at);
      file_.read(reinterpret_cast<char*>(buffer_.data()), static_cast<std::streamsize>(buffer_.size()));
      start_ = at;
      length_ = static_cast<std::int64_t>(file_.gcount());
    }
    for (int i = 0; i < count; ++i) {
      const std::int64_t k = at - start_ + i;
      out[i] = k < length_ ? buffer_[static_cast<std::size_t>(k)] : 0;
    }
  }

 private:
  std::istream& file_;
  std::int64_t body_offset_;
  std::array<unsigned char, 1 << 16> buffer_{};
  std::int64_t start_ = 0, length_ = 0;
};

void walkBinaryBody(std::istream& file, const PlyHeader& header, const std::string& path, int line_number,
                    PlyValueSink* sink) {
  const bool big_endian = header.format == PlyHeader::Format::kBinaryBigEndian;
  file.clear();
  file.seekg(0, std::ios::end);
  const std::int64_t size = static_cast<std::int64_t>(file.tellg()) - header.body_offset;
  std::int64_t position = 0;  // from the body's first byte
  auto ended = [&](std::int64_t needed, const PlyElement& e) {
    throw InputError(path, line_number, "body", std::to_string(size) + " bytes",
                     "at least " + std::to_string(needed) + " bytes after end_header for the elements the header "
                     "declares (" + std::to_string(e.count) + " " + e.name + ")");
  };
  BodyBytes body(file, header.body_offset);
  // with a sink, each value is read and handed on as the walk passes it
  auto hand_on = [&](int element, std::int64_t k, int property, std::int64_t item, PlyType type,
                     std::int64_t at) {
    unsigned char b[8] = {0, 0, 0, 0, 0, 0, 0, 0};
    body.read(at, plyTypeBytes(type), b);
    sink->value(element, k, property, item, binaryValue(b, type, big_endian));
  };
  for (std::size_t element = 0; element < header.elements.size(); ++element) {
    const PlyElement& e = header.elements[element];
    if (e.properties.empty()) continue;  // and so without items
    bool has_list = false;
    std::int64_t bytes = 0;
    for (const PlyProperty& p : e.properties) {
      has_list = has_list || p.is_list;
      bytes += plyTypeBytes(p.type);
    }
    if (!has_list && sink == nullptr) {  // skipped whole
      if (e.count > (size - position) / bytes) ended(position + e.count * bytes, e);
      position += e.count * bytes;
      continue;
    }
    if (!has_list && e.count > (size - position) / bytes) ended(position + e.count * bytes, e);
    for (std::int64_t k = 0; k < e.count; ++k) {
      for (std::size_t property = 0; property < e.properties.size(); ++property) {
        const PlyProperty& p = e.properties[property];
        const int pi = static_cast<int>(property);
        if (!p.is_list) {
          if (position + plyTypeBytes(p.type) > size) ended(position + plyTypeBytes(p.type), e);
          if (sink != nullptr) hand_on(static_cast<int>(element), k, pi, -1, p.type, position);
          position += plyTypeBytes(p.type);
          continue;
        }
        const int count_bytes = plyTypeBytes(p.count_type);
        if (size - position < count_bytes) ended(position + count_bytes, e);
        unsigned char b[4] = {0, 0, 0, 0};
        body.read(position, count_bytes, b);
        position += count_bytes;
        std::uint64_t count = 0;
        for (int i = 0; i < count_bytes; ++i) count |= std::uint64_t{b[big_endian ? count_bytes - 1 - i : i]} << (8 * i);
        // a signed count type's negative count (read as unsigned, a count of billions)
        if (!isUnsignedType(p.count_type) && count >= (std::uint64_t{1} << (8 * count_bytes - 1))) {
          const std::int64_t negative = static_cast<std::int64_t>(count) - (std::int64_t{1} << (8 * count_bytes));
          throw InputError(path, line_number, e.name + " " + std::to_string(k + 1) + " " + p.name + " count",
                           std::to_string(negative), "a list count >= 0");
        }
        const std::int64_t values = (size - position) / plyTypeBytes(p.type);
        if (count > static_cast<std::uint64_t>(values)) {
          throw InputError(path, line_number, e.name + " " + std::to_string(k + 1) + " " + p.name + " count",
                           std::to_string(count),
                           "a list count that the values after it cover (the file has " +
                               std::to_string(size - position + count_bytes) + " bytes from the count on)");
        }
        if (sink != nullptr) {
          sink->value(static_cast<int>(element), k, pi, 0, static_cast<double>(count));
          for (std::uint64_t i = 0; i < count; ++i) {
            hand_on(static_cast<int>(element), k, pi, static_cast<std::int64_t>(i + 1), p.type,
                    position + static_cast<std::int64_t>(i) * plyTypeBytes(p.type));
          }
        }
        position += static_cast<std::int64_t>(count) * plyTypeBytes(p.type);
      }
    }
  }
}

}  // namespace

int plyTypeBytes(PlyType type) {
  switch (type) {
    case PlyType::kInt8:
    case PlyType::kUInt8:
      return 1;
    case PlyType::kInt16:
    case PlyType::kUInt16:
      return 2;
    case PlyType::kInt32:
    case PlyType::kUInt32:
    case PlyType::kFloat32:
      return 4;
    case PlyType::kFloat64:
      return 8;
  }
  return 0;
}

PlyHeader checkPlyFile(const std::string& path, PlyValueSink* sink) {
  std::ifstream file(path, std::ios::binary);
  if (!file) throw InputError(path, 0, "file", path, "a readable PLY file");
  PlyHeader header;
  std::vector<int> element_lines;  // the header line of each element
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
    // readers differ on \r, \f and \0 inside a line (some end it there), and on \v and \f
    for (const char c : line) {
      if ((static_cast<unsigned char>(c) < 0x20 && c != '\t') || c == 0x7f) {
        fail("header line", "printable characters and tabs only (a control character splits the line for one "
                            "reader and not for another)");
      }
    }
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
      element_lines.push_back(line_number);
    } else if (keyword == "property") {
      if (header.elements.empty()) fail("property", "an element line before its properties");
      PlyProperty property;
      PlyType count_type = PlyType::kUInt8;
      if (w.size() == 5 && w[1] == "list" && parseType(w[2], &count_type) && !isFloatType(count_type) &&
          parseType(w[3], &property.type)) {
        property.name = w[4];
        property.is_list = true;
        property.count_type = count_type;
      } else if (w.size() == 3 && parseType(w[1], &property.type)) {
        property.name = w[2];
      } else {
        fail("property", "property TYPE NAME or property list COUNT_TYPE VALUE_TYPE NAME, with TYPE one of char, "
                         "uchar, short, ushort, int, uint, float, double (or int8 ... float64) and an integer "
                         "COUNT_TYPE");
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
  file.clear();  // a last line without "\n" ended the file
  header.body_offset = static_cast<std::int64_t>(file.tellg());

  // no element with items but no properties
  const int header_lines = line_number;
  for (std::size_t i = 0; i < header.elements.size(); ++i) {
    const PlyElement& e = header.elements[i];
    line_number = element_lines[i];
    line = "element " + e.name + " " + std::to_string(e.count);
    if (e.count > 0 && e.properties.empty()) fail("element", "properties for an element with items");
  }

  // the body, walked element by element, every value handed to the sink as it is read: nothing
  // is allocated from a count before the values it counts are there (fuzz_mesh once found a
  // list count of billions past a 200-byte file: tests/fuzz/regressions/mesh/ply-list-count-past-the-file)
  if (sink != nullptr) sink->header(header);
  if (header.format == PlyHeader::Format::kAscii) {
    walkAsciiBody(file, header, path, header_lines, sink);
  } else {
    walkBinaryBody(file, header, path, header_lines, sink);
  }
  return header;
}

}  // namespace glissade
