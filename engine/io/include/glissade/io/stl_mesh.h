// STL meshes (binary and ASCII) read by glissade itself, as CAD tools and robot description
// packages write them: a triangle soup, every triangle with its own three corners (weld them
// with weld_vertices.h; readMeshFile does).
//
// What is read:
// - binary STL: an 80-byte header (which may begin with "solid", as SolidWorks writes it), a
//   little-endian 32-bit triangle count, then 50 bytes per triangle (a normal, three corners as
//   little-endian 32-bit floats, a 16-bit attribute); the normal and the attribute are left out,
//   and bytes after the last triangle are ignored;
// - ASCII STL: `solid NAME`, then `facet normal x y z`, `outer loop`, three `vertex x y z` (more
//   are split as a fan), `endloop`, `endfacet` per triangle, then `endsolid NAME`; keywords in
//   any case, several solids in one file, any line ends.
// A file is binary when its size is 84 + 50 x its count, or when it does not begin with "solid"
// followed by text.
#pragma once

#include <string>

#include "glissade/io/triangle_soup.h"

namespace glissade {

// The triangles of an STL file, three vertices each, in the file's units. InputError naming the
// file, the line (ASCII) or the triangle (binary), the value and what was expected for: a binary
// file shorter than its header, a count of 0, a count past the file's end (a truncated file), an
// ASCII file without a facet, a keyword out of place, a file that ends before `endsolid`, or a
// coordinate that is not a finite number. Nothing is allocated that the file does not hold.
TriangleSoup readStlMesh(const std::string& path);

}  // namespace glissade
