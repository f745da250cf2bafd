// `glissade bench`: the control tick's latency and the headless real-time factor.
#pragma once

#include <string>

#include <nlohmann/json.hpp>

namespace glissade {

// Arguments of `glissade bench`.
struct BenchOptions {
  double duration = 20.0;  // simulated seconds per scene [s]
  unsigned seed = 1;
  bool render = false;      // also time headless frames
  int render_width = 640;   // [px]
  int render_height = 480;  // [px]
  int render_frames = 60;
  std::string gl = "auto";  // headless OpenGL: auto, egl or osmesa
};

// Measures, on ch3-zones and ch1-waypoints driven by the synthetic operator, the control tick
// (limitations + filter + joint velocities, every limitation kind on) p50 / p99, the same with
// 100 far obstacles added, and the real-time factor of the headless simulation with dynamics,
// without and with its trace.csv written. Returns {"tick_us": {SCENE: {"p50", "p99"}, ...},
// "far_obstacles_ratio", "realtime_factor", "realtime_factor_traced", "machine"}, and with
// `render`, "headless_png": {"frame_ms_p50", ...}.
nlohmann::json bench(const BenchOptions& options);

// The same as a table for the terminal.
std::string benchTable(const nlohmann::json& result);

}  // namespace glissade
