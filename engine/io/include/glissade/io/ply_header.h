// The header of a PLY file, read and checked against the format's grammar
// (http://paulbourke.net/dataformats/ply/), and its body walked value by value: the reader
// behind glissade's PLY meshes and point clouds (ply_mesh.h). No library reads PLY for glissade,
// so a file is read the same whatever assimp or CGAL the system has (assimp 5.2 loops forever on
// a header without end_header, allocates a list's count before reading it, and reads some
// well-formed files differently from 5.4 and from the format), and every refusal names the line.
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

// Receives every value the walk reads: item `k` of element `element`, property `property`;
// `list_item` -1 for a scalar, 0 for a list's count and 1, 2, ... for its values.
class PlyValueSink {
 public:
  virtual ~PlyValueSink() = default;
  // The header, read and checked, before the first value.
  virtual void header(const PlyHeader& header) = 0;
  virtual void value(int element, std::int64_t k, int property, std::int64_t list_item, double v) = 0;
};

// Reads the header of the PLY file at `path` and walks its body element by element, handing
// every value to `sink` (if any) as it is read. Throws InputError naming the file, the line, the
// value and what was expected. Beyond the format's grammar, it refuses what readers read
// differently, or would allocate for before reading (each found by fuzz_mesh):
// - header lines hold no control character but tabs (readers differ on \f, \r and \0 in a line);
// - an element with items has properties;
// - binary: every byte the elements declare is there, and every list count is covered;
// - ASCII: each element is alone on its line, with exactly the values its properties declare;
//   each value is a number of its property's type as written: an integer in the type's range for
//   integer types (digits only for unsigned ones), a decimal number for float and double, with
//   at most 18 digits before the point and in the exponent; a list's count is covered by the
//   values after it on its line.
PlyHeader checkPlyFile(const std::string& path, PlyValueSink* sink = nullptr);

}  // namespace glissade
