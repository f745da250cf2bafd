// A URDF link's collision mesh as the capsules that enclose it, fitted once and then read from
// the scans' cache directory (so the second load of an arm costs milliseconds).
#pragma once

#include <string>
#include <vector>

#include <Eigen/Core>

#include "glissade/kinematics/robot_model.h"

namespace glissade {

// What the capsules of one collision mesh depend on.
struct MeshCapsulesRecipe {
  std::string mesh;                                    // the mesh file (STL, DAE, OBJ, PLY, OFF)
  Eigen::Vector3d scale = Eigen::Vector3d::Ones();     // the URDF's scale: file units to metres
  int max_capsules = 4;                                // most capsules (at least 1)
};

// What cachedMeshCapsules did, for reports and tests.
struct MeshCapsulesReport {
  bool from_cache = false;  // read from the cache rather than fitted
  int vertices = 0;         // vertices of the mesh as read (0 when from the cache)
  int triangles = 0;        // triangles of the mesh as read (0 when from the cache)
};

// The recipe's cache key, 32 hex digits, by the scan cache's rules: XXH3-128 of the entry
// format, every field of the recipe at full precision and the bytes of the mesh file. An
// InputError when the mesh cannot be read.
std::string meshCapsulesCacheKey(const MeshCapsulesRecipe& recipe);

// The mesh's capsules in its own frame, scaled (enclosingCapsules: every triangle of the scaled
// mesh inside one of them, the radii grown by 4e-6 of the mesh's diagonal so that the file's
// vertices are inside even where the reader welded them a little), from `cache_dir` (defaultScanCacheDirectory() when empty) when an
// intact entry KEY.capsules is there, else fitted and stored (a temporary file renamed; a cache
// that cannot be written is reported on standard error and the result used all the same). An
// InputError naming the mesh file when it cannot be read or has no triangles.
std::vector<CapsuleModel> cachedMeshCapsules(const MeshCapsulesRecipe& recipe,
                                             const std::string& cache_dir,
                                             MeshCapsulesReport* report = nullptr);

}  // namespace glissade
