// A scan (a triangle mesh or a point cloud) to conservative convex obstacles, with no hand work:
// the thesis's Kinect Fusion output, MeshLab clean-up, WCSeg segmentation and convex hulls
// (chapter 2) as one function. `glissade scan` and scenes' `scans:` entries both run it.
#pragma once

#include <cstddef>
#include <functional>
#include <string>
#include <vector>

#include <Eigen/Core>
#include <Eigen/Geometry>

#include "glissade/geometry/convex_decomposition.h"
#include "glissade/scan/obstacle_limits.h"
#include "glissade/scan/point_cloud.h"

namespace glissade {

// Everything that decides what a scan becomes: the file and how it is placed, cleaned and split.
struct ScanRecipe {
  std::string input;  // a mesh (PLY, OBJ, STL, OFF) or a point cloud (XYZ, PWN, PLY without faces)
  double scale = 1.0;     // input units to metres [m per unit]
  char up = 'z';          // the input's up axis, 'z' or 'y' (turned onto z first)
  Eigen::Vector3d rpy = Eigen::Vector3d::Zero();  // then turned, fixed axes x, y, z [rad]
  Eigen::Vector3d p_B = Eigen::Vector3d::Zero();  // then moved into the robot's base frame B [m]
  bool crop = false;                              // keep only what lies inside crop_B
  Eigen::AlignedBox3d crop_B;                     // the workspace box, in frame B [m]
  double min_piece = 0.01;  // drop disconnected mesh pieces with fewer triangles than this
                            // fraction of the mesh [-]
  OutlierOptions outliers;  // statistical outlier removal, on point clouds (a mesh's noise is
                            // its small pieces)
  DecompositionOptions decomposition;  // HACD's parts and vertices (its max_margin, part_budget
                                       // and slab_thickness come from the fields below)
  double max_margin = kDefaultScanMargin;  // parts are split until every margin is within this,
                                           // and thin parts are slabs this thick [m]
  int part_budget = kDefaultPartBudget;    // most parts the splitting may reach (at least
                                           // decomposition.max_parts)
  double max_size = kDefaultScanSize;      // a scan larger across (its bounding box's diagonal,
                                           // placed and cropped) is refused [m]
};

// The most points of a cloud that its surface is made through: a larger cloud's surface goes
// through a sample of this many (one point per cell of a grid), and the parts still enclose
// every point.
inline constexpr int kMostReconstructedPoints = 20000;

// A scan's parts hold no space farther than this many max_margins from its surface (10 cm with
// the default 2 cm): free space, such as a room's air, stays free. A closed object's inside
// thicker than twice that is split alike (a cloud's does not tell it from air without the
// scanner's view, and a mesh's normals may point either way).
inline constexpr double kFreeDistanceMargins = 5.0;

// A mesh's surface, for that check, is its vertices and samples on its triangles this fraction
// of the free distance apart (4 cm with the defaults), at most kMostSurfaceSamples of them (a
// larger mesh of large triangles gets them farther apart, and the free distance grows with
// them).
inline constexpr double kSurfaceSampleSpacing = 0.4;
inline constexpr std::size_t kMostSurfaceSamples = 200000;

// Checks a recipe's numbers; an InputError names the field, its value and what was expected.
// (The command line and the scene reader check their own fields first, with their own names;
// this is the last guard before any work.)
void validateScanRecipe(const ScanRecipe& recipe);

// What a scan went through, for the report and for tests.
struct ScanReport {
  bool point_cloud = false;
  int input_points = 0;         // vertices of a mesh, points of a cloud
  int input_faces = 0;          // 0 for a cloud
  int cropped_points = 0;       // points left out by the crop
  int outliers_dropped = 0;     // points of a cloud judged outliers
  int small_pieces_dropped = 0;
  double size = 0.0;            // the placed (and cropped) scan's bounding-box diagonal [m]
  int cleaned_points = 0;       // points the obstacles must enclose (a mesh's: its vertices
                                // and surface_samples)
  int surface_samples = 0;      // points sampled on a mesh's large triangles
  int reconstructed_points = 0;  // points of a cloud the surface went through (a sample)
  int cleaned_faces = 0;        // faces of the cleaned mesh (of the reconstruction for a cloud)
  DecompositionReport decomposition;
  int output_faces = 0;         // triangles of the parts' hulls
  double max_margin = 0.0;      // largest part margin [m]
  double seconds_read = 0.0;
  double seconds_clean = 0.0;
  double seconds_reconstruct = 0.0;  // surface through a cloud [s]
  bool from_cache = false;           // the parts were read from the scan cache
};

// A scan's outcome: the cleaned surface (for display) and the convex parts that enclose every
// cleaned point, each within its margin, in the robot's base frame.
struct ScanResult {
  TriangleSoup cleaned;
  std::vector<ConvexPart> parts;
  ScanReport report;
};

// Progress of a scan: the fraction of the whole done, and the stage it is in.
using ScanProgress = std::function<void(double fraction, const char* stage)>;

// Reads, places, cleans (crop; a cloud's outliers; a mesh's small pieces), reconstructs a
// cloud's surface (through a sample of a large cloud; none for a flat one, whose parts are then
// made by splitting its points) and decomposes, splitting parts until every margin is within
// recipe.max_margin. Bad input is an InputError naming the file or the recipe's field: a scan
// larger than recipe.max_size (naming its size and the scale that would fit it), and, before
// anything is returned, a part whose margin is still over recipe.max_margin when
// recipe.part_budget parts exist (naming the part, its margin and the options that would help).
// Every part returned holds to obstacle_limits.h.
ScanResult runScanPipeline(const ScanRecipe& recipe, const ScanProgress& progress = {});

}  // namespace glissade
