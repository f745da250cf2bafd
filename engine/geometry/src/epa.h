// EPA on the cores: the penetration of two overlapping cores, without a vertex limit short of
// 2048 vertices (engine-internal: Bullet types).
#pragma once

#include "cores.h"
#include "simplex.h"

namespace glissade {

// Extends a simplex about the origin (from GJK, gjk.h) to a tetrahedron; false if the
// Minkowski difference is flat (crossing segments, a point on a segment, concentric points).
bool blowUp(const Cores& cores, Simplex* s);

// The penetration of the cores from a tetrahedron about the origin (blowUp). `converged` tells
// whether the face found lies on the boundary (always for polytopes: boxes, hulls, segments),
// or the vertex budget ran out; the face found then only bounds the penetration. The polytope
// lives in thread-local buffers that grow once and are then reused.
CoreDistance epa(const Cores& cores, const Simplex& tetra, bool* converged);

}  // namespace glissade
