// The header of a PLY file, read and checked before the file goes to a library's reader.
//
// assimp 5.2's PLY reader loops forever on some malformed headers (a file with no end_header, for
// one: tests/fuzz/regressions/mesh/ply-without-end-header), and neither it nor CGAL names the line
// at fault. So a .ply file is read here first, up to end_header, against the format's grammar
// (http://paulbourke.net/dataformats/ply/), and its body is walked against the elements the
// header declares. Only then is the file handed to assimp or CGAL, which read the body.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

namespace glissade {

struct PlyProperty {
  std::string name;
  int value_bytes = 0;  // the size of one value in a binary file
  int count_bytes = 0;  // a list's count size; 0 for a scalar property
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

// Reads the header of the PLY file at `path` and walks its body element by element: every value
// the header declares must be there (whitespace-separated for ASCII, bytes for binary), every
// list's count must be >= 0 and covered by the values after it (assimp allocates a list before it
// reads it), and no ASCII number may have more than 18 digits before its point (assimp's reader
// overflows and takes the rest of the digits for the next value). Throws InputError naming the
// file, the line, the value and what was expected.
PlyHeader checkPlyFile(const std::string& path);

}  // namespace glissade
