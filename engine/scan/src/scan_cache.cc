#include "glissade/scan/scan_cache.h"

#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <memory>
#include <type_traits>
#include <vector>

#include <unistd.h>
#include <xxhash.h>

#include "glissade/io/input_error.h"
#include "glissade/io/mesh_file.h"

namespace glissade {
namespace {

// Bump when the pipeline's output changes for the same recipe, or the entry's layout does.
constexpr char kFormat[] = "glissade scan cache 4";  // 4: a mesh's parts cover no free space either
static_assert(std::is_trivially_copyable_v<ScanReport>, "the report is stored as bytes");

// The recipe's fields as text, in a fixed order and at full precision.
std::string recipeText(const ScanRecipe& r) {
  char text[1280];
  const DecompositionOptions& d = r.decomposition;
  std::snprintf(text, sizeof text,
                "%s|%zu|scale %.17g|up %c|rpy %.17g %.17g %.17g|p %.17g %.17g %.17g|crop %d %.17g "
                "%.17g %.17g %.17g %.17g %.17g|piece %.17g|outliers %d %.17g|parts %d|vertices "
                "%d|concavity %.17g|decimate %d|margin %.17g|budget %d|size %.17g",
                kFormat, sizeof(ScanReport), r.scale, r.up, r.rpy.x(), r.rpy.y(), r.rpy.z(),
                r.p_B.x(), r.p_B.y(), r.p_B.z(), r.crop ? 1 : 0, r.crop_B.min().x(),
                r.crop_B.min().y(), r.crop_B.min().z(), r.crop_B.max().x(), r.crop_B.max().y(),
                r.crop_B.max().z(), r.min_piece, r.outliers.neighbours, r.outliers.sigmas,
                d.max_parts, d.max_hull_vertices, d.concavity, d.decimate_to_triangles,
                r.max_margin, r.part_budget, r.max_size);
  return text;
}


// Reads an entry; false (and no partial result) when it is missing, short or inconsistent.
bool readEntry(const std::string& path, const std::string& key, CachedScan* scan) {
  std::ifstream in(path, std::ios::binary);
  if (!in) return false;
  char header[64] = {0};
  if (!in.read(header, sizeof header) || std::string(header) != std::string(kFormat) + " " + key) {
    return false;
  }
  CachedScan read;
  std::uint32_t n = 0;
  if (!getCacheValue(in, &read.report) || !getCacheValue(in, &n) || n == 0 || n > 100000) return false;
  read.parts.resize(n);
  for (ConvexPart& part : read.parts) {
    std::uint32_t m = 0;
    if (!getCacheValue(in, &part.margin) || !getCacheValue(in, &m) || m < 4 || m > 100000) return false;
    if (!(part.margin >= 0.0 && part.margin < 1.0)) return false;
    part.points.resize(m);
    for (Eigen::Vector3d& p : part.points) {
      if (!getCacheValue(in, &p.x()) || !getCacheValue(in, &p.y()) || !getCacheValue(in, &p.z()) || !p.allFinite()) return false;
    }
  }
  char end[4] = {0};
  if (!in.read(end, 4) || std::memcmp(end, "end.", 4) != 0) return false;
  if (static_cast<int>(n) != read.report.decomposition.parts) return false;
  *scan = std::move(read);
  return true;
}

// A name beside `path` no other process writes to (processes may fill the cache at once).
std::string temporaryBeside(const std::string& path) {
  return path + ".part" + std::to_string(::getpid());
}

void writeEntry(const std::string& path, const std::string& key, const CachedScan& scan) {
  const std::string temporary = temporaryBeside(path);
  {
    std::ofstream out(temporary, std::ios::binary | std::ios::trunc);
    char header[64] = {0};
    std::snprintf(header, sizeof header, "%s %s", kFormat, key.c_str());
    out.write(header, sizeof header);
    putCacheValue(out, scan.report);
    putCacheValue(out, static_cast<std::uint32_t>(scan.parts.size()));
    for (const ConvexPart& part : scan.parts) {
      putCacheValue(out, part.margin);
      putCacheValue(out, static_cast<std::uint32_t>(part.points.size()));
      for (const Eigen::Vector3d& p : part.points) {
        putCacheValue(out, p.x());
        putCacheValue(out, p.y());
        putCacheValue(out, p.z());
      }
    }
    out.write("end.", 4);
    out.flush();
    if (!out) throw InputError(temporary, 0, "cache", temporary, "a scan cache entry that can be written");
  }
  std::filesystem::rename(temporary, path);
}

}  // namespace

std::string defaultScanCacheDirectory() {
  if (const char* dir = std::getenv("GLISSADE_CACHE_DIR"); dir != nullptr && *dir != '\0') return dir;
  if (const char* xdg = std::getenv("XDG_CACHE_HOME"); xdg != nullptr && *xdg != '\0') {
    return std::string(xdg) + "/glissade";
  }
  if (const char* home = std::getenv("HOME"); home != nullptr && *home != '\0') {
    return std::string(home) + "/.cache/glissade";
  }
  return (std::filesystem::temp_directory_path() / "glissade-cache").string();
}

std::string cacheKey(const std::string& recipe_text, const std::string& input,
                     const std::string& expected) {
  std::ifstream in(input, std::ios::binary);
  if (!in) throw InputError(input, 0, "file", input, expected);
  std::unique_ptr<XXH3_state_t, XXH_errorcode (*)(XXH3_state_t*)> state(XXH3_createState(),
                                                                        XXH3_freeState);
  XXH3_128bits_reset(state.get());
  XXH3_128bits_update(state.get(), recipe_text.data(), recipe_text.size());
  std::vector<char> buffer(1 << 16);
  while (in.read(buffer.data(), static_cast<std::streamsize>(buffer.size())) || in.gcount() > 0) {
    XXH3_128bits_update(state.get(), buffer.data(), static_cast<std::size_t>(in.gcount()));
  }
  const XXH128_hash_t hash = XXH3_128bits_digest(state.get());
  char hex[33];
  std::snprintf(hex, sizeof hex, "%016llx%016llx", static_cast<unsigned long long>(hash.high64),
                static_cast<unsigned long long>(hash.low64));
  return hex;
}

std::string scanCacheKey(const ScanRecipe& recipe) {
  return cacheKey(recipeText(recipe), recipe.input, "a readable scan file");
}

CachedScan cachedScan(const ScanRecipe& recipe, const std::string& cache_dir,
                      const ScanProgress& progress) {
  validateScanRecipe(recipe);
  const std::string key = scanCacheKey(recipe);
  const std::filesystem::path dir(cache_dir);
  const std::string entry = (dir / (key + ".parts")).string();
  const std::string mesh = (dir / (key + ".obj")).string();
  CachedScan scan;
  if (std::filesystem::exists(entry)) {
    if (readEntry(entry, key, &scan) && std::filesystem::exists(mesh)) {
      scan.report.from_cache = true;
      scan.cleaned_mesh = mesh;
      scan.key = key;
      return scan;
    }
    std::fprintf(stderr, "glissade: %s: damaged scan cache entry; decomposing %s again\n",
                 entry.c_str(), recipe.input.c_str());
  }
  ScanResult result = runScanPipeline(recipe, progress);
  scan.parts = std::move(result.parts);
  scan.report = result.report;
  scan.key = key;
  try {
    std::filesystem::create_directories(dir);
    // the mesh first: an entry is only ever there with its mesh
    writeObjFile(temporaryBeside(mesh), result.cleaned);
    std::filesystem::rename(temporaryBeside(mesh), mesh);
    writeEntry(entry, key, scan);
    scan.cleaned_mesh = mesh;
  } catch (const std::exception& e) {
    // the scene still loads; it will decompose again next time
    std::fprintf(stderr, "glissade: scan cache %s not written (%s)\n", cache_dir.c_str(), e.what());
  }
  return scan;
}

}  // namespace glissade
