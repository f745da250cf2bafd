#include "cli/bench_command.h"

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <thread>

#include <unistd.h>

#include "cli/frame_recorder.h"
#include "glissade/geometry/convex_decomposition.h"
#include "glissade/scene/scene_scans.h"
#include "glissade/sim/simulation.h"
#include "glissade/sim/synthetic_operator.h"
#include "output/trace_writer.h"

namespace glissade {
namespace {

using Clock = std::chrono::steady_clock;

// The CPU model and core count, for the report.
std::string machine() {
  std::ifstream cpuinfo("/proc/cpuinfo");
  std::string line, model = "unknown CPU";
  while (std::getline(cpuinfo, line)) {
    if (line.rfind("model name", 0) == 0) {
      model = line.substr(line.find(':') + 2);
      break;
    }
  }
  return model + ", " + std::to_string(std::thread::hardware_concurrency()) + " cores";
}

double percentile(std::vector<double> v, double p) {
  std::sort(v.begin(), v.end());
  const std::size_t k = std::min(v.size() - 1, static_cast<std::size_t>(p * (v.size() - 1) + 0.5));
  return v[k];
}

// Adds `count` spheres 5 to 8 m from the base: in the world, out of reach.
void addFarObstacles(Scene* scene, int count) {
  for (int i = 0; i < count; ++i) {
    ObstacleModel o;
    o.name = "far_" + std::to_string(i);
    o.shape = ObstacleShape::kSphere;
    o.radius = 0.1;
    const double a = 2 * M_PI * i / count;
    o.X_W_O.translation() = Eigen::Vector3d((5 + 3.0 * (i % 2)) * std::cos(a),
                                            (5 + 3.0 * (i % 2)) * std::sin(a), 0.5);
    scene->obstacles.push_back(o);
  }
}

// ch3-zones with its table replaced by a scanned tabletop: the table's top as a scanner sees it
// (a noisy height field, with a bowl, a book and a cloth fold on it, closed underneath), split
// into convex hulls by the scan pipeline's decomposition (HACD, at most 32 parts of 64
// vertices), each a hull obstacle with the margin that encloses its part of the scan.
Scene withScannedTabletop(const Scene& ch3_zones, DecompositionReport* report) {
  Scene scene = ch3_zones;
  const auto table = std::find_if(scene.obstacles.begin(), scene.obstacles.end(),
                                  [](const ObstacleModel& o) { return o.name == "table"; });
  if (table == scene.obstacles.end()) throw std::runtime_error("ch3-zones has no table to replace");
  const Eigen::Vector3d centre = table->X_W_O.translation();
  const double half_x = table->half_extents.x(), half_y = table->half_extents.y();
  const double top = centre.z() + table->half_extents.z(), bottom = centre.z() - table->half_extents.z();
  scene.obstacles.erase(table);
  // the top surface's height above the table [m], in the table's frame (x forward, y left)
  auto height = [&](double x, double y) {
    const double wx = x + centre.x(), wy = y + centre.y();  // the base frame's
    double h = 0.0008 * std::sin(97.0 * x) * std::cos(83.0 * y);  // the scanner's ripple
    const double bowl = std::hypot(wx - 0.62, wy - 0.05);
    if (bowl < 0.07) h += 0.035 * std::sqrt(1.0 - (bowl / 0.07) * (bowl / 0.07));
    if (std::abs(wx - 0.45) < 0.08 && std::abs(wy + 0.38) < 0.11) h += 0.025;  // a book
    h += 0.012 * std::exp(-std::pow((wx - 0.2 - 0.3 * wy) / 0.03, 2));             // a fold
    // nothing at the arm's base (its shoulder capsule reaches 3 cm below the base plane)
    if (std::hypot(wx, wy) < 0.2) h = 0.0;
    return h;
  };
  constexpr int kN = 48;  // grid points per side
  TriangleSoup soup;
  for (int layer = 0; layer < 2; ++layer) {
    for (int i = 0; i < kN; ++i) {
      for (int j = 0; j < kN; ++j) {
        const double x = -half_x + 2 * half_x * i / (kN - 1), y = -half_y + 2 * half_y * j / (kN - 1);
        const double z = layer == 0 ? top + height(x, y) : bottom;
        soup.vertices.emplace_back(centre.x() + x, centre.y() + y, z);
      }
    }
  }
  auto at = [](int layer, int i, int j) { return layer * kN * kN + i * kN + j; };
  for (int i = 0; i + 1 < kN; ++i) {
    for (int j = 0; j + 1 < kN; ++j) {
      soup.triangles.push_back({at(0, i, j), at(0, i + 1, j), at(0, i + 1, j + 1)});
      soup.triangles.push_back({at(0, i, j), at(0, i + 1, j + 1), at(0, i, j + 1)});
      soup.triangles.push_back({at(1, i, j), at(1, i + 1, j + 1), at(1, i + 1, j)});
      soup.triangles.push_back({at(1, i, j), at(1, i, j + 1), at(1, i + 1, j + 1)});
    }
  }
  // the sides, around the border
  std::vector<std::pair<int, int>> border;
  for (int i = 0; i + 1 < kN; ++i) border.emplace_back(i, 0);
  for (int j = 0; j + 1 < kN; ++j) border.emplace_back(kN - 1, j);
  for (int i = kN - 1; i > 0; --i) border.emplace_back(i, kN - 1);
  for (int j = kN - 1; j > 0; --j) border.emplace_back(0, j);
  for (std::size_t k = 0; k < border.size(); ++k) {
    const auto [i0, j0] = border[k];
    const auto [i1, j1] = border[(k + 1) % border.size()];
    soup.triangles.push_back({at(0, i0, j0), at(1, i0, j0), at(1, i1, j1)});
    soup.triangles.push_back({at(0, i0, j0), at(1, i1, j1), at(0, i1, j1)});
  }
  // the scan pipeline's limits (32 parts of <= 64 vertices), with the concavity a tabletop
  // needs: 0.2 % of its 1.8 m diagonal is 4 mm, where the default 1 % would flatten the book
  DecompositionOptions options;
  options.concavity = 0.002;
  const std::vector<ConvexPart> parts = decomposeConvex(soup, options, report, {});
  for (std::size_t k = 0; k < parts.size(); ++k) {
    ObstacleModel o;
    o.name = "tabletop_" + std::to_string(k);
    o.shape = ObstacleShape::kHull;
    o.points = parts[k].points;
    o.margin = parts[k].margin;
    scene.obstacles.push_back(o);
  }
  return scene;
}

// Control-tick latencies [us] along an operator-driven run of `scene`.
std::vector<double> tickLatencies(const Scene& scene, const BenchOptions& options) {
  Simulation sim(scene, SimulationOptions{});
  // a second controller on its own world times the tick alone, on the run's states
  LimitationOptions limitations = scene.limitations;
  limitations.conditioning_limitation = true;  // every limitation kind on
  TeleopConfig config;
  config.period = scene.period();
  config.limitations = limitations;
  CollisionWorld world(scene.robot, scene.obstacles);
  TeleopController controller(scene.robot, &world, scene.zones, config);
  SyntheticOperator person(scene, OperatorParameters{}, options.seed);
  std::vector<double> us;
  us.reserve(static_cast<std::size_t>(options.duration * scene.control_rate) + 1);
  while (sim.time() < options.duration) {
    const SimulationStep& s = sim.last();
    const VectorT v = person.command(s.t, s.X_W_E, s.target);
    const auto t0 = Clock::now();
    controller.tick(s.q, s.qd, v);
    us.push_back(std::chrono::duration<double, std::micro>(Clock::now() - t0).count());
    sim.step(v);
    if (sim.completed()) break;
  }
  return us;
}

// Headless frames (view and panel) along an operator-driven run of ch3-zones: draw and
// read-back time, and PNG encoding, per frame [ms].
nlohmann::json renderTimes(const BenchOptions& options) {
  const Scene scene = loadSceneWithScans(resolveScenePath("ch3-zones"));
  Simulation sim(scene, SimulationOptions{});
  SyntheticOperator person(scene, OperatorParameters{}, options.seed);
  FrameRecorder recorder(scene, options.render_width, options.render_height, true,
                         headlessGlOption(options.gl));
  const std::filesystem::path dir =
      std::filesystem::temp_directory_path() / ("glissade-bench-" + std::to_string(::getpid()));
  std::filesystem::create_directories(dir);
  std::vector<double> draw, encode, total;
  for (int frame = 0; frame < options.render_frames; ++frame) {
    for (int k = 0; k < 10; ++k) {
      const SimulationStep& s = sim.last();
      sim.step(person.command(s.t, s.X_W_E, s.target));
    }
    const FrameTiming t = recorder.write(sim, (dir / "frame.png").string());
    draw.push_back(t.draw_ms);
    encode.push_back(t.encode_ms);
    total.push_back(t.draw_ms + t.encode_ms);
  }
  std::filesystem::remove_all(dir);
  nlohmann::json out;
  out["size"] = std::to_string(options.render_width) + "x" + std::to_string(options.render_height);
  out["frames"] = options.render_frames;
  out["gl"] = headlessGlJson(recorder.context());
  out["draw_ms_p50"] = percentile(draw, 0.5);
  out["encode_ms_p50"] = percentile(encode, 0.5);
  out["frame_ms_p50"] = percentile(total, 0.5);
  out["frame_ms_p95"] = percentile(total, 0.95);
  return out;
}

}  // namespace

nlohmann::json bench(const BenchOptions& options) {
  nlohmann::json out;
  out["machine"] = machine();
  double ratio = 0.0;
  for (const std::string name : {"ch3-zones", "ch3-zones+scan", "ch1-waypoints"}) {
    Scene scene;
    if (name == "ch3-zones+scan") {
      DecompositionReport report;
      scene = withScannedTabletop(loadSceneWithScans(resolveScenePath("ch3-zones")), &report);
      out["scanned_tabletop"] = {{"parts", report.parts}, {"input_triangles", report.input_triangles},
                                 {"obstacles", scene.obstacles.size()}};
    } else {
      scene = loadSceneWithScans(resolveScenePath(name));
    }
    const std::vector<double> near = tickLatencies(scene, options);
    Scene far = scene;
    addFarObstacles(&far, 100);
    const std::vector<double> with_far = tickLatencies(far, options);
    out["tick_us"][name] = {{"p50", percentile(near, 0.5)}, {"p99", percentile(near, 0.99)},
                            {"ticks", near.size()}};
    out["tick_us"][name + "+100far"] = {{"p50", percentile(with_far, 0.5)},
                                                     {"p99", percentile(with_far, 0.99)},
                                                     {"ticks", with_far.size()}};
    ratio = std::max(ratio, percentile(with_far, 0.5) / percentile(near, 0.5));
  }
  out["far_obstacles_ratio"] = ratio;

  // the headless simulation with dynamics, operator-driven, as `glissade run` makes it: without
  // output files, and with its trace.csv written
  const Scene scene = loadSceneWithScans(resolveScenePath("ch3-zones"));
  const std::filesystem::path dir =
      std::filesystem::temp_directory_path() / ("glissade-bench-" + std::to_string(::getpid()));
  std::filesystem::create_directories(dir);
  for (const bool traced : {false, true}) {
    Simulation sim(scene, SimulationOptions{});
    SyntheticOperator person(scene, OperatorParameters{}, options.seed);
    std::unique_ptr<TraceWriter> trace;
    if (traced) trace = std::make_unique<TraceWriter>((dir / "trace.csv").string(), scene.robot);
    const auto t0 = Clock::now();
    while (sim.time() < options.duration) {
      const SimulationStep& s = sim.last();
      const SimulationStep& next = sim.step(person.command(s.t, s.X_W_E, s.target));
      if (trace) trace->write(next, sim.controller().mode());
    }
    if (trace) trace->close();  // every row written and the file closed: its cost is counted
    const double wall = std::chrono::duration<double>(Clock::now() - t0).count();
    out[traced ? "realtime_factor_traced" : "realtime_factor"] = sim.time() / wall;
  }
  std::filesystem::remove_all(dir);
  if (options.render) out["headless_png"] = renderTimes(options);
  return out;
}

std::string benchTable(const nlohmann::json& r) {
  std::ostringstream s;
  char line[160];
  s << "machine: " << r["machine"].get<std::string>() << "\n";
  std::snprintf(line, sizeof line, "%-22s %10s %10s   %s\n", "control tick", "p50 [us]", "p99 [us]",
                "target ch3-zones p50 <= 5, p99 <= 20");
  s << line;
  for (const auto& [name, v] : r["tick_us"].items()) {
    std::snprintf(line, sizeof line, "%-22s %10.1f %10.1f\n", name.c_str(), v["p50"].get<double>(),
                  v["p99"].get<double>());
    s << line;
  }
  std::snprintf(line, sizeof line, "100 far obstacles: %.2fx (target <= 1.2x)\n",
                r["far_obstacles_ratio"].get<double>());
  s << line;
  std::snprintf(line, sizeof line,
                "headless real-time factor with dynamics: %.1fx, with trace.csv written %.1fx "
                "(target >= 100x)\n",
                r["realtime_factor"].get<double>(), r["realtime_factor_traced"].get<double>());
  s << line;
  if (r.contains("headless_png")) {
    const nlohmann::json& p = r["headless_png"];
    std::snprintf(line, sizeof line,
                  "headless PNG %s (view + panel, %s: %s): p50 %.1f ms (draw %.1f + encode "
                  "%.1f), p95 %.1f ms (target <= 30 ms)\n",
                  p["size"].get<std::string>().c_str(),
                  p["gl"]["backend"].get<std::string>().c_str(),
                  p["gl"]["renderer"].get<std::string>().c_str(), p["frame_ms_p50"].get<double>(),
                  p["draw_ms_p50"].get<double>(), p["encode_ms_p50"].get<double>(),
                  p["frame_ms_p95"].get<double>());
    s << line;
  }
  return s.str();
}

}  // namespace glissade
