// Reading and writing triangle mesh files (assimp): scans in, the cleaned scan out.
#pragma once

#include <string>

#include "glissade/engine/convex_decomposition.h"

namespace glissade {

// Every mesh of a PLY, OBJ, STL or OFF file as one triangle soup, in the file's units. A file
// assimp cannot read, or one without faces, is an InputError naming it.
TriangleSoup readMeshFile(const std::string& path);

// Writes `mesh` as a Wavefront OBJ file; an InputError if it cannot be written.
void writeObjFile(const std::string& path, const TriangleSoup& mesh);

}  // namespace glissade
