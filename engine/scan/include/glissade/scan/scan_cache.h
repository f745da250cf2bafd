// Scans decomposed once: a scene that names a scan by its recipe (`scans:`) loads its convex
// parts from a cache instead of running the pipeline again (seconds for a large scan).
#pragma once

#include <istream>
#include <ostream>
#include <string>
#include <type_traits>
#include <vector>

#include "glissade/scan/scan_pipeline.h"

namespace glissade {

// The directory cached scans go in: $GLISSADE_CACHE_DIR, else $XDG_CACHE_HOME/glissade, else
// $HOME/.cache/glissade, else the system's temporary directory's glissade-cache.
std::string defaultScanCacheDirectory();

// The key rule of every cache entry glissade writes (scans, link capsules): 32 hex digits of
// XXH3-128 over `recipe_text` (the entry's format and every field of its recipe) and the bytes
// of `input`, so that any change to either makes a new entry. An InputError naming `input` and
// `expected` (what it should have been) when it cannot be read.
std::string cacheKey(const std::string& recipe_text, const std::string& input,
                     const std::string& expected);

// A recipe's cache key: cacheKey of the scan cache's format and the recipe, on its input file.
std::string scanCacheKey(const ScanRecipe& recipe);

// Plain values in cache entries: written and read as their bytes, in host byte order (a cache
// is this machine's own, not an exchange format). getCacheValue is false on a short read.
template <typename T>
void putCacheValue(std::ostream& out, const T& value) {
  static_assert(std::is_trivially_copyable_v<T>);
  out.write(reinterpret_cast<const char*>(&value), sizeof value);
}
template <typename T>
bool getCacheValue(std::istream& in, T* value) {
  static_assert(std::is_trivially_copyable_v<T>);
  return static_cast<bool>(in.read(reinterpret_cast<char*>(value), sizeof *value));
}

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
