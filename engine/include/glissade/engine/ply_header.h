// The header of a PLY file, read and checked, and its body walked, before the file goes to a
// library's reader.
//
// assimp 5.2's PLY reader loops forever on some malformed headers (a file with no end_header, for
// one: tests/fuzz/regressions/mesh/ply-without-end-header), allocates a list's count before it
// reads the list, and reads some well-formed files differently from the format
// (http://paulbourke.net/dataformats/ply/) and from CGAL. Neither names the line at fault. So a
// .ply file is read here first against the format's grammar, restricted to the files that the
// reader behind reads as the format has them (see checkPlyFile), and only then handed to it.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

namespace glissade {

enum class PlyType { kInt8, kUInt8, kInt16, kUInt16, kInt32, kUInt32, kFloat32, kFloat64 };

// The size of one value of `type` in a binary file [bytes]
int plyTypeBytes(PlyType type);

struct PlyProperty {
  std::string name;
  PlyType type = PlyType::kFloat32;        // a scalar's type, or a list's values' type
  bool is_list = false;
  PlyType count_type = PlyType::kUInt8;    // a list's count type (an integer type)
};

struct PlyElement {
  std::string name;
  std::int64_t count = 0;
  std::vector<PlyProperty> properties;
};

struct PlyHeader {
  enum class Format { kAscii, kBinaryLittleEndian, kBinaryBigEndian };
  Format format = Format::kAscii;
  std::vector<PlyElement> elements;
  std::int64_t body_offset = 0;  // bytes from the file's start to the first byte after end_header
};

// Who reads the file's values: glissade's own mesh reader (ply_mesh.h: the values through a
// PlyValueSink, as the walk reads them), or a library after the check.
enum class PlyReader { kGlissade, kAssimp, kCgal };

// Receives every value the walk reads: item `k` of element `element`, property `property`;
// `list_item` -1 for a scalar, 0 for a list's count and 1, 2, ... for its values.
class PlyValueSink {
 public:
  virtual ~PlyValueSink() = default;
  // The header, read and checked, before the first value.
  virtual void header(const PlyHeader& header) = 0;
  virtual void value(int element, std::int64_t k, int property, std::int64_t list_item, double v) = 0;
};

// Reads the header of the PLY file at `path` and walks its body element by element. Throws
// InputError naming the file, the line, the value and what was expected. Beyond the format's
// grammar, it refuses what the readers would read differently from the format, or allocate for
// before reading (each found by fuzz_mesh, and checked against assimp 5.2.5 by hand):
// - header lines hold no control character but tabs (assimp ends a line at \f, \r and \0);
// - an element with items has properties;
// - binary: every byte the elements declare is there, and every list count is covered;
// - ASCII: each element is alone on its line, with exactly the values its properties declare
//   (assimp reads one element per line and drops the rest of the line; CGAL reads across lines);
//   each value is a number of its property's type as written: an integer in the type's range for
//   integer types (digits only for unsigned ones), a decimal number for float and double, with
//   at most 18 digits before the point and in the exponent (assimp's reader overflows past them
//   and takes the rest for the next value); a list's count is covered by the values after it on
//   its line.
// And for assimp (kAssimp) only:
// - elements other than vertex, face, tristrip, edge and material come after those (assimp reads
//   them as empty, so their data would be read as the next element's), no element name starts
//   with a digit (assimp reads those digits as the element's count), and an element's
//   properties come together right after its element line (assimp ends the property list at a
//   comment or obj_info line and drops the properties after it);
// - a binary body does not start with the byte 10 after "end_header\n" (assimp skips it).
// With a `sink`, every value is handed to it as it is read (kGlissade).
PlyHeader checkPlyFile(const std::string& path, PlyReader reader, PlyValueSink* sink = nullptr);

}  // namespace glissade
