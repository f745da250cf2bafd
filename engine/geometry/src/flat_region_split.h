// A flat region of a mesh (a floor, a table top) split into pieces whose convex hulls stay near
// it: HACD measures no concavity inside a flat cluster, so an L-shaped floor or a floor around a
// cabinet's footprint would otherwise become one convex slab over the free space beside it.
#pragma once

#include <vector>

#include <Eigen/Core>

#include "glissade/io/triangle_soup.h"

namespace glissade {

// Splits `region`, triangles on (or near) a plane with unit normal `normal`, into pieces: each
// piece's convex hull holds no point farther than `concavity` [m] from the region's triangles
// (no free space beside the region), checked on a grid of half that spacing (an estimate: a
// point between grid points may be up to a spacing farther). A piece that is not is cut in two at
// the median of its triangles' centroids across its longest principal axis, until every piece
// holds or `most_pieces` exist. Returns every piece's vertices, as indices into region.vertices.
std::vector<std::vector<int>> splitFlatRegion(const TriangleSoup& region, const Eigen::Vector3d& normal,
                                              double concavity, int most_pieces);

}  // namespace glissade
