// Scans decomposed once: a scene that names a scan by its recipe (`scans:`) loads its convex
// parts from a cache instead of running the pipeline again (seconds for a large scan).
#pragma once

#include <string>
#include <vector>

#include "glissade/scan/scan_pipeline.h"

namespace glissade {

// The directory cached scans go in: $GLISSADE_CACHE_DIR, else $XDG_CACHE_HOME/glissade, else
// $HOME/.cache/glissade, else the system's temporary directory's glissade-cache.
std::string defaultScanCacheDirectory();

// A recipe's cache key, 32 hex digits: XXH3-128 of the cache format, every field of the
// recipe and the bytes of its input file, so that any change to either makes a new entry.
// An InputError when the input cannot be read.
std::string scanCacheKey(const ScanRecipe& recipe);

// A scan as a scene uses it: the parts, the report and the cleaned surface as a mesh file.
struct CachedScan {
  std::vector<ConvexPart> parts;
  ScanReport report;            // report.from_cache tells whether the pipeline ran
  std::string cleaned_mesh;     // OBJ file of the cleaned surface, in the cache
  std::string key;
};

// The recipe's parts from `cache_dir` when an intact entry is there, else from
// runScanPipeline, then stored (written whole or not at all: a temporary file renamed). A
// damaged entry is reported on standard error and recomputed; a cache that cannot be written
// is reported and the result used all the same.
CachedScan cachedScan(const ScanRecipe& recipe, const std::string& cache_dir,
                      const ScanProgress& progress = {});

}  // namespace glissade
