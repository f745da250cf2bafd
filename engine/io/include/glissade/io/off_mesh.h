// OFF meshes (Geomview's Object File Format, as Princeton's shape benchmark, ModelNet and many
// mesh tools write it) read by glissade itself, so that a file is read the same whatever assimp
// version the system has, and nothing is allocated that the file does not hold.
//
// What is read (ASCII OFF):
// - the optional keyword [ST][C][N][4][n]OFF: vertex texture coordinates, colours and normals
//   (left out), homogeneous coordinates (4OFF: x y z w, read as x/w y/w z/w), a dimension after
//   nOFF (2 or 3; a 2-D mesh lies in z = 0); the counts may follow on the keyword's line, and
//   ModelNet's "OFF490 518 0" (no space after the keyword) is read as "OFF 490 518 0";
// - the counts "vertices faces [edges]" (the edge count is not used);
// - one vertex per line, its coordinates first (anything after them, normals, colours and
//   texture coordinates, is left out); one face per line: its vertex count, then that many
//   vertex indices from 0, then an optional colour (left out); polygons are split into
//   triangles as fans, faces of one or two vertices (points and lines) are left out;
// - '#' comments to the line's end, blank lines, line ends \n, \r\n or \r, a UTF-8 byte order
//   mark.
// Binary OFF ("OFF BINARY") and UTF-16 or UTF-32 text are refused with an error saying so.
#pragma once

#include <string>

#include "glissade/io/triangle_soup.h"

namespace glissade {

// The mesh of an OFF file. InputError naming the file, the line, the field and the value for a
// header that is not OFF's, counts that are not integers in [0, 1e9], a file that ends before
// the vertices and faces it declares, a coordinate that is not a finite number, a face index out
// of range, or no face of three vertices or more (unless `allow_points_only`).
TriangleSoup readOffMesh(const std::string& path, bool allow_points_only = false);

}  // namespace glissade
