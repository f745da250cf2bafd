#include "glissade/scene/scene_scans.h"

#include <utility>
#include <vector>

#include "glissade/io/input_error.h"
#include "glissade/scan/scan_cache.h"

namespace glissade {

void resolveScans(Scene* scene, const std::string& scan_cache_dir) {
  const std::string cache_dir = scan_cache_dir.empty() ? defaultScanCacheDirectory() : scan_cache_dir;
  int inserted = 0;  // obstacles already inserted before the next scan's place
  for (SceneScan& s : scene->scans) {
    if (s.resolved) {
      inserted += s.obstacle_count;
      continue;
    }
    CachedScan cached;
    try {
      cached = cachedScan(s.recipe, cache_dir);
    } catch (const InputError& e) {
      s.input_field.fail(std::string("a scan the pipeline can take (") + e.what() + ")");
    }
    std::vector<ObstacleModel> parts(cached.parts.size());
    for (std::size_t k = 0; k < parts.size(); ++k) {
      ObstacleModel& o = parts[k];
      o.name = s.name + "_" + std::to_string(k);
      o.shape = ObstacleShape::kHull;
      o.points = cached.parts[k].points;
      o.margin = cached.parts[k].margin;
      o.is_protected = s.is_protected;
      for (const ObstacleModel& other : scene->obstacles) {
        if (other.name == o.name) {
          s.name_field.fail("a name such that no other obstacle is called " + o.name);
        }
      }
    }
    const int at = s.first_obstacle + inserted;
    const int count = static_cast<int>(parts.size());
    scene->obstacles.insert(scene->obstacles.begin() + at, std::make_move_iterator(parts.begin()),
                            std::make_move_iterator(parts.end()));
    for (ObstaclePath& path : scene->paths) {
      if (path.obstacle >= at) path.obstacle += count;
    }
    s.first_obstacle = at;
    s.obstacle_count = count;
    s.report = cached.report;
    s.cache_key = cached.key;
    s.resolved = true;
    if (!cached.cleaned_mesh.empty()) scene->scan_meshes.push_back(cached.cleaned_mesh);
    inserted += count;
  }
}

Scene loadSceneWithScans(const std::string& path, const std::string& scan_cache_dir) {
  Scene scene = loadScene(path);
  resolveScans(&scene, scan_cache_dir);
  return scene;
}

}  // namespace glissade
