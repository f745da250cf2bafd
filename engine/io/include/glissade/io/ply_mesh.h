// PLY meshes and point clouds read by glissade itself: the header and every value checked
// against the format's grammar as they are read (ply_header.h), the vertices' x, y and z and the
// faces' vertex_indices (or vertex_index) of any numeric type, ASCII or binary of either byte
// order, polygons split into triangles as fans. No library reads the file, so it is read the same
// whatever assimp version the system has.
#pragma once

#include <string>

#include "glissade/io/triangle_soup.h"

namespace glissade {

// The mesh of a PLY file. InputError naming the file (and line, element and value) for a file
// the grammar refuses, no vertex element or no x, y, z, a non-finite coordinate, a face index
// out of range, or no face with three vertices or more (unless `allow_points_only`); faces of one
// or two vertices (points and lines) are left out.
TriangleSoup readPlyMesh(const std::string& path, bool allow_points_only = false);

}  // namespace glissade
