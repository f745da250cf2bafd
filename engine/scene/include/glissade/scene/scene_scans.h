// The step that turns a scene's scan recipes (`scans:`) into obstacles: the only part of loading
// a scene that runs the scan pipeline (CGAL, HACD) and writes the scan cache.
#pragma once

#include <string>

#include "glissade/scene/scene.h"

namespace glissade {

// Decomposes every scan of `scene` not yet resolved, or reads it from the cache in
// `scan_cache_dir` (empty: defaultScanCacheDirectory()), and puts its parts into
// scene->obstacles as NAME_0, NAME_1, ... where the recipe stood among the obstacles of the
// file; paths of later obstacles follow them. Errors are InputErrors naming the recipe's line.
void resolveScans(Scene* scene, const std::string& scan_cache_dir = "");

// loadScene, then resolveScans: the scene as a simulation needs it.
Scene loadSceneWithScans(const std::string& path, const std::string& scan_cache_dir = "");

}  // namespace glissade
