// A scanned triangle mesh turned into a few convex obstacles that enclose it: the core of
// `glissade scan` (the thesis's scan, segmentation into weakly convex pieces, convex hulls).
#pragma once

#include <array>
#include <functional>
#include <limits>
#include <vector>

#include <Eigen/Core>

#include "glissade/io/triangle_soup.h"

namespace glissade {

// The knobs of decomposeConvex.
struct DecompositionOptions {
  // convex parts HACD's clusters are merged down to (at least 1); more where that would take a
  // concavity over 8 times `concavity`, and splitting (max_margin, max_free_distance) adds parts
  int max_parts = 32;
  int max_hull_vertices = 64;        // most vertices per part (at least 4)
  double concavity = 0.01;           // concavity allowed in a part, of the bounding diagonal [-]
  int decimate_to_triangles = 2000;  // meshes above this many triangles are decimated first
  // parts whose margin would exceed this are rebuilt on the points they enclose and split in
  // two (across their longest principal axis) until every margin is below it or `part_budget`
  // parts exist [m] (infinity: parts as HACD makes them)
  double max_margin = std::numeric_limits<double>::infinity();
  int part_budget = 256;  // most parts that splitting may reach
  // a part whose hull holds a point farther than this from every enclosed point (a room's air
  // between the seams of its walls) is split too, within `part_budget`, where its two hulls hold
  // the least volume [m] (infinity: not checked). The enclosed points must sample the surface
  // this finely (a mesh's large triangles need samples of their own); a closed object's inside
  // is far from them too, and is split alike where it is thicker than twice this
  double max_free_distance = std::numeric_limits<double>::infinity();
  // large near-planar regions of the surface (a floor, a wall) split apart from it, each into
  // pieces whose hulls stay within `concavity` of the region, and HACD given the rest: the
  // scan pipeline's way for a cloud's surface, whose flat regions HACD clusters slowly (up to
  // 37 s on a noise-free room) and measures no concavity in
  bool planar_regions_apart = false;
  // a part thinner than this along its thinnest principal axis (a table top seen from one
  // side, a flat patch of a scan) becomes a slab this thick about its mid-plane [m]; with 0,
  // only flat parts (thinner than 1e-6 of their extent) do, 1e-3 of their extent thick
  double slab_thickness = 0.0;
};

// One convex obstacle: the convex hull of `points` grown by `margin` (the Minkowski sum with
// a ball, as Bullet's collision margin makes it).
struct ConvexPart {
  std::vector<Eigen::Vector3d> points;  // hull vertices, at most max_hull_vertices [m]
  double margin = 0.0;  // radius that makes the part enclose every input vertex assigned to it [m]
};

// What decomposeConvex did, for the user and for benchmarks.
struct DecompositionReport {
  int input_vertices = 0;
  int input_triangles = 0;
  int decimated_triangles = 0;   // triangles given to the decomposition
  int parts = 0;                 // parts returned
  int dropped_inside_parts = 0;  // parts dropped because another part enclosed them
  int split_parts = 0;           // parts added by splitting parts over max_margin or over free space
  int free_space_parts = 0;      // parts still holding space farther than max_free_distance
                                 // from every enclosed point (part_budget reached)
  int slab_parts = 0;            // parts returned as slabs (thinner than slab_thickness)
  int output_vertices = 0;       // hull vertices of all returned parts
  double mesh_volume = 0.0;      // |volume| of the input by the divergence theorem [m^3]
  double hull_volume = 0.0;      // sum of the returned hulls' volumes, overlaps counted twice,
                                 // margins left out [m^3]
  double max_outside_distance = 0.0;  // largest distance of an enclosed point to the hull of
                                      // its part before margins (the largest margin) [m]
  double seconds_decimate = 0.0;      // wall time of the decimation [s]
  double seconds_decompose = 0.0;     // wall time of HACD [s]
  double seconds_reduce = 0.0;        // wall time of hull reduction, margins and dropping [s]
};

// Splits `mesh` into convex parts, about options.max_parts (HACD on the mesh, decimated with
// edge collapses first when it has more than options.decimate_to_triangles triangles), each
// reduced to at most options.max_hull_vertices vertices, with margins such that every input
// vertex lies inside (hull ⊕ margin) of at least one part. Parts over options.max_margin are
// split further, and so are parts holding space farther than options.max_free_distance from
// every enclosed point (up to options.part_budget parts; the caller checks what it gets), and
// parts thinner than options.slab_thickness are slabs. Parts that lie inside another part are
// dropped. `report`, when not null, is filled; `progress`, when set, is called with the
// fraction done in [0, 1]. Throws InputError for an empty mesh, an index out of range or a
// non-finite vertex.
std::vector<ConvexPart> decomposeConvex(const TriangleSoup& mesh,
                                        const DecompositionOptions& options,
                                        DecompositionReport* report,
                                        const std::function<void(double fraction)>& progress = {});

// As above, the parts enclosing `enclosed` (e.g. every point of a cloud, of which `mesh` is a
// surface through a sample) instead of the mesh's vertices. `mesh` may have no triangles (a
// cloud through which no surface could be made, such as a flat one): then the parts are made
// by splitting the points alone.
std::vector<ConvexPart> decomposeConvex(const TriangleSoup& mesh,
                                        const std::vector<Eigen::Vector3d>& enclosed,
                                        const DecompositionOptions& options,
                                        DecompositionReport* report,
                                        const std::function<void(double fraction)>& progress = {});

// The volume enclosed by `mesh` by the divergence theorem, signed positive for triangles
// counter-clockwise seen from outside [m^3]. Exact for a closed mesh; for one with holes (a
// scan, a surface through a cloud) an estimate, taken about the vertices' centroid so that it
// does not depend on where the mesh is.
double meshVolume(const TriangleSoup& mesh);

// The volume of the convex hull of `points` [m^3]; 0 for fewer than 4 points or a flat set.
double convexHullVolume(const std::vector<Eigen::Vector3d>& points);

}  // namespace glissade
