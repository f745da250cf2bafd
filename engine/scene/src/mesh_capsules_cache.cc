#include "glissade/scene/mesh_capsules_cache.h"

#include <cstdint>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <memory>

#include <unistd.h>

#include <Eigen/Geometry>

#include "glissade/geometry/enclosing_capsule.h"
#include "glissade/io/input_error.h"
#include "glissade/io/mesh_file.h"
#include "glissade/scan/scan_cache.h"

namespace glissade {
namespace {

// Bump when the fit changes for the same recipe, or the entry's layout does.
constexpr char kMeshCapsulesFormat[] = "glissade link capsules 2";

// How much the capsules grow, as a fraction of the mesh's bounding-box diagonal [-]: four times
// the readers' weld tolerance (io/weld_vertices.h, 1e-6), so that welding never puts a vertex
// of the file outside.
constexpr double kMeshCapsuleSlack = 4e-6;

std::string meshRecipeText(const MeshCapsulesRecipe& r) {
  char text[256];
  std::snprintf(text, sizeof text, "%s|scale %.17g %.17g %.17g|capsules %d", kMeshCapsulesFormat,
                r.scale.x(), r.scale.y(), r.scale.z(), r.max_capsules);
  return text;
}

// Reads an entry; false (and nothing read) when it is missing, short or inconsistent.
bool readCapsulesEntry(const std::string& path, const std::string& key,
                       std::vector<CapsuleModel>* capsules) {
  std::ifstream in(path, std::ios::binary);
  if (!in) return false;
  char header[64] = {0};
  if (!in.read(header, sizeof header) ||
      std::string(header) != std::string(kMeshCapsulesFormat) + " " + key) {
    return false;
  }
  std::uint32_t n = 0;
  if (!getCacheValue(in, &n) || n == 0 || n > 64) return false;
  std::vector<CapsuleModel> read(n);
  for (CapsuleModel& c : read) {
    for (double* v : {&c.p_L_a.x(), &c.p_L_a.y(), &c.p_L_a.z(), &c.p_L_b.x(), &c.p_L_b.y(),
                      &c.p_L_b.z(), &c.radius}) {
      if (!getCacheValue(in, v) || !std::isfinite(*v)) return false;
    }
    if (!(c.radius >= 0.0)) return false;
  }
  char end[4] = {0};
  if (!in.read(end, 4) || std::memcmp(end, "end.", 4) != 0) return false;
  *capsules = std::move(read);
  return true;
}

void writeCapsulesEntry(const std::string& path, const std::string& key,
                        const std::vector<CapsuleModel>& capsules) {
  const std::string temporary = path + ".part" + std::to_string(::getpid());
  {
    std::ofstream out(temporary, std::ios::binary | std::ios::trunc);
    char header[64] = {0};
    std::snprintf(header, sizeof header, "%s %s", kMeshCapsulesFormat, key.c_str());
    out.write(header, sizeof header);
    putCacheValue(out, static_cast<std::uint32_t>(capsules.size()));
    for (const CapsuleModel& c : capsules) {
      for (double v : {c.p_L_a.x(), c.p_L_a.y(), c.p_L_a.z(), c.p_L_b.x(), c.p_L_b.y(),
                       c.p_L_b.z(), c.radius}) {
        putCacheValue(out, v);
      }
    }
    out.write("end.", 4);
    out.flush();
    if (!out) {
      throw InputError(temporary, 0, "cache", temporary, "a link capsule cache entry that can be written");
    }
  }
  std::filesystem::rename(temporary, path);
}

}  // namespace

std::string meshCapsulesCacheKey(const MeshCapsulesRecipe& recipe) {
  return cacheKey(meshRecipeText(recipe), recipe.mesh, "a readable mesh file");
}

std::vector<CapsuleModel> cachedMeshCapsules(const MeshCapsulesRecipe& recipe,
                                             const std::string& cache_dir,
                                             MeshCapsulesReport* report) {
  MeshCapsulesReport local;
  MeshCapsulesReport& r = report != nullptr ? *report : local;
  r = MeshCapsulesReport{};
  const std::string key = meshCapsulesCacheKey(recipe);
  const std::filesystem::path dir(cache_dir.empty() ? defaultScanCacheDirectory() : cache_dir);
  const std::string entry = (dir / (key + ".capsules")).string();
  std::vector<CapsuleModel> capsules;
  std::error_code ec;
  if (std::filesystem::exists(entry, ec)) {
    if (readCapsulesEntry(entry, key, &capsules)) {
      r.from_cache = true;
      return capsules;
    }
    std::fprintf(stderr, "glissade: %s: damaged link capsule cache entry; fitting %s again\n",
                 entry.c_str(), recipe.mesh.c_str());
  }
  // the mesh, scaled to metres, then the capsules around its triangles
  TriangleSoup mesh = readMeshFile(recipe.mesh);
  if (mesh.triangles.empty()) {
    throw InputError(recipe.mesh, 0, "triangles", "0", "a mesh with at least one triangle");
  }
  Eigen::AlignedBox3d box;
  for (const Eigen::Vector3d& v : mesh.vertices) box.extend(v);
  for (Eigen::Vector3d& v : mesh.vertices) v = v.cwiseProduct(recipe.scale);
  r.vertices = static_cast<int>(mesh.vertices.size());
  r.triangles = static_cast<int>(mesh.triangles.size());
  capsules = enclosingCapsules(mesh.vertices, mesh.triangles, recipe.max_capsules);
  // the reader welds coincident vertices (moving each by at most a millionth of the diagonal):
  // the capsules grow by a few times that, so that the file's own vertices are inside too
  const double slack = kMeshCapsuleSlack * box.diagonal().norm() * recipe.scale.maxCoeff();
  for (CapsuleModel& c : capsules) c.radius += slack;
  try {
    std::filesystem::create_directories(dir);
    writeCapsulesEntry(entry, key, capsules);
  } catch (const std::exception& e) {
    // the robot still loads; it will fit again next time
    std::fprintf(stderr, "glissade: link capsule cache %s not written (%s)\n",
                 dir.string().c_str(), e.what());
  }
  return capsules;
}

}  // namespace glissade
