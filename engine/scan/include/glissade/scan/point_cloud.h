// Scanned point clouds: reading them, dropping statistical outliers, and a surface through them
// so that the convex decomposition can take them like a scanned mesh.
#pragma once

#include <string>
#include <vector>

#include <Eigen/Core>

#include "glissade/geometry/convex_decomposition.h"

namespace glissade {

// True for the extensions only point clouds have (.xyz, .pwn); a .ply may be either.
bool isPointCloudPath(const std::string& path);

// The points of an XYZ/PWN file ("x y z [nx ny nz]" per line, CGAL's reader) or of a PLY
// file's vertices (glissade's, ply_mesh.h), in the file's units. A file that cannot be read, that holds no point or a
// non-finite one is an InputError naming the file (and the point's number).
std::vector<Eigen::Vector3d> readPointCloudFile(const std::string& path);

// How statistical outlier removal judges a point: by the mean distance to its `neighbours`
// nearest points, against the mean and standard deviation of that distance over the cloud.
struct OutlierOptions {
  int neighbours = 16;  // k nearest points looked at (0: no removal)
  double sigmas = 3.0;  // a point is an outlier beyond mean + sigmas * SD of the mean distances
};

// The statistical outlier test of every point (true: keep), as in PCL's StatisticalOutlierRemoval
// (Rusu et al. 2008), with CGAL's k-d tree for the neighbours. Clouds with no more points than
// options.neighbours keep everything.
std::vector<bool> statisticalInliers(const std::vector<Eigen::Vector3d>& points,
                                     const OutlierOptions& options);

// A triangle surface through `points` by CGAL's advancing-front reconstruction (Cohen-Steiner
// and Da, 2004). The soup's vertices are all the input points, in order, including those the
// surface leaves out, so that enclosing the soup's vertices encloses the cloud. The surface
// can differ slightly between runs (CGAL breaks ties by address); any of them is valid. An
// InputError when no surface can be made (fewer than 4 points).
TriangleSoup reconstructSurface(const std::vector<Eigen::Vector3d>& points);

}  // namespace glissade
