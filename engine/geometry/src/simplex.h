// GJK's distance sub-algorithm: the point of a simplex of the cores' Minkowski difference
// nearest the origin, and the vertices that carry it (engine-internal: Bullet types).
#pragma once

#include <LinearMath/btVector3.h>

#include "cores.h"

namespace glissade {

// Up to four vertices, the point of their hull nearest the origin and its barycentric weights
// (the point is kept as computed: summing the weighted vertices loses digits on thin simplices).
struct Simplex {
  Vertex v[4];
  double weight[4] = {1, 0, 0, 0};
  int n = 0;
  btVector3 closest{0, 0, 0};
};

// The point of segment pq nearest the origin, with its weights on p and q.
btVector3 segmentWeights(const btVector3& p, const btVector3& q, double* wp, double* wq);

// The point of triangle abc nearest the origin, with its weights w on a, b and c. It is the
// origin's projection on the plane when the signed areas it makes with the edges (in the
// coordinate plane where the triangle is largest) all agree, else the nearest point of the
// edges. Signed areas stay accurate on the long thin triangles GJK builds on curved shapes,
// where Voronoi-region tests from dot products lose most digits (Montanari et al., "Improving
// the GJK algorithm for faster and more reliable distance queries", 2017).
btVector3 triangleWeights(const btVector3& a, const btVector3& b, const btVector3& c,
                          double w[3]);

// Sets the point of the simplex's hull nearest the origin and keeps only the vertices that
// carry it (with positive weights). Returns false, leaving the simplex as it was, when the
// origin is inside a (non-flat) tetrahedron.
bool reduceSimplex(Simplex* s);

}  // namespace glissade
