#include "cli/scan_command.h"

#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>

#include <unistd.h>

#include <yaml-cpp/yaml.h>

#include "glissade/io/input_error.h"
#include "glissade/io/mesh_file.h"
#include "glissade/scan/obstacle_limits.h"
#include "glissade/scan/scan_pipeline.h"
#include "glissade/scene/scene.h"
#include "glissade/scene/scene_scans.h"

namespace glissade {
namespace {

using Clock = std::chrono::steady_clock;

// Progress on standard error. On a terminal, a bar with the stage and an estimate of the time
// left, redrawn in place (the fraction shown never goes back: HACD may restart with other
// settings); elsewhere (a log file, a pipe), one line per stage with its name and time, and
// nothing else.
class ScanProgressReporter {
 public:
  explicit ScanProgressReporter(bool on)
      : on_(on), terminal_(::isatty(STDERR_FILENO) != 0), start_(Clock::now()), stage_start_(start_) {}

  void operator()(double fraction, const char* stage) {
    if (!on_) return;
    if (!terminal_) {
      // a stage ends when the next begins ("done" ends the last)
      if (stage_ != stage) {
        const Clock::time_point now = Clock::now();
        if (!stage_.empty()) {
          std::fprintf(stderr, "%s %.2f s\n", stage_.c_str(), std::chrono::duration<double>(now - stage_start_).count());
          std::fflush(stderr);
        }
        stage_ = stage;
        stage_start_ = now;
      }
      return;
    }
    shown_ = std::max(shown_, std::clamp(fraction, 0.0, 1.0));
    const double elapsed = std::chrono::duration<double>(Clock::now() - start_).count();
    const int filled = static_cast<int>(30 * shown_);
    const double left = shown_ > 0.02 ? elapsed * (1.0 - shown_) / shown_ : 0.0;
    std::fprintf(stderr, "\r%-14s [%-30s] %3.0f%%  %5.1f s, about %5.1f s left", stage,
                 std::string(filled, '#').c_str(), 100.0 * shown_, elapsed, left);
    if (shown_ >= 1.0) std::fprintf(stderr, "\n");
    std::fflush(stderr);
  }

 private:
  bool on_;
  bool terminal_;
  Clock::time_point start_;
  Clock::time_point stage_start_;
  std::string stage_;
  double shown_ = 0.0;
};

Eigen::Vector3d vector3(const std::vector<double>& v, const char* flag) {
  if (v.empty()) return Eigen::Vector3d::Zero();
  if (v.size() != 3) {
    throw InputError(std::string(flag) + ": " + std::to_string(v.size()) + " values: expected 3");
  }
  const Eigen::Vector3d out(v[0], v[1], v[2]);
  if (!out.allFinite()) throw InputError(std::string(flag) + ": expected finite numbers");
  return out;
}

// The command line as a recipe, each flag checked under its own name.
ScanRecipe recipeOf(const ScanOptions& o) {
  if (o.out.empty()) throw InputError("--out: (missing): expected a scene file to write");
  if (!(o.scale >= kLeastScanScale && o.scale <= kMostScanScale)) {
    throw InputError("--scale: " + std::to_string(o.scale) + ": expected a factor in [1e-6, 1e6] m per unit");
  }
  // --units names a scale: with --scale too, they must agree
  double scale = o.scale;
  if (!o.units.empty()) {
    const double named = o.units == "mm" ? 0.001 : o.units == "cm" ? 0.01 : o.units == "m" ? 1.0 : 0.0;
    if (named == 0.0) throw InputError("--units: " + o.units + ": expected mm, cm or m");
    if (o.scale != 1.0 && o.scale != named) {
      throw InputError("--units: " + o.units + " with --scale " + std::to_string(o.scale) +
                       ": expected one of them, or the two agreeing");
    }
    scale = named;
  }
  if (o.up != "z" && o.up != "y") throw InputError("--up: " + o.up + ": expected z or y");
  auto check = [](bool ok, const char* flag, const std::string& value, const char* expected) {
    if (!ok) throw InputError(std::string(flag) + ": " + value + ": expected " + expected);
  };
  check(o.parts >= 1, "--parts", std::to_string(o.parts), "a number of parts >= 1");
  check(o.max_vertices >= 4, "--max-vertices", std::to_string(o.max_vertices), "a number >= 4");
  check(o.decimate >= 100, "--decimate", std::to_string(o.decimate), "a number of faces >= 100");
  check(o.concavity > 0.0 && std::isfinite(o.concavity), "--concavity", std::to_string(o.concavity),
        "a fraction of the diagonal > 0");
  check(o.min_piece >= 0.0 && o.min_piece < 1.0, "--min-piece", std::to_string(o.min_piece),
        "a fraction in [0, 1)");
  check(o.outlier_neighbours >= 0, "--outliers", std::to_string(o.outlier_neighbours),
        "a number of neighbours >= 0 (0: off)");
  check(o.outlier_sigmas > 0.0 && std::isfinite(o.outlier_sigmas), "--outlier-sigmas",
        std::to_string(o.outlier_sigmas), "a number of standard deviations > 0");
  check(o.max_margin > 0.0 && o.max_margin <= kMostHullMargin, "--max-margin", std::to_string(o.max_margin),
        "a margin in (0, 0.1] m (the most a scene's hull obstacle may have)");
  check(o.part_budget >= 1 && o.part_budget <= kMostScanParts, "--part-budget", std::to_string(o.part_budget),
        "a number of parts from 1 to 10000");
  check(o.max_size > 0.0 && o.max_size <= kMostScanSize, "--max-size", std::to_string(o.max_size),
        "a size in (0, 1000] m");
  ScanRecipe r;
  r.input = o.input;
  r.scale = scale;
  r.up = o.up[0];
  r.rpy = vector3(o.rpy, "--rpy");
  r.p_B = vector3(o.translate, "--translate");
  if (!o.crop.empty()) {
    if (o.crop.size() != 6) {
      throw InputError("--crop: " + std::to_string(o.crop.size()) + " values: expected 6");
    }
    const Eigen::Vector3d lo(o.crop[0], o.crop[1], o.crop[2]), hi(o.crop[3], o.crop[4], o.crop[5]);
    if (!lo.allFinite() || !hi.allFinite() || (lo.array() >= hi.array()).any()) {
      throw InputError("--crop: expected finite xmin,ymin,zmin,xmax,ymax,zmax, each min below its max");
    }
    r.crop = true;
    r.crop_B = Eigen::AlignedBox3d(lo, hi);
  }
  r.min_piece = o.min_piece;
  r.outliers.neighbours = o.outlier_neighbours;
  r.outliers.sigmas = o.outlier_sigmas;
  r.decomposition.max_parts = o.parts;
  r.decomposition.max_hull_vertices = o.max_vertices;
  r.decomposition.concavity = o.concavity;
  r.decomposition.decimate_to_triangles = o.decimate;
  r.max_margin = o.max_margin;
  r.part_budget = o.part_budget;
  r.max_size = o.max_size;
  return r;
}

YAML::Node hullObstacles(const std::vector<ConvexPart>& parts) {
  YAML::Node obstacles(YAML::NodeType::Sequence);
  for (std::size_t i = 0; i < parts.size(); ++i) {
    YAML::Node obstacle;
    obstacle["name"] = "scan_" + std::to_string(i);
    obstacle["shape"] = "hull";
    for (const Eigen::Vector3d& v : parts[i].points) {
      YAML::Node point(YAML::NodeType::Sequence);
      point.SetStyle(YAML::EmitterStyle::Flow);
      for (int k = 0; k < 3; ++k) point.push_back(v[k]);
      obstacle["points"].push_back(point);
    }
    obstacle["margin"] = parts[i].margin;
    obstacles.push_back(obstacle);
  }
  return obstacles;
}

// The base scene's YAML with its robot as an absolute path (it may be relative to the base),
// in either form (`robot: FILE` or `robot: {file: FILE, base: ..., tip: ...}`).
YAML::Node baseSceneNode(const std::string& base_path) {
  YAML::Node scene = YAML::LoadFile(base_path);
  YAML::Node file = scene["robot"].IsMap() ? scene["robot"]["file"] : scene["robot"];
  const std::filesystem::path robot =
      std::filesystem::path(base_path).parent_path() / file.as<std::string>();
  if (std::filesystem::is_regular_file(robot)) {
    if (scene["robot"].IsMap()) {
      scene["robot"]["file"] = std::filesystem::absolute(robot).string();
    } else {
      scene["robot"] = std::filesystem::absolute(robot).string();
    }
  }
  return scene;
}

void writeYaml(const std::string& path, const std::string& comment, const YAML::Node& node) {
  std::ofstream out(path);
  if (!out) throw InputError(path, 0, "--out", path, "a file that can be written");
  out << comment << YAML::Dump(node) << "\n";
  out.close();
  if (!out) throw InputError(path, 0, "--out", path, "a file written whole");
}

// The files of one scan's output, written so that a failure leaves the directory as it was: the
// scene (or fragment) is written under a pending name beside the output and takes the output's
// name only when committed; the cleaned scan mesh is written under its own name (the scene names
// it), a file already there kept aside until then and put back otherwise.
class ScanOutputFiles {
 public:
  explicit ScanOutputFiles(const std::filesystem::path& out)
      : out_(out),
        mesh_(out.parent_path() / (out.stem().string() + ".scan.obj")),
        pending_(out.parent_path() / ("." + out.stem().string() + ".pending-" + std::to_string(::getpid()) + ".yaml")),
        kept_mesh_(out.parent_path() / ("." + mesh_.filename().string() + ".kept-" + std::to_string(::getpid()))) {}

  ~ScanOutputFiles() {
    if (committed_) return;
    std::error_code ignored;
    std::filesystem::remove(pending_, ignored);
    if (mesh_written_) std::filesystem::remove(mesh_, ignored);
    if (mesh_kept_) std::filesystem::rename(kept_mesh_, mesh_, ignored);
  }

  // The mesh's name, as the scene names it (beside the scene).
  std::string meshName() const { return mesh_.filename().string(); }
  // Where the scene is written before it is committed.
  std::string pendingPath() const { return pending_.string(); }

  void writeMesh(const TriangleSoup& mesh) {
    std::error_code error;
    if (std::filesystem::exists(mesh_)) {
      std::filesystem::rename(mesh_, kept_mesh_, error);
      if (error) throw InputError(mesh_.string(), 0, "--out", mesh_.string(), "a scan mesh that can be replaced");
      mesh_kept_ = true;
    }
    mesh_written_ = true;
    writeObjFile(mesh_.string(), mesh);
  }

  // The pending scene takes the output's name; the mesh kept aside is removed.
  void commit() {
    std::error_code error;
    std::filesystem::rename(pending_, out_, error);
    if (error) throw InputError(out_.string(), 0, "--out", out_.string(), "a file that can be written");
    committed_ = true;
    if (mesh_kept_) std::filesystem::remove(kept_mesh_, error);
  }

 private:
  std::filesystem::path out_, mesh_, pending_, kept_mesh_;
  bool mesh_written_ = false;
  bool mesh_kept_ = false;
  bool committed_ = false;
};

}  // namespace

nlohmann::json scanToScene(const ScanOptions& o) {
  // arguments first: nothing is read or written before they are right
  const ScanRecipe recipe = recipeOf(o);
  const std::string base_path = resolveScenePath(o.base_scene);
  loadSceneWithScans(base_path);  // the base must be a valid scene itself

  ScanProgressReporter bar(o.progress);
  const ScanResult scan = runScanPipeline(recipe, std::ref(bar));
  const ScanReport& r = scan.report;
  const DecompositionReport& d = r.decomposition;

  // the cleaned scan beside the output, for display; the scene or fragment is loaded back from
  // a pending file before it takes the output's name (files.commit), and on any failure nothing
  // is left written (files' destructor)
  const std::filesystem::path out_path(o.out);
  ScanOutputFiles files(out_path);
  files.writeMesh(scan.cleaned);
  const std::string mesh_name = files.meshName();
  char comment[256];
  std::snprintf(comment, sizeof comment,
                "# Written by `glissade scan %s`: %zu convex parts enclosing every cleaned input "
                "point (largest margin %.6g m).\n",
                o.input.c_str(), scan.parts.size(), r.max_margin);
  if (o.fragment) {
    // a fragment: the obstacles and the scan mesh, for scenes to include; checked through a
    // scene that includes it
    YAML::Node fragment;
    fragment["fragment"] = out_path.stem().string();
    fragment["description"] = "scan of " + o.input + " (glissade scan)";
    fragment["scan_mesh"] = mesh_name;
    fragment["obstacles"] = hullObstacles(scan.parts);
    writeYaml(files.pendingPath(), comment, fragment);
    YAML::Node check = baseSceneNode(base_path);
    if (o.replace_obstacles) check.remove("obstacles");
    check["include"].push_back(std::filesystem::absolute(files.pendingPath()).string());
    const std::filesystem::path check_path =
        std::filesystem::temp_directory_path() / ("glissade-scan-check-" + std::to_string(::getpid()) + ".yaml");
    writeYaml(check_path.string(), "", check);
    try {
      loadSceneWithScans(check_path.string());
    } catch (...) {
      std::filesystem::remove(check_path);
      throw;
    }
    std::filesystem::remove(check_path);
  } else {
    // a scene: the base's, with the parts as hull obstacles (their margins as collision margins)
    YAML::Node scene = baseSceneNode(base_path);
    YAML::Node obstacles(YAML::NodeType::Sequence);
    if (!o.replace_obstacles && scene["obstacles"]) {
      for (const YAML::Node& obstacle : scene["obstacles"]) obstacles.push_back(obstacle);
    }
    for (const YAML::Node& obstacle : hullObstacles(scan.parts)) obstacles.push_back(obstacle);
    scene["obstacles"] = obstacles;
    scene["scan_mesh"] = mesh_name;
    scene["name"] = out_path.stem().string();
    scene["description"] = "scan of " + o.input + " on " + o.base_scene + " (glissade scan)";
    writeYaml(files.pendingPath(), comment, scene);
    loadSceneWithScans(files.pendingPath());  // what was written loads as a scene
  }
  files.commit();

  nlohmann::json report;
  report["input"] = o.input;
  report["point_cloud"] = r.point_cloud;
  report["input_vertices"] = r.input_points;
  report["input_faces"] = r.input_faces;
  report["cropped_points"] = r.cropped_points;
  report["outliers_dropped"] = r.outliers_dropped;
  report["small_pieces_dropped"] = r.small_pieces_dropped;
  report["cleaned_points"] = r.cleaned_points;
  report["surface_samples"] = r.surface_samples;
  report["cleaned_faces"] = r.cleaned_faces;
  report["decimated_faces"] = d.decimated_triangles;
  report["parts"] = d.parts;
  report["inside_parts_dropped"] = d.dropped_inside_parts;
  report["split_parts"] = d.split_parts;
  report["slab_parts"] = d.slab_parts;
  report["free_space_parts"] = d.free_space_parts;
  report["size_m"] = r.size;
  report["reconstructed_points"] = r.reconstructed_points;
  report["output_vertices"] = d.output_vertices;
  report["output_faces"] = r.output_faces;
  report["mesh_volume_m3"] = d.mesh_volume;
  report["hull_volume_m3"] = d.hull_volume;
  report["max_outside_distance_m"] = d.max_outside_distance;
  report["max_margin_m"] = r.max_margin;
  report["seconds_read"] = r.seconds_read;
  report["seconds_clean"] = r.seconds_clean;
  report["seconds_reconstruct"] = r.seconds_reconstruct;
  report["seconds_decimate"] = d.seconds_decimate;
  report["seconds_decompose"] = d.seconds_decompose;
  report["seconds_reduce"] = d.seconds_reduce;
  report[o.fragment ? "fragment" : "scene"] = o.out;
  return report;
}

std::string scanReportText(const nlohmann::json& r) {
  std::ostringstream s;
  char line[320];
  if (r["point_cloud"].get<bool>()) {
    std::snprintf(line, sizeof line,
                  "input      point cloud of %d points, %.3g m across (%d outside the crop, %d "
                  "outliers dropped); surface of %d faces through %d of the %d left\n",
                  r["input_vertices"].get<int>(), r["size_m"].get<double>(), r["cropped_points"].get<int>(),
                  r["outliers_dropped"].get<int>(), r["cleaned_faces"].get<int>(),
                  r["reconstructed_points"].get<int>(), r["cleaned_points"].get<int>());
  } else {
    std::snprintf(line, sizeof line,
                  "input      %d vertices, %d faces, %.3g m across (%d vertices outside the crop, "
                  "%d small pieces dropped: %d faces left; %d points sampled on its large faces)\n",
                  r["input_vertices"].get<int>(), r["input_faces"].get<int>(), r["size_m"].get<double>(),
                  r["cropped_points"].get<int>(), r["small_pieces_dropped"].get<int>(),
                  r["cleaned_faces"].get<int>(), r["surface_samples"].get<int>());
  }
  s << line;
  std::snprintf(line, sizeof line,
                "output     %d convex parts (%d added by splitting to the margin bound or off free space, %d slabs, "
                "%d inside others dropped), %d vertices, %d faces\n",
                r["parts"].get<int>(), r["split_parts"].get<int>(), r["slab_parts"].get<int>(),
                r["inside_parts_dropped"].get<int>(), r["output_vertices"].get<int>(),
                r["output_faces"].get<int>());
  s << line;
  if (r["free_space_parts"].get<int>() > 0) {
    std::snprintf(line, sizeof line,
                  "warning    %d parts still cover space far from every scanned point (the part budget "
                  "was reached; a larger --part-budget splits them)\n",
                  r["free_space_parts"].get<int>());
    s << line;
  }
  std::snprintf(line, sizeof line, "volume     hulls %.6f m^3 vs mesh %.6f m^3 (overlaps counted twice)\n",
                r["hull_volume_m3"].get<double>(), r["mesh_volume_m3"].get<double>());
  s << line;
  std::snprintf(line, sizeof line,
                "enclosure  every cleaned input point within its part's margin: largest distance "
                "%.5f m = largest margin %.5f m\n",
                r["max_outside_distance_m"].get<double>(), r["max_margin_m"].get<double>());
  s << line;
  std::snprintf(line, sizeof line,
                "time       read %.2f s, clean %.2f s, reconstruct %.2f s, decimate %.2f s, "
                "decompose %.2f s, reduce %.2f s\n",
                r["seconds_read"].get<double>(), r["seconds_clean"].get<double>(),
                r["seconds_reconstruct"].get<double>(), r["seconds_decimate"].get<double>(),
                r["seconds_decompose"].get<double>(), r["seconds_reduce"].get<double>());
  s << line;
  if (r.contains("fragment")) {
    s << "fragment   " << r["fragment"].get<std::string>() << " (a scene takes it with `include: [FILE]`)\n";
  } else {
    s << "scene      " << r["scene"].get<std::string>() << "\n";
  }
  return s.str();
}

}  // namespace glissade
