// Welding a triangle soup: the vertices that coincide, within a tolerance relative to the mesh's
// size, become one, so that a mesh file that repeats every triangle's corners (binary and ASCII
// STL always do; COLLADA and OBJ exporters often split vertices along seams) reads as the
// connected surface it describes.
#pragma once

#include "glissade/io/triangle_soup.h"

namespace glissade {

// The default weld tolerance, as a fraction of the mesh's bounding-box diagonal [-]: 1 um on a
// 1 m mesh, well below any scanner's or exporter's resolution and well above float rounding.
inline constexpr double kWeldTolerance = 1e-6;

// `mesh` with every vertex within `relative_tolerance` x (bounding-box diagonal) of an earlier
// kept vertex replaced by that vertex (the earliest such one, so the result does not depend on
// anything but the order of the input), and the triangles that then name one vertex twice
// dropped. Vertices keep their input order; a vertex that no triangle names is kept (a point
// cloud welds to its distinct points). The triangles' indices must be in range (every reader
// checks them). `welded`, when not null, is set to the number of vertices
// merged away. Linear in the number of vertices (a hash of cells of the tolerance's size).
TriangleSoup weldVertices(const TriangleSoup& mesh, double relative_tolerance = kWeldTolerance,
                          int* welded = nullptr);

}  // namespace glissade
