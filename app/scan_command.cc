#include "scan_command.h"

#include <chrono>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <numeric>
#include <sstream>

#include <yaml-cpp/yaml.h>

#include "glissade/engine/convex_decomposition.h"
#include "glissade/engine/input_error.h"
#include "glissade/engine/scene.h"
#include "mesh_file.h"

namespace glissade {
namespace {

using Clock = std::chrono::steady_clock;

double secondsSince(Clock::time_point t0) {
  return std::chrono::duration<double>(Clock::now() - t0).count();
}

// Keeps the triangles whose vertices are all kept, and only the vertices they use.
TriangleSoup keepTriangles(const TriangleSoup& in, const std::vector<bool>& keep_triangle) {
  TriangleSoup out;
  std::vector<int> index(in.vertices.size(), -1);
  for (std::size_t t = 0; t < in.triangles.size(); ++t) {
    if (!keep_triangle[t]) continue;
    std::array<int, 3> tri;
    for (int k = 0; k < 3; ++k) {
      int& i = index[in.triangles[t][k]];
      if (i < 0) {
        i = static_cast<int>(out.vertices.size());
        out.vertices.push_back(in.vertices[in.triangles[t][k]]);
      }
      tri[k] = i;
    }
    out.triangles.push_back(tri);
  }
  return out;
}

// Drops disconnected pieces (through shared vertices) smaller than `fraction` of the mesh.
TriangleSoup dropSmallPieces(const TriangleSoup& in, double fraction, int* dropped) {
  std::vector<int> parent(in.vertices.size());
  std::iota(parent.begin(), parent.end(), 0);
  auto find = [&parent](int i) {
    while (parent[i] != i) i = parent[i] = parent[parent[i]];
    return i;
  };
  for (const auto& t : in.triangles) {
    parent[find(t[1])] = find(t[0]);
    parent[find(t[2])] = find(t[0]);
  }
  std::vector<int> size(in.vertices.size(), 0);
  for (const auto& t : in.triangles) ++size[find(t[0])];
  const double least = fraction * static_cast<double>(in.triangles.size());
  std::vector<bool> keep(in.triangles.size());
  *dropped = 0;
  std::vector<bool> counted(in.vertices.size(), false);
  for (std::size_t t = 0; t < in.triangles.size(); ++t) {
    const int root = find(in.triangles[t][0]);
    keep[t] = size[root] >= least;
    if (!keep[t] && !counted[root]) {
      counted[root] = true;
      ++*dropped;
    }
  }
  return keepTriangles(in, keep);
}

// A progress bar with an estimate of the time left, on standard error.
class ProgressBar {
 public:
  explicit ProgressBar(bool on) : on_(on), start_(Clock::now()) {}
  void operator()(double fraction) {
    if (!on_) return;
    const double elapsed = secondsSince(start_);
    const int filled = static_cast<int>(30 * std::clamp(fraction, 0.0, 1.0));
    const double left = fraction > 0.02 ? elapsed * (1.0 - fraction) / fraction : 0.0;
    std::fprintf(stderr, "\rdecomposing [%-30s] %3.0f%%  %5.1f s, about %5.1f s left",
                 std::string(filled, '#').c_str(), 100.0 * fraction, elapsed, left);
    if (fraction >= 1.0) std::fprintf(stderr, "\n");
    std::fflush(stderr);
  }

 private:
  bool on_;
  Clock::time_point start_;
};

std::vector<double> vector3(const std::vector<double>& v, const char* field, int n) {
  if (v.empty()) return std::vector<double>(n, 0.0);
  if (static_cast<int>(v.size()) != n) {
    throw InputError(std::string(field) + ": " + std::to_string(v.size()) + " values: expected " +
                     std::to_string(n));
  }
  for (double x : v) {
    if (!std::isfinite(x)) throw InputError(std::string(field) + ": " + std::to_string(x) + ": expected finite numbers");
  }
  return v;
}

}  // namespace

nlohmann::json scanToScene(const ScanOptions& o) {
  // arguments first: nothing is read or written before they are right
  if (o.out.empty()) throw InputError("--out: (missing): expected a scene file to write");
  if (!(o.scale > 0.0) || !std::isfinite(o.scale)) {
    throw InputError("--scale: " + std::to_string(o.scale) + ": expected a factor > 0");
  }
  if (o.up != "z" && o.up != "y") throw InputError("--up: " + o.up + ": expected z or y");
  if (o.parts < 1 || o.max_vertices < 4 || o.decimate < 100 || !(o.concavity > 0.0) ||
      !(o.min_piece >= 0.0 && o.min_piece < 1.0)) {
    throw InputError("--parts/--max-vertices/--decimate/--concavity/--min-piece: expected >= 1, "
                     ">= 4, >= 100, > 0 and in [0, 1)");
  }
  const std::vector<double> rpy = vector3(o.rpy, "--rpy", 3);
  const std::vector<double> translate = vector3(o.translate, "--translate", 3);
  if (!o.crop.empty()) vector3(o.crop, "--crop", 6);
  const std::string base_path = resolveScenePath(o.base_scene);
  loadScene(base_path);  // the base must be a valid scene itself

  nlohmann::json report;
  const Clock::time_point t_read = Clock::now();
  TriangleSoup mesh = readMeshFile(o.input);
  report["input"] = o.input;
  report["input_vertices"] = mesh.vertices.size();
  report["input_faces"] = mesh.triangles.size();
  report["seconds_read"] = secondsSince(t_read);

  // into the robot's base frame: units, up axis, turn, move
  const Clock::time_point t_clean = Clock::now();
  const Eigen::Matrix3d R_up = o.up == "y"
                                   ? Eigen::AngleAxisd(M_PI / 2, Eigen::Vector3d::UnitX()).toRotationMatrix()
                                   : Eigen::Matrix3d::Identity();
  const Eigen::Matrix3d R = (Eigen::AngleAxisd(rpy[2], Eigen::Vector3d::UnitZ()) *
                             Eigen::AngleAxisd(rpy[1], Eigen::Vector3d::UnitY()) *
                             Eigen::AngleAxisd(rpy[0], Eigen::Vector3d::UnitX()))
                                .toRotationMatrix() * R_up;
  const Eigen::Vector3d p(translate[0], translate[1], translate[2]);
  for (Eigen::Vector3d& v : mesh.vertices) v = R * (o.scale * v) + p;

  // clean-up: the workspace box, then small disconnected pieces
  if (!o.crop.empty()) {
    const Eigen::Vector3d lo(o.crop[0], o.crop[1], o.crop[2]), hi(o.crop[3], o.crop[4], o.crop[5]);
    std::vector<bool> keep(mesh.triangles.size());
    for (std::size_t t = 0; t < mesh.triangles.size(); ++t) {
      keep[t] = true;
      for (int k = 0; k < 3; ++k) {
        const Eigen::Vector3d& v = mesh.vertices[mesh.triangles[t][k]];
        keep[t] = keep[t] && (v.array() >= lo.array()).all() && (v.array() <= hi.array()).all();
      }
    }
    mesh = keepTriangles(mesh, keep);
    if (mesh.triangles.empty()) {
      throw InputError("--crop: nothing of " + o.input + " is inside the box: expected a box around the scan");
    }
  }
  int pieces_dropped = 0;
  mesh = dropSmallPieces(mesh, o.min_piece, &pieces_dropped);
  report["cropped_and_cleaned_faces"] = mesh.triangles.size();
  report["small_pieces_dropped"] = pieces_dropped;
  report["seconds_clean"] = secondsSince(t_clean);

  // the decomposition
  DecompositionOptions options;
  options.max_parts = o.parts;
  options.max_hull_vertices = o.max_vertices;
  options.concavity = o.concavity;
  options.decimate_to_triangles = o.decimate;
  DecompositionReport d;
  ProgressBar bar(o.progress);
  const std::vector<ConvexPart> parts = decomposeConvex(mesh, options, &d, std::ref(bar));
  report["decimated_faces"] = d.decimated_triangles;
  report["parts"] = d.parts;
  report["inside_parts_dropped"] = d.dropped_inside_parts;
  report["output_vertices"] = d.output_vertices;
  int output_faces = 0;
  for (const ConvexPart& part : parts) output_faces += 2 * static_cast<int>(part.points.size()) - 4;
  report["output_faces"] = output_faces;  // a convex polytope with triangular faces: 2V - 4
  report["mesh_volume_m3"] = d.mesh_volume;
  report["hull_volume_m3"] = d.hull_volume;
  report["max_outside_distance_m"] = d.max_outside_distance;
  double max_margin = 0.0;
  for (const ConvexPart& part : parts) max_margin = std::max(max_margin, part.margin);
  report["max_margin_m"] = max_margin;
  report["seconds_decimate"] = d.seconds_decimate;
  report["seconds_decompose"] = d.seconds_decompose;
  report["seconds_reduce"] = d.seconds_reduce;

  // the scene: the base's, with the parts as hull obstacles (their margins as collision margins)
  YAML::Node scene = YAML::LoadFile(base_path);
  if (o.replace_obstacles || !scene["obstacles"]) scene["obstacles"] = YAML::Node(YAML::NodeType::Sequence);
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
    scene["obstacles"].push_back(obstacle);
  }
  // the cleaned scan beside the scene, for display
  const std::filesystem::path out_path(o.out);
  const std::string mesh_name = out_path.stem().string() + ".scan.obj";
  writeObjFile((out_path.parent_path() / mesh_name).string(), mesh);
  scene["scan_mesh"] = mesh_name;
  scene["name"] = out_path.stem().string();
  scene["description"] = "scan of " + o.input + " on " + o.base_scene + " (glissade scan)";
  std::ofstream out(o.out);
  if (!out) throw InputError(o.out, 0, "--out", o.out, "a scene file that can be written");
  out << "# Written by `glissade scan " << o.input << "`: " << parts.size()
      << " convex parts enclosing every input vertex (largest margin " << max_margin << " m).\n"
      << YAML::Dump(scene) << "\n";
  out.close();
  loadScene(o.out);  // what was written loads as a scene
  report["scene"] = o.out;
  return report;
}

std::string scanReportText(const nlohmann::json& r) {
  std::ostringstream s;
  char line[256];
  std::snprintf(line, sizeof line,
                "input      %d vertices, %d faces (%d faces after crop and clean-up, %d small "
                "pieces dropped)\n",
                r["input_vertices"].get<int>(), r["input_faces"].get<int>(),
                r["cropped_and_cleaned_faces"].get<int>(), r["small_pieces_dropped"].get<int>());
  s << line;
  std::snprintf(line, sizeof line,
                "output     %d convex parts (%d inside others dropped), %d vertices, %d faces\n",
                r["parts"].get<int>(), r["inside_parts_dropped"].get<int>(),
                r["output_vertices"].get<int>(), r["output_faces"].get<int>());
  s << line;
  std::snprintf(line, sizeof line, "volume     hulls %.6f m^3 vs mesh %.6f m^3 (overlaps counted twice)\n",
                r["hull_volume_m3"].get<double>(), r["mesh_volume_m3"].get<double>());
  s << line;
  std::snprintf(line, sizeof line,
                "enclosure  every input vertex within its part's margin: largest distance %.5f m "
                "= largest margin %.5f m\n",
                r["max_outside_distance_m"].get<double>(), r["max_margin_m"].get<double>());
  s << line;
  std::snprintf(line, sizeof line,
                "time       read %.2f s, clean %.2f s, decimate %.2f s, decompose %.2f s, reduce "
                "%.2f s\n",
                r["seconds_read"].get<double>(), r["seconds_clean"].get<double>(),
                r["seconds_decimate"].get<double>(), r["seconds_decompose"].get<double>(),
                r["seconds_reduce"].get<double>());
  s << line << "scene      " << r["scene"].get<std::string>() << "\n";
  return s.str();
}

}  // namespace glissade
