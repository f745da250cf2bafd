// Reading and writing triangle mesh files: scans and URDF meshes in (PLY and OFF read by
// glissade itself, ply_mesh.h and off_mesh.h; OBJ, STL and COLLADA by assimp), the cleaned scan
// out.
#pragma once

#include <string>

#include "glissade/io/triangle_soup.h"

namespace glissade {

// Every mesh of a PLY, OBJ, STL, OFF or DAE file as one triangle soup, in the file's units. A
// file that cannot be read, one with a non-finite vertex, or one without faces (unless
// `allow_points_only`: then the soup has vertices and no triangles) is an InputError naming it.
TriangleSoup readMeshFile(const std::string& path, bool allow_points_only = false);

// Writes `mesh` as a Wavefront OBJ file; an InputError if it cannot be written.
void writeObjFile(const std::string& path, const TriangleSoup& mesh);

}  // namespace glissade
