#include "glissade/engine/ply_header.h"

#include <charconv>
#include <fstream>
#include <iterator>
#include <sstream>

#include "glissade/engine/input_error.h"

namespace glissade {
namespace {

constexpr std::int64_t kMaxElementCount = 1'000'000'000;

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

  // the least the body must hold: values for ASCII, bytes for binary
  std::int64_t needed = 0;
  for (const PlyElement& e : header.elements) {
    std::int64_t per_element = 0;
    for (const PlyProperty& p : e.properties) {
      per_element += header.format == PlyHeader::Format::kAscii ? 1 : (p.count_bytes != 0 ? p.count_bytes : p.value_bytes);
    }
    needed += per_element * e.count;
  }
  std::int64_t available = 0;
  if (header.format == PlyHeader::Format::kAscii) {
    std::string token;
    while (available < needed && file >> token) ++available;
  } else {
    file.seekg(0, std::ios::end);
    available = static_cast<std::int64_t>(file.tellg()) - header.body_offset;
  }
  if (available < needed) {
    line = std::to_string(available) + (header.format == PlyHeader::Format::kAscii ? " values" : " bytes");
    throw InputError(path, line_number, "body", line,
                     "at least " + std::to_string(needed) +
                         (header.format == PlyHeader::Format::kAscii ? " values" : " bytes") +
                         " after end_header for the elements the header declares");
  }
  return header;
}

}  // namespace glissade
